// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Bullseye.h"

#include "ReportData.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace medialabc {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFill = 0.86; // the bull's-eye's radius in half the square's width

/// The annular sector of segment s in a bull's-eye of radius R about c. Angles as Qt takes them:
/// degrees counter-clockwise from 3 o'clock; seen from the apex, anterior at the top, septum left.
QPainterPath SegmentPath(int s, const QPointF& c, double R, double* midAngle, double* midRadius)
{
  const int ring = AhaRing(s);
  const double outer = R * (4 - ring) / 4.0, inner = R * (3 - ring) / 4.0;
  QPainterPath path;
  if (ring == 3)
  {
    path.addEllipse(c, outer, outer);
    *midAngle = 90, *midRadius = 0;
    return path;
  }
  // Segment 1 (7) spans 60-120 degrees, the others follow counter-clockwise; 13 spans 45-135.
  const double start = ring == 2 ? 45.0 + 90.0 * (s - 13) : 60.0 + 60.0 * ((s - 1) % 6);
  const double span = ring == 2 ? 90.0 : 60.0;
  const QRectF o(c.x() - outer, c.y() - outer, 2 * outer, 2 * outer), i(c.x() - inner, c.y() - inner, 2 * inner, 2 * inner);
  path.arcMoveTo(o, start);
  path.arcTo(o, start, span);
  path.arcTo(i, start + span, -span);
  path.closeSubpath();
  *midAngle = start + span / 2, *midRadius = (outer + inner) / 2;
  return path;
}

} // namespace

/// Distinct colours for the main branches (Tableau 10).
QColor BranchColor(int branch)
{
  static const QColor kColors[] = {QColor(78, 121, 167), QColor(242, 142, 43), QColor(225, 87, 89),
                                   QColor(118, 183, 178), QColor(89, 161, 79), QColor(237, 201, 72),
                                   QColor(176, 122, 161), QColor(255, 157, 167), QColor(156, 117, 95),
                                   QColor(186, 176, 172)};
  return kColors[std::max(0, branch) % 10];
}

QColor Pastel(const QColor& c) { return QColor((c.red() + 255) / 2, (c.green() + 255) / 2, (c.blue() + 255) / 2); }

