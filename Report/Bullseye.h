// SPDX-License-Identifier: AGPL-3.0-or-later
// The AHA 17-segment bull's-eye (Cerqueira et al., Circulation 2002) drawn with QPainter: seen from the
// apex, anterior at the top, septum left; each segment coloured by the main branch supplying most of it,
// with the share at risk hatched as a band from its inner edge and its number and percentage printed.
// bullseye.png, report.pdf and the workbench's live panel all draw it with this.
#pragma once

#include "AhaReport.h"

#include <QColor>
#include <QRectF>

class QPainter;

namespace medialabc {

/// Distinct colours for the main branches (Tableau 10), by index into AhaTable::branches.
QColor BranchColor(int branch);

/// Halfway to white: the LV's territories in the 3D view.
QColor Pastel(const QColor& c);

/// The bull's-eye in `square` and its legend in `legend` (either may be empty), text `fontPx` high.
void DrawBullseye(QPainter& p, const QRectF& square, const QRectF& legend, const AhaTable& t, double fontPx);

/// The segment (1-17) under `point` of a bull's-eye drawn in `square`; 0 outside it.
int BullseyeSegmentAt(const QRectF& square, const QPointF& point);

} // namespace medialabc
