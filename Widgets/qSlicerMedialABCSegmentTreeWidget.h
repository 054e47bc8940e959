// SPDX-License-Identifier: AGPL-3.0-or-later
// The panel's Segments section: the segment table of the last run as a tree by parent segment (colour,
// artery, length, radius, territory), a tick per segment for whether it supplies myocardium, the
// selected segment highlighted in the 3D view, and the split-point buttons.
#pragma once

#include "qSlicerMedialABCCollapsibleSection.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

class qMedialABCHost;
class vtkActor;
namespace Ui {
class qSlicerMedialABCSegmentTreeWidget;
}

class qSlicerMedialABCSegmentTreeWidget : public qSlicerMedialABCCollapsibleSection
{
  Q_OBJECT
public:
  explicit qSlicerMedialABCSegmentTreeWidget(QWidget* parent = nullptr);
  ~qSlicerMedialABCSegmentTreeWidget() override;
  void setHost(qMedialABCHost* host);

  /// Refills the tree from the parameter node's segment table; the selected segment stays selected.
  void updateGUIFromMRML();
  /// The unticked segments: those that supply no myocardium.
  std::vector<int> noTerritorySegments() const;
  void setSplitPointChecked(bool checked);

signals:
  void segmentTicked();
  void splitPointToggled(bool on);
  void clearSplitPointsClicked();

private:
  void updateHighlight();

  std::unique_ptr<Ui::qSlicerMedialABCSegmentTreeWidget> UI;
  qMedialABCHost* Host = nullptr;
  vtkSmartPointer<vtkActor> HighlightCenterline, HighlightArtery;
};
