// SPDX-License-Identifier: AGPL-3.0-or-later
// Runs the module logic (vtkSlicerMedialABCLogic::Update) off the GUI thread for the module panel.
// It holds the logic between runs, so its stage cache makes a threshold change re-run only the stages
// after it; new input meshes start a new logic. One run at a time; the logic may be read only while no
// run is going on (isBusy() false), and only from the GUI thread.
#pragma once

#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkSlicerMedialABCLogic.h"

#include <QObject>
#include <QString>

#include <vtkSmartPointer.h>

#include <atomic>
#include <memory>
#include <vector>

class QThread;

class qSlicerMedialABCPipelineRunner : public QObject
{
  Q_OBJECT
public:
  explicit qSlicerMedialABCPipelineRunner(QObject* parent = nullptr);
  ~qSlicerMedialABCPipelineRunner() override;

  /// Starts a run on `inputs`; `splitPoints[a]` are artery a's manual split points (§5.1). False when a
  /// run is going on.
  bool start(const medialabc::RunInputs& inputs, const std::vector<std::vector<medialabc::Vec3>>& splitPoints);
  /// Takes `logic`, whose inputs were set (from a labelmap: it keeps how they were made), as the logic of
  /// the next run on the same meshes; its roots, split points and parameters are set by start(). False
  /// when a run is going on.
  bool adopt(vtkSlicerMedialABCLogic* logic);
  /// Asks the run to stop before its next stage; its result is then discarded (finished(false, ..., true)).
  void cancel();
  bool isBusy() const { return this->Thread != nullptr; }
  /// Whether the logic holds the results of a successful run.
  bool hasResults() const { return this->Results && !this->isBusy(); }
  /// Whether the logic has computed the axes once (a cancelled re-run included), so that a parameter
  /// change re-runs only the stale stages.
  bool hasComputed() const { return !this->isBusy() && this->Logic && this->Logic->HasMedialAxes(); }
  /// Drops the logic and its results (the scene was replaced); a run going on is cancelled and its
  /// result discarded when it ends (finished(false, "", true)).
  void reset();
  /// Whether the run going on is one reset() discards.
  bool isDiscarding() const { return this->Discard; }
  /// The logic of the last run, for reading its results (its stage records, thresholds, plots); null
  /// before the first run and after reset() or a failed run.
  vtkSlicerMedialABCLogic* logic() const { return this->Logic; }
  /// The artery whose wall is nearest to p, -1 before the logic has computed the axes.
  int nearestArtery(const medialabc::Vec3& p) const;

signals:
  /// `step` of `steps` stages started; `what` names the one starting now ("FILE: stage", "the LV: tets-lv").
  void progress(int step, int steps, const QString& what);
  void finished(bool success, const QString& error, bool cancelled);

private:
  bool sameMeshes(const medialabc::RunInputs& inputs) const;
  void onThreadFinished();

  vtkSmartPointer<vtkSlicerMedialABCLogic> Logic;
  std::vector<medialabc::SurfaceMesh> ArteryMeshes; // of the logic, to tell new inputs from a re-run
  bool HasLV = false;
  medialabc::SurfaceMesh LVMesh;
  QThread* Thread = nullptr;
  std::atomic<bool> CancelRequested{false};
  // Written by the run's thread; Error is read only after that thread has finished.
  std::atomic<bool> Results{false};
  QString Error;
  std::atomic<bool> Cancelled{false};
  bool Discard = false; // GUI thread only
};
