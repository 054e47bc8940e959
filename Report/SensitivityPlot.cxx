// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SensitivityPlot.h"

#include "Types.h"

#include <QColor>
#include <QFont>
#include <QImage>
#include <QPainter>
#include <QString>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace medialabc {
namespace {

/// Viridis, 0..1 (five stops, linear between them).
QColor Viridis(double t)
{
  static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(int(t), 3);
  const double f = t - i;
  return QColor(int(stops[i][0] + f * (stops[i + 1][0] - stops[i][0])), int(stops[i][1] + f * (stops[i + 1][1] - stops[i][1])),
                int(stops[i][2] + f * (stops[i + 1][2] - stops[i][2])));
}

QString Number(double v, int decimals)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

} // namespace

void WriteSensitivityPng(const std::vector<SensitivitySetting>& settings, const std::string& path)
{
  std::vector<double> scales, percentiles; // of the grid (rows after the run's own)
  for (const SensitivitySetting& s : settings)
    if (!s.chosen || !std::isnan(s.thetaMaxPercentile))
    {
      if (std::find(scales.begin(), scales.end(), s.deltaMinScale) == scales.end())
        scales.push_back(s.deltaMinScale);
      if (std::find(percentiles.begin(), percentiles.end(), s.thetaMaxPercentile) == percentiles.end())
        percentiles.push_back(s.thetaMaxPercentile);
    }
  std::sort(scales.begin(), scales.end());
  std::sort(percentiles.begin(), percentiles.end());
  const int panels = settings.empty() ? 0 : int(settings[0].atRiskMm3.size());
  const int cell = 92, left = 150, top = 110, gap = 250;
  const int panelWidth = cell * int(scales.size()), height = top + cell * int(percentiles.size()) + 150;
  QImage image(left + panels * (panelWidth + gap), height, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  QFont font("DejaVu Sans");
  auto setFont = [&](int px, bool bold = false) {
    font.setPixelSize(px);
    font.setBold(bold);
    p.setFont(font);
  };
  for (int k = 0; k < panels; ++k)
  {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, own = 0;
    for (const SensitivitySetting& s : settings)
    {
      lo = std::min(lo, s.atRiskMm3[k] / 1000), hi = std::max(hi, s.atRiskMm3[k] / 1000);
      if (s.chosen)
        own = s.atRiskMm3[k] / 1000;
    }
    // The colour scale spans at least the run's own value +-5 %, so that a few tenths of a mL do not look
    // like the whole range.
    const double scaleLo = std::min(lo, 0.95 * own), scaleHi = std::max(hi, 1.05 * own);
    const int x0 = left + k * (panelWidth + gap);
    setFont(22, true);
    p.setPen(Qt::black);
    p.drawText(QRect(x0 - 100, 10, panelWidth + 200, 36), Qt::AlignCenter,
               "Obstruction " + QString::number(k + 1) + ": myocardium at risk (mL)");
    setFont(18);
    p.drawText(QRect(x0 - 100, 46, panelWidth + 200, 30), Qt::AlignCenter,
               Number(own, 1) + " mL at the run's setting, " + Number(lo, 1) + "-" + Number(hi, 1) + " mL over the sweep");
    for (const SensitivitySetting& s : settings)
    {
      const auto col = std::find(scales.begin(), scales.end(), s.deltaMinScale) - scales.begin();
      const auto row = std::find(percentiles.begin(), percentiles.end(), s.thetaMaxPercentile) - percentiles.begin();
      if (col >= std::ptrdiff_t(scales.size()) || row >= std::ptrdiff_t(percentiles.size()))
        continue; // the run's own theta_max in degrees: only in the title
      const double v = s.atRiskMm3[k] / 1000;
      const QRect box(x0 + int(col) * cell, top + (int(percentiles.size()) - 1 - int(row)) * cell, cell, cell);
      const QColor colour = Viridis(scaleHi > scaleLo ? (v - scaleLo) / (scaleHi - scaleLo) : 0.5);
      p.fillRect(box, colour);
      p.setPen(colour.lightness() > 140 ? Qt::black : Qt::white);
      setFont(19);
      p.drawText(box, Qt::AlignCenter, Number(v, 1));
      if (s.chosen)
      {
        p.setPen(QPen(Qt::red, 5));
        p.drawRect(box.adjusted(3, 3, -3, -3));
      }
    }
    p.setPen(Qt::black);
    setFont(18);
    for (std::size_t c = 0; c < scales.size(); ++c)
      p.drawText(QRect(x0 + int(c) * cell, top + cell * int(percentiles.size()) + 6, cell, 28), Qt::AlignCenter,
                 Number(scales[c], 2));
    p.drawText(QRect(x0, top + cell * int(percentiles.size()) + 36, panelWidth, 30), Qt::AlignCenter,
               "delta_min x (the run's own)");
    for (std::size_t r = 0; r < percentiles.size(); ++r)
      p.drawText(QRect(x0 - 70, top + (int(percentiles.size()) - 1 - int(r)) * cell, 64, cell), Qt::AlignRight | Qt::AlignVCenter,
                 Number(percentiles[r], 1));
    p.save();
    p.translate(x0 - 95, top + cell * int(percentiles.size()) / 2);
    p.rotate(-90);
    p.drawText(QRect(-150, -14, 300, 28), Qt::AlignCenter, "theta_max percentile");
    p.restore();
    // The colour scale.
    const int barX = x0 + panelWidth + 24, barH = cell * int(percentiles.size());
    for (int y = 0; y < barH; ++y)
      p.fillRect(QRect(barX, top + y, 22, 1), Viridis(1.0 - double(y) / std::max(barH - 1, 1)));
    p.drawText(QRect(barX + 28, top - 10, 80, 24), Qt::AlignLeft, Number(scaleHi, 1));
    p.drawText(QRect(barX + 28, top + barH - 14, 80, 24), Qt::AlignLeft, Number(scaleLo, 1));
  }
  setFont(16);
  p.setPen(Qt::darkGray);
  p.drawText(QRect(10, height - 40, image.width() - 20, 30), Qt::AlignLeft,
             "Outlined: the run's own setting. Each cell: the pipeline re-run from hair shaving with that setting.");
  p.end();
  if (!image.save(QString::fromStdString(path), "PNG"))
    throw Error(path + ": could not be written");
}

} // namespace medialabc
