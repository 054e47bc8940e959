// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ReportPages.h"

#include "Bullseye.h"
#include "Types.h"

#include <QPainter>
#include <QPdfWriter>

#include <algorithm>

#ifndef MEDIALABC_VERSION
#error "MEDIALABC_VERSION must be defined"
#endif

namespace medialabc {

namespace {

/// One row of text cells at the given x positions.
void Row(QPainter& p, double y, double height, const std::vector<double>& x, const std::vector<std::string>& cells,
         double right)
{
  for (std::size_t k = 0; k < cells.size() && k < x.size(); ++k)
  {
    const double end = k + 1 < x.size() ? x[k + 1] : right;
    p.drawText(QRectF(x[k], y, end - x[k] - 8, height), Qt::AlignLeft | Qt::AlignVCenter,
               QString::fromStdString(cells[k]));
  }
}

} // namespace

void WriteBullseyePng(const ReportData& d, const std::string& path)
{
  QImage image(1560, 1150, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  QFont font = p.font();
  font.setPixelSize(27);
  p.setFont(font);
  p.drawText(QRectF(20, 10, 1520, 40), Qt::AlignLeft,
             d.obstructions.empty() ? "AHA 17 segments seen from the apex: colour = supplying main branch, % = its share"
                                    : "AHA 17 segments seen from the apex: colour = supplying main branch, "
                                      "hatched and % = share at risk");
  DrawBullseye(p, QRectF(20, 60, 1060, 1060), QRectF(1100, 120, 450, 1000), d.table, 26);
  p.end();
  if (!image.save(QString::fromStdString(path), "PNG"))
    throw Error(path + ": could not be written");
}

void WriteReportPdf(const ReportData& d, const QImage& view, const std::string& noView, const std::string& path)
{
  QPdfWriter pdf(QString::fromStdString(path));
  pdf.setPageSize(QPageSize(QPageSize::A4));
  pdf.setResolution(300);
  pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
  pdf.setTitle("MedialABC report");
  pdf.setCreator("medialabc " MEDIALABC_VERSION);
  QPainter p(&pdf);
  if (!p.isActive())
    throw Error(path + ": could not be written");
  const double W = pdf.width(), margin = 110, right = W - margin;
  QFont font = p.font();
  auto setFont = [&](double px, bool bold = false) {
    font.setPixelSize(int(px));
    font.setBold(bold);
    p.setFont(font);
  };
  setFont(50, true);
  p.drawText(QRectF(margin, 80, right - margin, 80), Qt::AlignLeft | Qt::AlignVCenter,
             "MedialABC report: coronary territories on the AHA 17-segment model");
  setFont(30);
  p.drawText(QRectF(margin, 160, right - margin, 44), Qt::AlignLeft | Qt::AlignVCenter,
             QString::fromStdString("LV volume " + Fixed(d.table.lvVolumeMm3 / 1000, 1) + " mL; segments after Cerqueira et al., "
                                    "Circulation 2002 (bull's-eye seen from the apex)"));

  // The 3D view and the bull's-eye.
  const QRectF viewBox(margin, 230, 1120, 1040);
  if (!view.isNull())
    p.drawImage(viewBox, view);
  else
  {
    p.setPen(QPen(Qt::gray, 3));
    p.drawRect(viewBox);
    setFont(36);
    p.setPen(Qt::black);
    p.drawText(viewBox.adjusted(40, 40, -40, -40), Qt::AlignCenter | Qt::TextWordWrap,
               QString::fromStdString("3D view not rendered: " + noView +
                                      ". VTK's render window needs an X display: run under xvfb-run -a for it."));
  }
  setFont(28);
  p.drawText(QRectF(viewBox.left(), viewBox.bottom() + 4, viewBox.width(), 40), Qt::AlignLeft | Qt::AlignVCenter,
             d.obstructions.empty() ? "Territories by main branch, seen from the anterior wall"
                                    : "Myocardium at risk (dark green), at-risk arteries (grey), obstructions (red)");
  DrawBullseye(p, QRectF(viewBox.right() + 60, 230, 1060, 1060), QRectF(), d.table, 28);

  // The legend across the page.
  DrawBullseye(p, QRectF(), QRectF(margin, 1330, right - margin, 150), d.table, 30);

  // The segment table.
  double y = 1500;
  setFont(34, true);
  p.drawText(QRectF(margin, y, right - margin, 50), Qt::AlignLeft | Qt::AlignVCenter, "AHA segments");
  y += 52;
  const std::vector<double> x = {margin, margin + 80, margin + 560, margin + 760, margin + 920, margin + 1620,
                                 margin + 1800, margin + 2030};
  setFont(28, true);
  const double line = 40;
  Row(p, y, line, x, {"#", "segment", "volume mL", "% of LV", "supplied mostly by", "share", d.table.withRisk ? "at risk mL" : "",
                     d.table.withRisk ? "at risk %" : ""}, right);
  y += line;
  setFont(28);
  for (const AhaRow& r : d.table.rows)
  {
    if (r.segment % 2 == 0)
    {
      p.fillRect(QRectF(margin - 10, y, right - margin + 20, line), QColor(242, 242, 242));
    }
    const double share = r.supplying < 0 ? 0.0 : r.branchMm3[r.supplying] / r.volumeMm3;
    Row(p, y, line, x,
        {std::to_string(r.segment), AhaSegmentName(r.segment), Fixed(r.volumeMm3 / 1000, 2),
         Fixed(100 * r.volumeMm3 / d.table.lvVolumeMm3, 1),
         r.supplying < 0 ? "none" : d.table.branches[r.supplying].label, Fixed(100 * share, 0) + " %",
         d.table.withRisk ? Fixed(r.atRiskMm3 / 1000, 2) : "",
         d.table.withRisk ? Fixed(100 * (r.volumeMm3 > 0 ? r.atRiskMm3 / r.volumeMm3 : 0.0), 0) + " %" : ""},
        right);
    y += line;
  }

  // The myocardium at risk.
  y += 24;
  setFont(34, true);
  p.drawText(QRectF(margin, y, right - margin, 50), Qt::AlignLeft | Qt::AlignVCenter, "Myocardium at risk");
  y += 52;
  setFont(28);
  const double lv = d.table.lvVolumeMm3 > 0 ? d.table.lvVolumeMm3 : 1.0;
  if (d.obstructions.empty())
  {
    p.drawText(QRectF(margin, y, right - margin, line), Qt::AlignLeft | Qt::AlignVCenter,
               "no obstruction given (medialabc report --obstruction X,Y,Z)");
    y += line;
  }
  else
  {
    const std::vector<double> rx = {margin, margin + 330, margin + 900, margin + 1300, margin + 1600, margin + 1850};
    setFont(28, true);
    Row(p, y, line, rx, {"obstruction", "point (LPS mm)", "nearest segment", "wall distance", "at risk mL", "% of LV"}, right);
    y += line;
    setFont(28);
    const AxisForest& forest = d.saved.index->Forest();
    for (std::size_t k = 0; k <= d.obstructions.size(); ++k)
    {
      const bool all = k == d.obstructions.size();
      const AtRisk& a = all ? d.risk.all : d.risk.single[k];
      const int g = all || a.nodes.empty() ? -1 : a.nodes[0];
      Row(p, y, line, rx,
          {all ? "union" : "obstruction " + std::to_string(k + 1), all ? "" : FormatPoint(d.obstructions[k]),
           g < 0 ? "" : d.table.arteries[forest.artery[g]] + " S" + std::to_string(forest.segment[g]),
           all ? "" : Fixed(a.distanceMm, 1) + " mm", Fixed(a.volumeMm3 / 1000, 2), Fixed(100 * a.volumeMm3 / lv, 1)},
          right);
      y += line;
    }
  }
  {
    const QRectF box(margin, y, right - margin, 200);
    const QString text = QString::fromStdString(SensitivityLine(d));
    const QRectF used = p.boundingRect(box, Qt::AlignLeft | Qt::TextWordWrap, text);
    p.drawText(box, Qt::AlignLeft | Qt::TextWordWrap, text);
    y += used.height() + 24;
  }

  // Inputs, parameters, version.
  setFont(34, true);
  p.drawText(QRectF(margin, y, right - margin, 50), Qt::AlignLeft | Qt::AlignVCenter, "Inputs and parameters");
  y += 52;
  setFont(26);
  // Paths are read back from the page (copied, or by pdftotext): no ligatures, or "fi" in a folder's
  // name comes out as one glyph, U+FB01.
  font.setStyleStrategy(QFont::PreferNoShaping);
  p.setFont(font);
  for (const std::string& text : InputLines(d))
  {
    const QRectF box(margin, y, right - margin, 200);
    const QRectF used = p.boundingRect(box, Qt::AlignLeft | Qt::TextWordWrap, QString::fromStdString(text));
    p.drawText(box, Qt::AlignLeft | Qt::TextWordWrap, QString::fromStdString(text));
    y += used.height() + 4;
  }
  p.drawText(QRectF(margin, pdf.height() - 110, right - margin, 40), Qt::AlignLeft | Qt::AlignVCenter,
             "medialabc " MEDIALABC_VERSION " (AGPL-3.0-or-later): a research tool, not a medical device");
  p.end();
}

void WriteReportFiles(const ReportData& d, const QImage& view, const std::string& noView, const std::string& dir)
{
  WriteAhaTable(d.table, dir + "/aha17.tsv", dir + "/aha17.schema.tsv");
  WriteBullseyePng(d, dir + "/bullseye.png");
  WriteReportPdf(d, view, noView, dir + "/report.pdf");
}

} // namespace medialabc
