// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCPlotWidgets.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace {

const QColor kThreshold(200, 30, 30);
const QColor kData(40, 90, 170);

/// About 5 round tick values between a and b.
std::vector<double> Ticks(double a, double b)
{
  std::vector<double> ticks;
  if (!(b > a))
    return ticks;
  const double raw = (b - a) / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw)
    {
      step = m * magnitude;
      break;
    }
  for (double t = std::ceil(a / step) * step; t <= b + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

} // namespace

qSlicerMedialABCPlotWidget::qSlicerMedialABCPlotWidget(QWidget* parent)
  : QWidget(parent)
{
  this->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  this->setAutoFillBackground(true);
  QPalette pal = this->palette();
  pal.setColor(QPalette::Window, Qt::white);
  this->setPalette(pal);
}

QRect qSlicerMedialABCPlotWidget::plotRect() const
{
  const int left = this->fontMetrics().horizontalAdvance("0000.00") + 22;
  const int bottom = 2 * this->fontMetrics().height() + 8;
  return QRect(left, 8, std::max(10, this->width() - left - 12), std::max(10, this->height() - bottom - 8));
}

QPointF qSlicerMedialABCPlotWidget::map(double x, double y) const
{
  const QRect r = this->plotRect();
  const double fy = this->LogY ? (std::log10(std::max(y, 1e-300)) - std::log10(this->Y0)) / (std::log10(this->Y1) - std::log10(this->Y0))
                               : (y - this->Y0) / (this->Y1 - this->Y0);
  const double fx = (x - this->X0) / (this->X1 - this->X0);
  return {r.left() + fx * r.width(), r.bottom() - std::clamp(fy, -0.02, 1.02) * r.height()};
}

void qSlicerMedialABCPlotWidget::drawAxes(QPainter& p, double x0, double x1, double y0, double y1, bool logY,
                                          const QString& xLabel, const QString& yLabel)
{
  this->X0 = x0, this->X1 = x1 > x0 ? x1 : x0 + 1, this->Y0 = y0, this->Y1 = y1 > y0 ? y1 : y0 + 1, this->LogY = logY;
  const QRect r = this->plotRect();
  p.setPen(QColor(90, 90, 90));
  p.drawRect(r);
  const QFontMetrics fm = p.fontMetrics();
  for (double t : Ticks(this->X0, this->X1))
  {
    const QPointF at = this->map(t, this->Y0);
    p.drawLine(QPointF(at.x(), r.bottom()), QPointF(at.x(), r.bottom() + 3));
    const QString s = QString::number(t, 'g', 4);
    p.drawText(QPointF(at.x() - fm.horizontalAdvance(s) / 2.0, r.bottom() + 3 + fm.ascent()), s);
  }
  std::vector<double> yTicks;
  if (logY)
  {
    const double e0 = std::ceil(std::log10(this->Y0) - 1e-9), e1 = std::floor(std::log10(this->Y1) + 1e-9);
    const double step = std::max(1.0, std::ceil((e1 - e0) / 5)); // about 5 decades labelled
    for (double e = e0; e <= e1; e += step)
      yTicks.push_back(std::pow(10.0, e));
  }
  else
    yTicks = Ticks(this->Y0, this->Y1);
  for (double t : yTicks)
  {
    const QPointF at = this->map(this->X0, t);
    p.drawLine(QPointF(r.left() - 3, at.y()), QPointF(r.left(), at.y()));
    const QString s = QString::number(t, 'g', 3);
    p.drawText(QPointF(r.left() - 5 - fm.horizontalAdvance(s), at.y() + fm.ascent() / 2.0 - 1), s);
  }
  p.drawText(QRect(r.left(), r.bottom() + fm.height() + 4, r.width(), fm.height()), Qt::AlignHCenter, xLabel);
  p.save();
  p.translate(fm.height() / 2.0 + 1, r.center().y());
  p.rotate(-90);
  p.drawText(QRect(-r.height() / 2, -fm.height() / 2, r.height(), fm.height()), Qt::AlignHCenter, yLabel);
  p.restore();
}

void qSlicerMedialABCPlotWidget::drawMessage(QPainter& p, const QString& text)
{
  p.setPen(QColor(120, 120, 120));
  p.drawText(this->rect(), Qt::AlignCenter | Qt::TextWordWrap, text);
}

void qSlicerMedialABCDeltaProfilePlot::setData(std::vector<double> delta, double deltaMin)
{
  this->Delta = std::move(delta);
  this->DeltaMin = deltaMin;
  this->update();
}

void qSlicerMedialABCDeltaProfilePlot::clear()
{
  this->Delta.clear();
  this->update();
}

