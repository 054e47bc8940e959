// SPDX-License-Identifier: AGPL-3.0-or-later
// The report's files (issue 17): aha17.tsv + aha17.schema.tsv (Logic/AhaReport), bullseye.png (the
// bull's-eye with its legend) and report.pdf (one A4 page: the 3D view, the bull's-eye, the segment and
// at-risk tables, the sensitivity range, inputs, parameters, the program's version), drawn with QPainter
// on a QImage and a QPdfWriter. Needs a QGuiApplication (Qt's offscreen platform will do).
#pragma once

#include "ReportData.h"

#include <QImage>

#include <string>

namespace medialabc {

/// Each throws Error naming the file that cannot be written.
void WriteBullseyePng(const ReportData& d, const std::string& path);

/// `view` is RenderReportView's image; when null, the page says why (`noView`).
void WriteReportPdf(const ReportData& d, const QImage& view, const std::string& noView, const std::string& path);

/// aha17.tsv, aha17.schema.tsv, bullseye.png and report.pdf in `dir`, which exists.
void WriteReportFiles(const ReportData& d, const QImage& view, const std::string& noView, const std::string& dir);

} // namespace medialabc
