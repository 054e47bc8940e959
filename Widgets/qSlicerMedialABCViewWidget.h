// SPDX-License-Identifier: AGPL-3.0-or-later
// The panel's View section: visibility and opacity of the result layers, and a plane clipping the LV.
#pragma once

#include "qSlicerMedialABCCollapsibleSection.h"

#include <vtkSmartPointer.h>

#include <memory>

class QCheckBox;
class QSlider;
class qMedialABCHost;
class vtkPlane;
namespace Ui {
class qSlicerMedialABCViewWidget;
}

class qSlicerMedialABCViewWidget : public qSlicerMedialABCCollapsibleSection
{
  Q_OBJECT
public:
  explicit qSlicerMedialABCViewWidget(QWidget* parent = nullptr);
  ~qSlicerMedialABCViewWidget() override;
  void setHost(qMedialABCHost* host);

  /// Shows the result models of the parameter node as the layers say.
  void applyViewSettings();
  void updateClipping();

private:
  std::unique_ptr<Ui::qSlicerMedialABCViewWidget> UI;
  qMedialABCHost* Host = nullptr;
  vtkSmartPointer<vtkPlane> ClipPlane;
};
