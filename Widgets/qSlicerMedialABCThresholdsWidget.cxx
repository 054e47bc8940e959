// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCThresholdsWidget.h"
#include "ui_qSlicerMedialABCThresholdsWidget.h"

#include <QSignalBlocker>

#include <algorithm>
#include <cmath>
#include <utility>

qSlicerMedialABCThresholdsWidget::qSlicerMedialABCThresholdsWidget(QWidget* parent)
  : qSlicerMedialABCCollapsibleSection(parent)
  , UI(new Ui::qSlicerMedialABCThresholdsWidget)
{
  this->UI->setupUi(this);
  connect(this->UI->PlotArteryCombo, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &qSlicerMedialABCThresholdsWidget::plotArteryChanged);
  connect(this->UI->DeltaMinAutoCheck, &QCheckBox::toggled, this, &qSlicerMedialABCThresholdsWidget::thresholdsChanged);
  connect(this->UI->DeltaMinSlider, &QSlider::valueChanged, this, &qSlicerMedialABCThresholdsWidget::onDeltaSliderMoved);
  connect(this->UI->DeltaMinSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] {
    {
      const QSignalBlocker block(this->UI->DeltaMinAutoCheck);
      this->UI->DeltaMinAutoCheck->setChecked(false);
    }
    emit this->thresholdsChanged();
  });
  connect(this->UI->ThetaMaxModeCombo, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &qSlicerMedialABCThresholdsWidget::thresholdsChanged);
  connect(this->UI->ThetaMaxSlider, &QSlider::valueChanged, this, &qSlicerMedialABCThresholdsWidget::onThetaSliderMoved);
  connect(this->UI->ThetaMaxSpinBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          &qSlicerMedialABCThresholdsWidget::thresholdsChanged);
}

qSlicerMedialABCThresholdsWidget::~qSlicerMedialABCThresholdsWidget() = default;

void qSlicerMedialABCThresholdsWidget::setThresholds(bool deltaMinAuto, double deltaMin, bool thetaMaxPercentile,
                                                     double thetaMax)
{
  const Ui::qSlicerMedialABCThresholdsWidget& ui = *this->UI;
  const QSignalBlocker blockAuto(ui.DeltaMinAutoCheck), blockDeltaSlider(ui.DeltaMinSlider),
    blockDeltaSpin(ui.DeltaMinSpinBox), blockMode(ui.ThetaMaxModeCombo), blockThetaSlider(ui.ThetaMaxSlider),
    blockThetaSpin(ui.ThetaMaxSpinBox);
  ui.DeltaMinAutoCheck->setChecked(deltaMinAuto);
  ui.ThetaMaxModeCombo->setCurrentIndex(thetaMaxPercentile ? 0 : 1);
  ui.ThetaMaxSpinBox->setRange(thetaMaxPercentile ? 50.0 : 1.0, thetaMaxPercentile ? 99.9 : 180.0);
  ui.ThetaMaxSpinBox->setSuffix(thetaMaxPercentile ? " %" : "°");
  ui.ThetaMaxSlider->setRange(thetaMaxPercentile ? 500 : 10, thetaMaxPercentile ? 999 : 1800);
  ui.ThetaMaxSpinBox->setValue(thetaMax);
  ui.ThetaMaxSlider->setValue(int(std::lround(thetaMax * 10)));
  ui.DeltaMinSpinBox->setValue(deltaMin);
  ui.DeltaMinSlider->setValue(this->deltaToSlider(deltaMin));
}

bool qSlicerMedialABCThresholdsWidget::deltaMinAuto() const
{
  return this->UI->DeltaMinAutoCheck->isChecked();
}

double qSlicerMedialABCThresholdsWidget::deltaMin() const
{
  return this->UI->DeltaMinSpinBox->value();
}

bool qSlicerMedialABCThresholdsWidget::thetaMaxPercentile() const
{
  return this->UI->ThetaMaxModeCombo->currentIndex() == 0;
}

double qSlicerMedialABCThresholdsWidget::thetaMax() const
{
  return this->UI->ThetaMaxSpinBox->value();
}

void qSlicerMedialABCThresholdsWidget::setPlotArteries(const QStringList& names)
{
  QComboBox* combo = this->UI->PlotArteryCombo;
  const QSignalBlocker block(combo);
  const int shown = std::max(combo->currentIndex(), 0);
  combo->clear();
  combo->addItems(names);
  combo->setCurrentIndex(std::min(shown, combo->count() - 1));
}

int qSlicerMedialABCThresholdsWidget::plotArtery() const
{
  return this->UI->PlotArteryCombo->currentIndex();
}

QString qSlicerMedialABCThresholdsWidget::plotArteryName(int artery) const
{
  return this->UI->PlotArteryCombo->itemText(artery);
}

void qSlicerMedialABCThresholdsWidget::setDeltaRange(double lo, double hi)
{
  this->DeltaRange[0] = lo;
  this->DeltaRange[1] = hi;
  const QSignalBlocker block(this->UI->DeltaMinSlider);
  this->UI->DeltaMinSlider->setValue(this->deltaToSlider(this->UI->DeltaMinSpinBox->value()));
}

void qSlicerMedialABCThresholdsWidget::setPlots(std::vector<double> deltaProfile, double deltaMinUsed,
                                                std::vector<double> nodalAngles, double mu, double sigma,
                                                double thetaMaxUsed)
{
  this->UI->DeltaProfilePlot->setData(std::move(deltaProfile), deltaMinUsed);
  this->UI->AngleHistogramPlot->setData(std::move(nodalAngles), mu, sigma, thetaMaxUsed);
}

void qSlicerMedialABCThresholdsWidget::clearPlots()
{
  this->UI->DeltaProfilePlot->clear();
  this->UI->AngleHistogramPlot->clear();
}

double qSlicerMedialABCThresholdsWidget::sliderToDelta(int value) const
{
  const double lo = this->DeltaRange[0], hi = this->DeltaRange[1];
  return lo * std::pow(hi / lo, value / 1000.0);
}

int qSlicerMedialABCThresholdsWidget::deltaToSlider(double delta) const
{
  const double lo = this->DeltaRange[0], hi = this->DeltaRange[1];
  if (!(delta > lo))
    return 0;
  return std::clamp(int(std::lround(1000.0 * std::log(delta / lo) / std::log(hi / lo))), 0, 1000);
}

void qSlicerMedialABCThresholdsWidget::onDeltaSliderMoved(int value)
{
  {
    const QSignalBlocker blockAuto(this->UI->DeltaMinAutoCheck), blockSpin(this->UI->DeltaMinSpinBox);
    this->UI->DeltaMinAutoCheck->setChecked(false);
    this->UI->DeltaMinSpinBox->setValue(this->sliderToDelta(value));
  }
  emit this->thresholdsChanged();
}

void qSlicerMedialABCThresholdsWidget::onThetaSliderMoved(int value)
{
  {
    const QSignalBlocker block(this->UI->ThetaMaxSpinBox);
    this->UI->ThetaMaxSpinBox->setValue(value / 10.0);
  }
  emit this->thresholdsChanged();
}
