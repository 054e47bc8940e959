// SPDX-License-Identifier: AGPL-3.0-or-later
// The panel's report section: the live AHA 17-segment bull's-eye of the territories and of the
// myocardium at risk, a line with the LV and at-risk volumes and the sensitivity range, and the buttons
// that sweep the thresholds and export the report (the module widget does both).
#pragma once

#include "qSlicerMedialABCCollapsibleSection.h"

#include <memory>

class qSlicerMedialABCBullseyeView;
namespace Ui {
class qSlicerMedialABCReportWidget;
}

class qSlicerMedialABCReportWidget : public qSlicerMedialABCCollapsibleSection
{
  Q_OBJECT
public:
  explicit qSlicerMedialABCReportWidget(QWidget* parent = nullptr);
  ~qSlicerMedialABCReportWidget() override;

  qSlicerMedialABCBullseyeView* bullseye() const;
  void setSummary(const QString& text);
  QString summary() const;
  void setSweepEnabled(bool enabled);
  void setExportEnabled(bool enabled);

signals:
  void sweepClicked();
  void exportClicked();

private:
  std::unique_ptr<Ui::qSlicerMedialABCReportWidget> UI;
};
