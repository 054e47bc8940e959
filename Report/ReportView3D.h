// SPDX-License-Identifier: AGPL-3.0-or-later
// The report's Fig. 20-style 3D view, rendered off screen with VTK: the LV's outer surface in pastel
// territory colours with the myocardium at risk dark green, the arteries in their branch colours (light
// grey where at risk), the obstructions red; seen from the anterior wall (segment 1), the base up.
// VTK's X11 render window needs an X display (it aborts the process without one): Xlib is asked first.
#pragma once

#include "ReportData.h"

#include <QImage>

#include <string>

namespace medialabc {

/// An X display VTK's render window can open; else false with the reason in `why`.
bool HaveDisplay(std::string& why);

/// The view, `width` x `height` pixels; a null image when there is no display (`why` says so).
QImage RenderReportView(const ReportData& d, std::string& why, int width, int height);

} // namespace medialabc
