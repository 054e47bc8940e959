// SPDX-License-Identifier: AGPL-3.0-or-later
// The MedialABC module panel: inputs and root picking, Apply / Cancel with progress, the thresholds
// with the plots of Appendices A and B, the segment tree, obstructions and the myocardium at risk,
// view layers and an LV clipping plane. The panel holds no algorithm: every control writes the
// scene's parameter node (updateMRMLFromGUI), every scene change refreshes the controls
// (updateGUIFromMRML), and the run itself is qSlicerMedialABCPipelineRunner's.
#pragma once

#include "Types.h"

#include <vtkSmartPointer.h>

#include <QMap>
#include <QWidget>

#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSlider;
class QTableWidget;
class QTimer;
class QTreeWidget;
class qMedialABCHost;
class qSlicerMedialABCAngleHistogramPlot;
class qSlicerMedialABCDeltaProfilePlot;
class qSlicerMedialABCPipelineRunner;
class vtkActor;
class vtkMRMLMedialABCParameterNode;
class vtkPlane;

class qSlicerMedialABCModuleWidget : public QWidget
{
  Q_OBJECT
public:
  qSlicerMedialABCModuleWidget(qMedialABCHost* host, QWidget* parent = nullptr);
  ~qSlicerMedialABCModuleWidget() override;

  /// Refreshes every control from the scene and its parameter node.
  void updateGUIFromMRML();
  /// Writes the inputs and parameters the controls show into the parameter node.
  void updateMRMLFromGUI();

  /// The sample case of `dir` (truth.json's root clicks; its meshes already in the scene): inputs,
  /// roots, then Apply.
  bool openSampleCase(const QString& dir, QString* error);
  bool isBusy() const;
  QString reportTables() const;
  /// The scene was replaced: a run going on is discarded and the pipeline dropped, so nothing of the
  /// previous case is published into the new scene (its own result nodes stay as loaded).
  void sceneReplaced();
  /// Why the last run failed or was cancelled; empty after a successful one.
  QString lastRunError() const { return this->LastRunError; }

public slots:
  void apply();
  void cancel();

private:
  void buildInputs(class QVBoxLayout* layout);
  void buildThresholds(class QVBoxLayout* layout);
  void buildSegments(class QVBoxLayout* layout);
  void buildObstructions(class QVBoxLayout* layout);
  void buildView(class QVBoxLayout* layout);

  vtkMRMLMedialABCParameterNode* parameterNode() const;
  /// The roots markups node of an artery model, made when missing.
  std::string rootsNodeFor(const std::string& modelID);
  std::string obstructionsNode(bool create);
  std::string splitPointsNode(bool create);
  /// Model nodes that are not outputs of the module.
  std::vector<std::string> inputModelIDs() const;
  std::string currentRootArtery() const;

  void setPickMode(int mode);
  void onPick(const double point[3], const std::string& nodeID);
  void onRootSpinBoxChanged();
  /// Whether obstructions can be added or moved (results to check them against); else says so.
  bool canPlaceObstructions();
  void addObstruction(const medialabc::Vec3& p);
  void removeSelectedObstruction();
  void onObstructionEdited(int row, int column);
  void onSegmentItemChanged();
  void onSegmentSelectionChanged();
  void onDeltaSliderMoved(int value);
  void onThetaSliderMoved(int value);
  void onThresholdControlsChanged();
  /// A re-run of the stale stages when results exist, coalesced over quick slider moves.
  void requestRun();
  void startRun();
  void onRunFinished(bool success, const QString& error, bool cancelled);
  /// The pipeline's results (and the obstructions' answer) into the scene, then the view and the GUI.
  /// Returns why the obstructions could not be answered (then only the results are shown), or empty.
  QString publishResults();
  /// Replaces the obstruction points; a change the query refuses is undone, and said so.
  void setObstructions(const std::vector<medialabc::Vec3>& points, const QString& what);
  void applyViewSettings();
  void updatePlots();
  void updateStageTree();
  void updateSegmentTree();
  void updateObstructionTable();
  void updateHighlight();
  void updateClipping();
  double sliderToDelta(int value) const;
  int deltaToSlider(double delta) const;

  qMedialABCHost* Host;
  qSlicerMedialABCPipelineRunner* Runner;
  QTimer* RunTimer;
  bool RunPending = false;
  QString LastRunError;
  bool Updating = false;
  int PickMode = 0; // 0 none, 1 root, 2 obstruction, 3 split point, 4 move the selected obstruction
  QMap<QString, QString> RootsOfModel; // artery model ID -> its roots markups node ID
  std::vector<double> DeltaRange{1e-3, 10.0};

  QListWidget* ArteryList;
  QComboBox* LVCombo;
  QComboBox* RootArteryCombo;
  QDoubleSpinBox* RootSpin[3];
  QPushButton* PlaceRootButton;
  QPushButton* ApplyButton;
  QPushButton* CancelButton;
  QProgressBar* Progress;
  QLabel* ProgressLabel;
  QTreeWidget* StageTree;

  QCheckBox* DeltaMinAuto;
  QSlider* DeltaMinSlider;
  QDoubleSpinBox* DeltaMinSpin;
  QComboBox* ThetaMaxMode;
  QSlider* ThetaMaxSlider;
  QDoubleSpinBox* ThetaMaxSpin;
  QComboBox* PlotArteryCombo;
  qSlicerMedialABCDeltaProfilePlot* DeltaPlot;
  qSlicerMedialABCAngleHistogramPlot* AnglePlot;

  QTreeWidget* SegmentTree;
  QLabel* SegmentCountLabel;
  QPushButton* SplitPointButton;
  QPushButton* ClearSplitPointsButton;

  QPushButton* PlaceObstructionButton;
  QDoubleSpinBox* ObstructionSpin[3];
  QPushButton* AddObstructionButton;
  QPushButton* RemoveObstructionButton;
  QPushButton* MoveObstructionButton;
  QTableWidget* ObstructionTable;
  QLabel* ObstructionMessage;

  struct Layer
  {
    QCheckBox* visible;
    QSlider* opacity;
  };
  Layer ArteryLayer, CenterlineLayer, LVLayer;
  QCheckBox* ClipCheck;
  QComboBox* ClipAxis;
  QSlider* ClipSlider;
  vtkSmartPointer<vtkPlane> ClipPlane;
  vtkSmartPointer<vtkActor> HighlightCenterline, HighlightArtery;
};
