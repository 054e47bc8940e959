// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCReportWidget.h"
#include "ui_qSlicerMedialABCReportWidget.h"

#include "qSlicerMedialABCBullseyeView.h"

qSlicerMedialABCReportWidget::qSlicerMedialABCReportWidget(QWidget* parent)
  : qSlicerMedialABCCollapsibleSection(parent)
  , UI(new Ui::qSlicerMedialABCReportWidget)
{
  this->UI->setupUi(this);
  connect(this->UI->SweepButton, &QPushButton::clicked, this, &qSlicerMedialABCReportWidget::sweepClicked);
  connect(this->UI->ExportReportButton, &QPushButton::clicked, this, &qSlicerMedialABCReportWidget::exportClicked);
  this->setSweepEnabled(false);
  this->setExportEnabled(false);
}

qSlicerMedialABCReportWidget::~qSlicerMedialABCReportWidget() = default;

qSlicerMedialABCBullseyeView* qSlicerMedialABCReportWidget::bullseye() const
{
  return this->UI->BullseyeView;
}

void qSlicerMedialABCReportWidget::setSummary(const QString& text)
{
  this->UI->ReportSummary->setText(text);
}

QString qSlicerMedialABCReportWidget::summary() const
{
  return this->UI->ReportSummary->text();
}

void qSlicerMedialABCReportWidget::setSweepEnabled(bool enabled)
{
  this->UI->SweepButton->setEnabled(enabled);
}

void qSlicerMedialABCReportWidget::setExportEnabled(bool enabled)
{
  this->UI->ExportReportButton->setEnabled(enabled);
}
