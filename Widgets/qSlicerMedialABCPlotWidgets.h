// SPDX-License-Identifier: AGPL-3.0-or-later
// The two threshold plots of the paper, drawn with QPainter:
//   Fig. A1 (Appendix A): delta_i against path order i, delta_min as a horizontal line;
//   Fig. B1 (Appendix B): the nodal-angle histogram, its fitted log-normal density, theta_max as a
//   vertical line.
#pragma once

#include <QWidget>

#include <vector>

/// Axes, ticks and labels shared by the two plots.
class qSlicerMedialABCPlotWidget : public QWidget
{
  Q_OBJECT
public:
  explicit qSlicerMedialABCPlotWidget(QWidget* parent = nullptr);
  QSize sizeHint() const override { return {360, 190}; }
  QSize minimumSizeHint() const override { return {240, 150}; }

protected:
  /// The plotting rectangle inside the axes.
  QRect plotRect() const;
  void drawAxes(QPainter& p, double x0, double x1, double y0, double y1, bool logY, const QString& xLabel,
                const QString& yLabel);
  void drawMessage(QPainter& p, const QString& text);
  QPointF map(double x, double y) const;

  double X0 = 0, X1 = 1, Y0 = 0, Y1 = 1;
  bool LogY = false;
};

class qSlicerMedialABCDeltaProfilePlot : public qSlicerMedialABCPlotWidget
{
  Q_OBJECT
public:
  using qSlicerMedialABCPlotWidget::qSlicerMedialABCPlotWidget;
  /// delta_i (mm) in shaving order; the threshold in mm.
  void setData(std::vector<double> delta, double deltaMin);
  void clear();

protected:
  void paintEvent(QPaintEvent*) override;

private:
  std::vector<double> Delta;
  double DeltaMin = 0;
};

class qSlicerMedialABCAngleHistogramPlot : public qSlicerMedialABCPlotWidget
{
  Q_OBJECT
public:
  using qSlicerMedialABCPlotWidget::qSlicerMedialABCPlotWidget;
  /// Nodal angles (degrees), the log-normal fit (mu, sigma of ln degrees) and theta_max (degrees).
  void setData(std::vector<double> degrees, double mu, double sigma, double thetaMax);
  void clear();

protected:
  void paintEvent(QPaintEvent*) override;

private:
  std::vector<double> Degrees;
  double Mu = 0, Sigma = 0, ThetaMax = 0;
};
