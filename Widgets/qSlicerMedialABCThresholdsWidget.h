// SPDX-License-Identifier: AGPL-3.0-or-later
// The panel's Thresholds section: delta_min (automatic, or a value on a log-scale slider over the
// arteries' delta_i) and theta_max (a percentile of the fitted angle law, or degrees), with the plots of
// Appendices A and B for one artery.
#pragma once

#include "qSlicerMedialABCCollapsibleSection.h"

#include <QStringList>

#include <memory>
#include <vector>

namespace Ui {
class qSlicerMedialABCThresholdsWidget;
}

class qSlicerMedialABCThresholdsWidget : public qSlicerMedialABCCollapsibleSection
{
  Q_OBJECT
public:
  explicit qSlicerMedialABCThresholdsWidget(QWidget* parent = nullptr);
  ~qSlicerMedialABCThresholdsWidget() override;

  /// Shows the thresholds without signalling; theta_max's range and unit follow its mode.
  void setThresholds(bool deltaMinAuto, double deltaMin, bool thetaMaxPercentile, double thetaMax);
  bool deltaMinAuto() const;
  double deltaMin() const;
  bool thetaMaxPercentile() const;
  double thetaMax() const;

  /// The arteries the plots can show; the index shown is kept where it still exists.
  void setPlotArteries(const QStringList& names);
  int plotArtery() const;
  QString plotArteryName(int artery) const;
  /// The delta_i range (mm) the delta_min slider spans, log scale.
  void setDeltaRange(double lo, double hi);
  /// One artery's plots: its delta_i profile (mm, shaving order) with the delta_min used, its nodal
  /// angles (degrees) with their log-normal fit (mu, sigma of ln degrees) and the theta_max used.
  void setPlots(std::vector<double> deltaProfile, double deltaMinUsed, std::vector<double> nodalAngles, double mu,
                double sigma, double thetaMaxUsed);
  void clearPlots();

signals:
  /// The user changed a threshold or theta_max's mode.
  void thresholdsChanged();
  void plotArteryChanged();

private:
  void onDeltaSliderMoved(int value);
  void onThetaSliderMoved(int value);
  double sliderToDelta(int value) const;
  int deltaToSlider(double delta) const;

  std::unique_ptr<Ui::qSlicerMedialABCThresholdsWidget> UI;
  double DeltaRange[2] = {1e-3, 10.0};
};
