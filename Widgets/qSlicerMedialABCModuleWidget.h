// SPDX-License-Identifier: AGPL-3.0-or-later
// The MedialABC module panel: inputs and root picking, Apply / Cancel with progress, the thresholds
// with the plots of Appendices A and B, the segment tree, obstructions and the myocardium at risk,
// the AHA 17-segment bull's-eye and the report, view layers and an LV clipping plane. It composes one
// widget per section (Inputs, Thresholds, SegmentTree, Obstructions, Report, View; laid out in
// Resources/UI/qSlicerMedialABCModuleWidget.ui) and
// wires them to the scene and the runner. The panel holds no algorithm: every control writes the
// scene's parameter node (updateMRMLFromGUI), every scene change refreshes the controls
// (updateGUIFromMRML), and the run itself is qSlicerMedialABCPipelineRunner's.
#pragma once

#include "Types.h"

#include <QMap>
#include <QWidget>

#include <memory>
#include <string>
#include <vector>

class QTimer;
class qMedialABCHost;
class qSlicerMedialABCPipelineRunner;
class vtkMRMLMedialABCParameterNode;
namespace medialabc {
struct AhaTable;
}
struct qSlicerMedialABCSegmentationChoice;
namespace Ui {
class qSlicerMedialABCModuleWidget;
}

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
  /// File > Open segmentation: reads the labelmap `path` (the reader's message in `error` on failure), asks
  /// in qSlicerMedialABCSegmentationDialog which label is which, then loadSegmentation(). False with
  /// `error` empty when the user cancelled.
  bool openSegmentation(const QString& path, QString* error);
  /// The meshes of `choice`'s labels of `path`, made by the logic (which reads the file once for all of
  /// them), added to the scene as input models named STEM#label and made the inputs, with the logic
  /// kept for the next run. With an aorta, each artery that touches it gets its ostium as its root. False
  /// with the logic's message when one cannot be made: nothing is added then.
  bool loadSegmentation(const QString& path, const qSlicerMedialABCSegmentationChoice& choice, QString* error);
  bool isBusy() const;
  QString reportTables() const;
  /// The AHA report of the results and the obstruction points shown into the existing folder `dir`, as
  /// `medialabc report` writes it from the result folder it also writes (dir/result, with the panel's
  /// sensitivity sweep, run first when there are obstructions and it is not of them): report.pdf,
  /// bullseye.png, aha17.tsv + schema, and sensitivity.png with obstructions. The page names the result
  /// folder as `shownAs`/result (the folder `dir` will become). False with the reason in `error` (no
  /// results, no LV, a run going on, a file that cannot be written).
  bool writeReport(const QString& dir, const QString& shownAs, QString* error);
  /// Why writeReport() would refuse before writing anything (a run going on, no results, no LV); empty if it would not.
  QString whyNoReport() const;
  /// The panel's Export report: writeReport() into a new folder `dir` (or an empty one, or one a report
  /// was exported to before), which appears only when everything was written.
  bool exportReport(const QString& dir, QString* error);
  /// The sensitivity sweep of the obstruction points shown (SweepSensitivity on the logic: 25 settings);
  /// its range shows in the report section until the results or the points change.
  bool runSensitivitySweep(QString* error);
  /// The scene was replaced: a run going on is discarded and the logic dropped, so nothing of the
  /// previous case is published into the new scene (its own result nodes stay as loaded).
  void sceneReplaced();
  /// Why the last run failed or was cancelled; empty after a successful one.
  QString lastRunError() const { return this->LastRunError; }

public slots:
  void apply();
  void cancel();

private:
  /// What a left click in the 3D view does.
  enum class PickMode
  {
    None,
    Root,            // the ostium of the artery chosen in Inputs
    Obstruction,     // a new obstruction point
    SplitPoint,      // a manual split point of the medial axis
    MoveObstruction, // the new place of the obstruction selected in the table
  };

  void connectSections();
  vtkMRMLMedialABCParameterNode* parameterNode() const;
  /// The roots markups node of an artery model, made when missing.
  std::string rootsNodeFor(const std::string& modelID);
  /// Replaces the first root of an artery (the panel edits one root per artery; further roots of a
  /// forest are kept).
  void setFirstRoot(const std::string& modelID, const medialabc::Vec3& p);

  void setPickMode(PickMode mode);
  void onPick(const double point[3], const std::string& nodeID);
  void onRootSpinBoxChanged();
  /// Whether obstructions can be added or moved (results to check them against); else says so.
  bool canPlaceObstructions();
  void addObstruction(const medialabc::Vec3& p);
  void removeSelectedObstruction();
  void onObstructionEdited(int row, int column);
  void onSegmentItemChanged();
  void onThresholdControlsChanged();
  /// A re-run of the stale stages when results exist, coalesced over quick slider moves.
  void requestRun();
  void startRun();
  void onRunFinished(bool success, const QString& error, bool cancelled);
  /// The logic's results (and the obstructions' answer) into the scene, then the view and the GUI.
  /// Returns why the obstructions could not be answered (then only the results are shown), or empty.
  QString publishResults();
  /// Replaces the obstruction points; a change the query refuses is undone, and said so.
  void setObstructions(const std::vector<medialabc::Vec3>& points, const QString& what);
  void updatePlots();
  void updateStageTree();
  /// The bull's-eye of `aha` (the scene's AHA table of the results and `obstructions`; null: none, for
  /// the reason `why`), the volumes and the sensitivity range.
  void updateReport(const std::vector<medialabc::Vec3>& obstructions, const medialabc::AhaTable* aha, const QString& why);
  /// The obstruction points the scene holds (the ones the results answer).
  std::vector<medialabc::Vec3> sceneObstructions() const;

  std::unique_ptr<Ui::qSlicerMedialABCModuleWidget> UI;
  qMedialABCHost* Host;
  qSlicerMedialABCPipelineRunner* Runner;
  QTimer* RunTimer;
  bool RunPending = false;
  QString LastRunError;
  bool Updating = false;
  PickMode Picking = PickMode::None;
  QMap<QString, QString> RootsOfModel; // artery model ID -> its roots markups node ID
  std::vector<medialabc::Vec3> SweepPoints; // the points of the logic's last sensitivity sweep
};