void qSlicerMedialABCDeltaProfilePlot::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  if (this->Delta.empty())
  {
    this->drawMessage(p, "δ profile (Fig. A1): Apply to compute");
    return;
  }
  // Appendix A: delta_i spans orders of magnitude (trunk paths against one-tet hairs): log scale.
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (double d : this->Delta)
    if (d > 0)
      lo = std::min(lo, d), hi = std::max(hi, d);
  if (this->DeltaMin > 0)
    lo = std::min(lo, this->DeltaMin), hi = std::max(hi, this->DeltaMin);
  if (!(hi > 0))
  {
    this->drawMessage(p, "every δ_i is 0");
    return;
  }
  lo = std::pow(10.0, std::floor(std::log10(lo)));
  hi = std::pow(10.0, std::ceil(std::log10(hi)));
  this->drawAxes(p, 1, double(this->Delta.size()), lo, hi, true, "path order i", "δ_i (mm)");
  p.setClipRect(this->plotRect().adjusted(1, 1, 0, 0));
  // One mark per path, as in Fig. A1; a line through thousands of points would only draw a band.
  p.setPen(Qt::NoPen);
  p.setBrush(kData);
  const double r = this->Delta.size() <= 200 ? 2.0 : 1.0;
  for (std::size_t i = 0; i < this->Delta.size(); ++i)
    p.drawEllipse(this->map(double(i + 1), std::max(this->Delta[i], lo)), r, r);
  p.setBrush(Qt::NoBrush);
  const int kept = int(std::count_if(this->Delta.begin(), this->Delta.end(), [&](double d) { return d >= this->DeltaMin; }));
  p.setPen(QPen(kThreshold, 1.5, Qt::DashLine));
  const QPointF a = this->map(1, this->DeltaMin), b = this->map(double(this->Delta.size()), this->DeltaMin);
  p.drawLine(a, b);
  p.setClipping(false);
  p.setPen(kThreshold);
  p.drawText(this->plotRect().adjusted(6, 4, -6, -4), Qt::AlignRight | Qt::AlignTop,
             QString("δ_min = %1 mm: %2 of %3 paths kept").arg(this->DeltaMin, 0, 'g', 3).arg(kept).arg(this->Delta.size()));
}

void qSlicerMedialABCAngleHistogramPlot::setData(std::vector<double> degrees, double mu, double sigma, double thetaMax)
{
  this->Degrees = std::move(degrees);
  this->Mu = mu, this->Sigma = sigma, this->ThetaMax = thetaMax;
  this->update();
}

void qSlicerMedialABCAngleHistogramPlot::clear()
{
  this->Degrees.clear();
  this->update();
}

void qSlicerMedialABCAngleHistogramPlot::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  if (this->Degrees.empty())
  {
    this->drawMessage(p, "nodal-angle histogram (Fig. B1): Apply to compute");
    return;
  }
  const double maxAngle = *std::max_element(this->Degrees.begin(), this->Degrees.end());
  const double x1 = std::min(180.0, std::max({maxAngle, this->ThetaMax, 1.0}) * 1.05);
  const int bins = std::clamp(int(std::sqrt(double(this->Degrees.size()))), 10, 60);
  const double width = x1 / bins;
  std::vector<int> count(bins, 0);
  for (double d : this->Degrees)
    ++count[std::clamp(int(d / width), 0, bins - 1)];
  // Density of the fit, in counts per bin: n * width * lognormal_pdf(x).
  const double n = double(this->Degrees.size());
  auto density = [&](double x) {
    if (x <= 0 || this->Sigma <= 0)
      return 0.0;
    const double z = (std::log(x) - this->Mu) / this->Sigma;
    return n * width * std::exp(-0.5 * z * z) / (x * this->Sigma * std::sqrt(2 * M_PI));
  };
  double top = *std::max_element(count.begin(), count.end());
  for (int k = 1; k <= 400; ++k)
    top = std::max(top, density(x1 * k / 400));
  this->drawAxes(p, 0, x1, 0, top * 1.1, false, "nodal angle (degrees)", "nodes");
  p.setPen(QPen(QColor(120, 140, 170), 1));
  p.setBrush(QColor(170, 190, 220));
  for (int b = 0; b < bins; ++b)
    if (count[b] > 0)
      p.drawRect(QRectF(this->map(b * width, count[b]), this->map((b + 1) * width, 0)));
  p.setBrush(Qt::NoBrush);
  if (this->Sigma > 0)
  {
    QPainterPath fit;
    for (int k = 0; k <= 400; ++k)
    {
      const double x = x1 * k / 400;
      const QPointF at = this->map(x, density(x));
      if (k == 0)
        fit.moveTo(at);
      else
        fit.lineTo(at);
    }
    p.setPen(QPen(QColor(20, 20, 20), 1.6));
    p.drawPath(fit);
  }
  p.setPen(QPen(kThreshold, 1.5, Qt::DashLine));
  p.drawLine(this->map(this->ThetaMax, 0), this->map(this->ThetaMax, top * 1.1));
  p.setPen(kThreshold);
  p.drawText(this->plotRect().adjusted(6, 4, -6, -4), Qt::AlignRight | Qt::AlignTop,
             QString("θ_max = %1°\nlog-normal fit: μ = %2, σ = %3 (ln degrees)").arg(this->ThetaMax, 0, 'f', 1).arg(this->Mu, 0, 'f', 2).arg(this->Sigma, 0, 'f', 2));
}