/// The bull's-eye in `square`, with its legend in `legend` (if not empty).
void DrawBullseye(QPainter& p, const QRectF& square, const QRectF& legend, const AhaTable& t, double fontPx)
{
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  const QPointF c = square.center();
  const double R = square.width() / 2 * kFill;
  QFont font = p.font();
  font.setPixelSize(int(fontPx));
  for (int s = 1; s <= 17 && !square.isEmpty(); ++s)
  {
    const AhaRow& row = t.rows[s - 1];
    double mid = 0, radius = 0;
    const QPainterPath path = SegmentPath(s, c, R, &mid, &radius);
    const QColor fill = row.supplying < 0 ? QColor(230, 230, 230) : BranchColor(row.supplying);
    p.setPen(QPen(Qt::white, std::max(1.0, fontPx / 8)));
    p.setBrush(fill);
    p.drawPath(path);
    const double share = row.volumeMm3 > 0 ? row.atRiskMm3 / row.volumeMm3 : 0.0;
    if (t.withRisk && share > 0)
    {
      // The part at risk: a hatched band from the inner edge, as deep as the share at risk.
      const int ring = AhaRing(s);
      const double inner = R * (3 - ring) / 4.0, outer = R * (4 - ring) / 4.0;
      const double edge = ring == 3 ? outer * std::sqrt(share) : inner + share * (outer - inner);
      QPainterPath band;
      band.addEllipse(c, edge, edge);
      if (ring < 3)
      {
        QPainterPath hole;
        hole.addEllipse(c, inner, inner);
        band = band.subtracted(hole);
      }
      p.setPen(Qt::NoPen);
      p.setBrush(QBrush(QColor(20, 20, 20), Qt::BDiagPattern));
      p.drawPath(band.intersected(path));
      p.setBrush(QBrush(QColor(20, 20, 20), Qt::FDiagPattern));
      p.drawPath(band.intersected(path));
    }
  }
  for (int s = 1; s <= 17 && !square.isEmpty(); ++s) // the numbers over every fill
  {
    const AhaRow& row = t.rows[s - 1];
    double mid = 0, radius = 0;
    SegmentPath(s, c, R, &mid, &radius);
    const double share = row.volumeMm3 > 0 ? row.atRiskMm3 / row.volumeMm3 : 0.0;
    const QPointF at(c.x() + radius * std::cos(mid * kPi / 180), c.y() - radius * std::sin(mid * kPi / 180));
    const double supplyShare = row.supplying < 0 ? 0.0 : row.branchMm3[row.supplying] / row.volumeMm3;
    // With obstructions the share at risk, else the supplying branch's share.
    const std::string lines = std::to_string(s) + "\n" +
                              Fixed(100 * (t.withRisk ? share : supplyShare), 0) + " %";
    QFont bold = font;
    bold.setBold(true);
    p.setFont(bold);
    const QRectF box(at.x() - 4 * fontPx, at.y() - 1.6 * fontPx, 8 * fontPx, 3.2 * fontPx);
    p.setPen(QColor(255, 255, 255));
    for (double dx : {-1.0, 1.0}) // a light halo keeps the numbers legible on the hatching
      for (double dy : {-1.0, 1.0})
        p.drawText(box.translated(dx * fontPx / 12, dy * fontPx / 12), Qt::AlignCenter, QString::fromStdString(lines));
    p.setPen(Qt::black);
    p.drawText(box, Qt::AlignCenter, QString::fromStdString(lines));
  }
  p.setFont(font);
  p.setPen(Qt::black);
  const double w = 8 * fontPx;
  if (!square.isEmpty())
  {
  p.drawText(QRectF(c.x() - w / 2, square.top(), w, 1.3 * fontPx), Qt::AlignCenter, "anterior");
  p.drawText(QRectF(c.x() - w / 2, square.bottom() - 1.3 * fontPx, w, 1.3 * fontPx), Qt::AlignCenter, "inferior");
  p.save();
  p.translate(square.left() + 0.7 * fontPx, c.y());
  p.rotate(-90);
  p.drawText(QRectF(-w / 2, -0.7 * fontPx, w, 1.4 * fontPx), Qt::AlignCenter, "septal");
  p.restore();
  p.save();
  p.translate(square.right() - 0.7 * fontPx, c.y());
  p.rotate(90);
  p.drawText(QRectF(-w / 2, -0.7 * fontPx, w, 1.4 * fontPx), Qt::AlignCenter, "lateral");
  p.restore();
  }

  if (!legend.isEmpty())
  {
    const double row = 1.5 * fontPx;
    int k = 0;
    const int perColumn = std::max(1, int(legend.height() / row));
    const double columnWidth = legend.width() / std::max(1, (int(t.branches.size()) + 1 + perColumn - 1) / perColumn);
    auto entry = [&](const QBrush& brush, const std::string& text) {
      const double x = legend.left() + (k / perColumn) * columnWidth, y = legend.top() + (k % perColumn) * row;
      p.setPen(Qt::NoPen);
      p.setBrush(Qt::white);
      p.drawRect(QRectF(x, y + 0.15 * fontPx, 1.1 * fontPx, 1.1 * fontPx));
      p.setBrush(brush);
      p.setPen(QPen(Qt::gray, 1));
      p.drawRect(QRectF(x, y + 0.15 * fontPx, 1.1 * fontPx, 1.1 * fontPx));
      p.setPen(Qt::black);
      p.drawText(QRectF(x + 1.5 * fontPx, y, columnWidth - 1.6 * fontPx, row), Qt::AlignLeft | Qt::AlignVCenter,
                 QString::fromStdString(text));
      ++k;
    };
    for (std::size_t b = 0; b < t.branches.size(); ++b)
      entry(BranchColor(int(b)), t.branches[b].label);
    if (t.withRisk)
      entry(QBrush(QColor(20, 20, 20), Qt::DiagCrossPattern), "at risk (band depth: share)");
  }
  p.restore();
}

int BullseyeSegmentAt(const QRectF& square, const QPointF& point)
{
  const QPointF c = square.center();
  const double R = square.width() / 2 * kFill;
  const double dx = point.x() - c.x(), dy = c.y() - point.y(), r = std::hypot(dx, dy);
  if (square.isEmpty() || r >= R)
    return 0;
  const int ring = 3 - int(4 * r / R); // 0 basal (outer) ... 3 apex (centre)
  if (ring == 3)
    return 17;
  double angle = std::atan2(dy, dx) * 180 / kPi; // as SegmentPath's: counter-clockwise from 3 o'clock
  if (ring == 2)
    return 13 + int(std::fmod(angle - 45 + 720, 360) / 90);
  return 1 + 6 * ring + int(std::fmod(angle - 60 + 720, 360) / 60);
}

} // namespace medialabc
