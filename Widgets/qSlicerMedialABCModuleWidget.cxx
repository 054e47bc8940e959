// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCModuleWidget.h"
#include "ui_qSlicerMedialABCModuleWidget.h"

#include "qSlicerMedialABCDemoCase.h"
#include "qSlicerMedialABCModule.h"
#include "qSlicerMedialABCPipelineRunner.h"
#include "qSlicerMedialABCSceneNodes.h"
#include "qSlicerMedialABCSegmentationDialog.h"
#include "FromPolyData.h"
#include "AhaReport.h"
#include "HeartPipeline.h"
#include "IO/LabelmapReader.h"
#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkMRMLMedialABCScene.h"
#include "vtkSlicerMedialABCLogic.h"

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <QApplication>
#include <QFileDialog>
#include <QIcon>
#include <QMessageBox>
#include <QStringList>
#include <QTimer>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>

using namespace medialabc;
using namespace qSlicerMedialABCSceneNodes;
using Node = vtkMRMLMedialABCParameterNode;

namespace {

/// The wait cursor while the GUI thread reads a labelmap or makes its meshes (seconds for a CT's).
struct WaitCursor
{
  WaitCursor() { QApplication::setOverrideCursor(Qt::WaitCursor); }
  ~WaitCursor() { QApplication::restoreOverrideCursor(); }
};

std::vector<double> Values(vtkDoubleArray* array)
{
  std::vector<double> values(std::size_t(array->GetNumberOfValues()));
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    values[std::size_t(i)] = array->GetValue(i);
  return values;
}

} // namespace

qSlicerMedialABCModuleWidget::qSlicerMedialABCModuleWidget(qMedialABCHost* host, QWidget* parent)
  : QWidget(parent)
  , UI(new Ui::qSlicerMedialABCModuleWidget)
  , Host(host)
  , Runner(new qSlicerMedialABCPipelineRunner(this))
  , RunTimer(new QTimer(this))
{
  // The resources are in a static library, whose initialisers the linker may drop: registered here.
  Q_INIT_RESOURCE(qSlicerMedialABCModule);
  this->UI->setupUi(this);
  this->setWindowIcon(QIcon(":/Icons/MedialABC.png"));
  this->UI->SegmentsSection->setHost(host);
  this->UI->ObstructionsSection->setHost(host);
  this->UI->ViewSection->setHost(host);
  this->connectSections();

  this->RunTimer->setSingleShot(true);
  this->RunTimer->setInterval(120);
  connect(this->RunTimer, &QTimer::timeout, this, &qSlicerMedialABCModuleWidget::startRun);
  connect(this->Runner, &qSlicerMedialABCPipelineRunner::progress, this, [this](int step, int steps, const QString& what) {
    this->UI->InputsSection->setProgress(step, steps, what);
  });
  connect(this->Runner, &qSlicerMedialABCPipelineRunner::finished, this, &qSlicerMedialABCModuleWidget::onRunFinished);
  this->Host->setPickHandler([this](const double p[3], const std::string& id) { this->onPick(p, id); });
  this->updateGUIFromMRML();
}

qSlicerMedialABCModuleWidget::~qSlicerMedialABCModuleWidget()
{
  this->Host->setPickHandler({});
}

void qSlicerMedialABCModuleWidget::connectSections()
{
  qSlicerMedialABCInputsWidget* inputs = this->UI->InputsSection;
  connect(inputs, &qSlicerMedialABCInputsWidget::inputsChanged, this, [this] {
    if (this->Updating)
      return;
    this->updateMRMLFromGUI();
    this->updateGUIFromMRML();
  });
  connect(inputs, &qSlicerMedialABCInputsWidget::rootArteryChanged, this, [this] {
    if (!this->Updating)
      this->updateGUIFromMRML();
  });
  connect(inputs, &qSlicerMedialABCInputsWidget::rootEdited, this, &qSlicerMedialABCModuleWidget::onRootSpinBoxChanged);
  connect(inputs, &qSlicerMedialABCInputsWidget::placeRootToggled, this,
          [this](bool on) { this->setPickMode(on ? PickMode::Root : PickMode::None); });
  connect(inputs, &qSlicerMedialABCInputsWidget::applyClicked, this, &qSlicerMedialABCModuleWidget::apply);
  connect(inputs, &qSlicerMedialABCInputsWidget::cancelClicked, this, &qSlicerMedialABCModuleWidget::cancel);

  qSlicerMedialABCThresholdsWidget* thresholds = this->UI->ThresholdsSection;
  connect(thresholds, &qSlicerMedialABCThresholdsWidget::plotArteryChanged, this, [this] { this->updatePlots(); });
  connect(thresholds, &qSlicerMedialABCThresholdsWidget::thresholdsChanged, this,
          &qSlicerMedialABCModuleWidget::onThresholdControlsChanged);

  qSlicerMedialABCSegmentTreeWidget* segments = this->UI->SegmentsSection;
  connect(segments, &qSlicerMedialABCSegmentTreeWidget::segmentTicked, this, &qSlicerMedialABCModuleWidget::onSegmentItemChanged);
  connect(segments, &qSlicerMedialABCSegmentTreeWidget::splitPointToggled, this,
          [this](bool on) { this->setPickMode(on ? PickMode::SplitPoint : PickMode::None); });
  connect(segments, &qSlicerMedialABCSegmentTreeWidget::clearSplitPointsClicked, this, [this] {
    const std::string id = SplitPointsNode(this->Host->scene(), false);
    if (id.empty())
      return;
    this->Host->scene()->RemoveNode(id);
    this->Host->sceneModified();
    this->requestRun();
  });

  qSlicerMedialABCReportWidget* report = this->UI->ReportSection;
  connect(report, &qSlicerMedialABCReportWidget::sweepClicked, this, [this] {
    QString error;
    if (!this->runSensitivitySweep(&error))
      this->Host->showStatusMessage("MedialABC: no sensitivity sweep: " + error);
  });
  connect(report, &qSlicerMedialABCReportWidget::exportClicked, this, [this] {
    const QString dir = QFileDialog::getSaveFileName(this, "Export report folder", "MedialABC-report", QString(), nullptr,
                                                     QFileDialog::ShowDirsOnly);
    QString error;
    if (!dir.isEmpty() && !this->exportReport(dir, &error))
      QMessageBox::warning(this, "Export report", error);
  });

  qSlicerMedialABCObstructionsWidget* obstructions = this->UI->ObstructionsSection;
  connect(obstructions, &qSlicerMedialABCObstructionsWidget::placeToggled, this,
          [this](bool on) { this->setPickMode(on ? PickMode::Obstruction : PickMode::None); });
  connect(obstructions, &qSlicerMedialABCObstructionsWidget::addClicked, this,
          [this] { this->addObstruction(this->UI->ObstructionsSection->typedPoint()); });
  connect(obstructions, &qSlicerMedialABCObstructionsWidget::moveToggled, this,
          [this](bool on) { this->setPickMode(on ? PickMode::MoveObstruction : PickMode::None); });
  connect(obstructions, &qSlicerMedialABCObstructionsWidget::removeClicked, this,
          &qSlicerMedialABCModuleWidget::removeSelectedObstruction);
  connect(obstructions, &qSlicerMedialABCObstructionsWidget::cellEdited, this, &qSlicerMedialABCModuleWidget::onObstructionEdited);
}

// --- scene and parameter node ---------------------------------------------------------------------------

vtkMRMLMedialABCParameterNode* qSlicerMedialABCModuleWidget::parameterNode() const
{
  return this->Host->scene()->GetParameterNode();
}

std::string qSlicerMedialABCModuleWidget::rootsNodeFor(const std::string& modelID)
{
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const QString known = this->RootsOfModel.value(QString::fromStdString(modelID));
  if (!known.isEmpty() && scene->GetMarkups(known.toStdString()))
    return known.toStdString();
  const std::string id = AddRootsNode(scene, modelID);
  this->RootsOfModel[QString::fromStdString(modelID)] = QString::fromStdString(id);
  return id;
}

void qSlicerMedialABCModuleWidget::setFirstRoot(const std::string& modelID, const Vec3& p)
{
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  MRMLMarkups* roots = scene->GetMarkups(this->rootsNodeFor(modelID));
  std::vector<Vec3> points = PointsFromMarkups(*roots);
  if (points.empty())
    points.push_back(p);
  else
    points[0] = p;
  SetMarkupsPoints(*roots, points, scene->GetModel(modelID)->name + "-root");
}

void qSlicerMedialABCModuleWidget::updateMRMLFromGUI()
{
  if (this->Updating)
    return;
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const qSlicerMedialABCInputsWidget* inputs = this->UI->InputsSection;
  // Inputs: the ticked arteries in list order, each with its roots list.
  node->RemoveNodeReferenceIDs(Node::ArteryModelRole());
  node->RemoveNodeReferenceIDs(Node::ArteryRootsRole());
  for (const std::string& model : inputs->checkedArteries())
  {
    node->AddNodeReferenceID(Node::ArteryModelRole(), model);
    node->AddNodeReferenceID(Node::ArteryRootsRole(), this->rootsNodeFor(model));
  }
  node->RemoveNodeReferenceIDs(Node::LVModelRole());
  const std::string lv = inputs->lvModel();
  if (!lv.empty() && scene->GetModel(lv))
    node->SetNodeReferenceID(Node::LVModelRole(), lv);

  const qSlicerMedialABCThresholdsWidget* thresholds = this->UI->ThresholdsSection;
  node->SetDeltaMinMode(thresholds->deltaMinAuto() ? Node::DeltaMinModeAuto : Node::DeltaMinModeValue);
  if (!thresholds->deltaMinAuto())
    node->SetDeltaMin(thresholds->deltaMin());
  const bool percentile = thresholds->thetaMaxPercentile();
  node->SetThetaMaxMode(percentile ? Node::ThetaMaxModePercentile : Node::ThetaMaxModeDegrees);
  if (percentile)
    node->SetThetaMaxPercentile(thresholds->thetaMax());
  else
    node->SetThetaMaxDegrees(thresholds->thetaMax());

  node->SetNoTerritorySegments(this->UI->SegmentsSection->noTerritorySegments());
}

void qSlicerMedialABCModuleWidget::updateGUIFromMRML()
{
  this->Updating = true;
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  qSlicerMedialABCInputsWidget* inputs = this->UI->InputsSection;

  std::set<std::string> arteries;
  std::vector<qSlicerMedialABCInputsWidget::Model> arteryModels;
  QStringList arteryNames;
  for (int n = 0; n < node->GetNumberOfNodeReferences(Node::ArteryModelRole()); ++n)
  {
    const std::string artery = node->GetNthNodeReferenceID(Node::ArteryModelRole(), n);
    arteries.insert(artery);
    const std::string roots = node->GetNthNodeReferenceID(Node::ArteryRootsRole(), n);
    if (!roots.empty())
      this->RootsOfModel[QString::fromStdString(artery)] = QString::fromStdString(roots);
    if (const MRMLModel* m = scene->GetModel(artery))
    {
      arteryModels.push_back({m->id, m->name});
      arteryNames << QString::fromStdString(m->name);
    }
  }
  std::vector<qSlicerMedialABCInputsWidget::Model> models;
  for (const std::string& id : InputModelIDs(scene))
    models.push_back({id, scene->GetModel(id)->name});
  inputs->setModels(models, arteries, node->GetNodeReferenceID(Node::LVModelRole()));
  inputs->setRootArteries(arteryModels);
  const MRMLMarkups* roots = nullptr;
  const std::string rootArtery = inputs->currentRootArtery();
  if (!rootArtery.empty() && this->RootsOfModel.contains(QString::fromStdString(rootArtery)))
    roots = scene->GetMarkups(this->RootsOfModel.value(QString::fromStdString(rootArtery)).toStdString());
  inputs->setRoot(roots ? PointsFromMarkups(*roots) : std::vector<Vec3>{});

  const bool busy = this->Runner->isBusy();
  inputs->setRunControls(!busy && !arteries.empty(), busy);

  // delta_min: the value used by the last run where it is automatic.
  double delta = node->GetDeltaMin();
  if (node->GetDeltaMinMode() == Node::DeltaMinModeAuto && this->Runner->hasResults() &&
      this->Runner->logic()->GetNumberOfArteries() > 0)
    delta = this->Runner->logic()->GetDeltaMinUsed(0);
  const bool percentile = node->GetThetaMaxMode() == Node::ThetaMaxModePercentile;
  this->UI->ThresholdsSection->setThresholds(node->GetDeltaMinMode() == Node::DeltaMinModeAuto, delta, percentile,
                                             percentile ? node->GetThetaMaxPercentile() : node->GetThetaMaxDegrees());
  this->UI->ThresholdsSection->setPlotArteries(arteryNames);
  this->Updating = false;

  this->UI->SegmentsSection->updateGUIFromMRML();
  this->UI->ObstructionsSection->updateGUIFromMRML();
  this->updatePlots();
}

// --- running --------------------------------------------------------------------------------------------

bool qSlicerMedialABCModuleWidget::isBusy() const
{
  return this->Runner->isBusy() || this->RunTimer->isActive() || this->RunPending;
}

void qSlicerMedialABCModuleWidget::apply()
{
  this->updateMRMLFromGUI();
  this->startRun();
}

void qSlicerMedialABCModuleWidget::cancel()
{
  this->RunPending = false;
  this->RunTimer->stop();
  this->Runner->cancel();
  this->UI->InputsSection->setMessage("cancelling: the run stops before its next stage");
}

void qSlicerMedialABCModuleWidget::sceneReplaced()
{
  this->RunPending = false;
  this->RunTimer->stop();
  this->Runner->reset();
  this->LastRunError.clear();
  this->UI->ObstructionsSection->clearMessage();
  this->updateStageTree();
  this->updateReport({}, nullptr, "no results yet");
}

void qSlicerMedialABCModuleWidget::requestRun()
{
  // Before the first Apply (or while a run of a replaced scene is discarded), controls only set
  // parameters; after a cancelled re-run, a change runs again.
  if (!this->Runner->hasComputed() && !(this->Runner->isBusy() && !this->Runner->isDiscarding()))
    return;
  this->RunTimer->start();
}

void qSlicerMedialABCModuleWidget::startRun()
{
  if (this->Runner->isBusy())
  {
    this->RunPending = true; // once more when this run is done, with the latest parameters
    return;
  }
  RunInputs inputs;
  try
  {
    inputs = GetSceneInputs(this->Host->scene());
  }
  catch (const std::exception& e)
  {
    this->UI->InputsSection->setMessage(QString("cannot run: %1").arg(e.what()));
    this->LastRunError = QString("cannot run: %1").arg(e.what());
    this->Host->showStatusMessage(QString("MedialABC: %1").arg(e.what()));
    return;
  }
  std::vector<std::vector<Vec3>> split(inputs.arteries.size());
  const std::string splitID = SplitPointsNode(this->Host->scene(), false);
  if (!splitID.empty() && this->Runner->hasComputed())
    for (const Vec3& p : PointsFromMarkups(*this->Host->scene()->GetMarkups(splitID)))
    {
      const int a = this->Runner->nearestArtery(p);
      if (a >= 0 && a < int(split.size()))
        split[a].push_back(p);
    }
  this->Runner->start(inputs, split);
  this->UI->InputsSection->setRunControls(false, true);
  this->UI->ReportSection->setSweepEnabled(false); // the logic is the runner's until it is done
  this->UI->ReportSection->setExportEnabled(false);
  this->Host->showStatusMessage("MedialABC: running");
}

void qSlicerMedialABCModuleWidget::onRunFinished(bool success, const QString& error, bool cancelled)
{
  qSlicerMedialABCInputsWidget* inputs = this->UI->InputsSection;
  inputs->setRunControls(true, false);
  this->LastRunError = success ? QString() : cancelled ? QString("the run was cancelled") : error;
  if (cancelled)
    inputs->setMessage("cancelled; the results shown are the previous ones");
  else if (!success)
  {
    inputs->setMessage("failed: " + error);
    this->Host->showStatusMessage("MedialABC failed: " + error);
  }
  else
  {
    inputs->clearMessage();
    this->publishResults();
  }
  this->updateStageTree();
  if (this->RunPending)
  {
    this->RunPending = false;
    this->startRun();
  }
}

QString qSlicerMedialABCModuleWidget::publishResults()
{
  if (!this->Runner->hasResults())
    return {};
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  vtkSlicerMedialABCLogic* logic = this->Runner->logic();
  const std::string obstructionID = ObstructionsNode(this->Host->scene(), false);
  std::vector<Vec3> obstructions;
  if (!obstructionID.empty())
    obstructions = PointsFromMarkups(*scene->GetMarkups(obstructionID));
  QString message;
  if (!obstructions.empty() && !logic->HasLVSurface())
  {
    message = "obstruction points need an LV";
    obstructions.clear();
  }
  AhaTable aha; // the scene's AHA table, for the bull's-eye
  std::string ahaError = "the segments are the LV's: give an LV mesh";
  try
  {
    SetSceneResults(scene, logic, obstructions, &aha, &ahaError);
  }
  catch (const std::exception& e)
  {
    message = e.what();
    obstructions.clear();
    try
    {
      SetSceneResults(scene, logic, {}, &aha, &ahaError);
    }
    catch (const std::exception& e2)
    {
      this->UI->InputsSection->setMessage(QString("cannot show the results: %1").arg(e2.what()));
      this->Host->showStatusMessage(QString("MedialABC: cannot show the results: %1").arg(e2.what()));
    }
  }
  this->UI->ObstructionsSection->setMessage(message);
  this->updateReport(obstructions, aha.rows.empty() ? nullptr : &aha, QString::fromStdString(ahaError));
  this->Host->showStatusMessage(QString("MedialABC: %1 segments%2").arg(logic->GetNumberOfSegments()).arg(
    logic->HasLVSurface() ? QString(", LV %1 mL").arg(logic->GetLVVolume() / 1000.0, 0, 'f', 1) : QString()));
  this->UI->ViewSection->applyViewSettings();
  this->updateGUIFromMRML();
  return message;
}

void qSlicerMedialABCModuleWidget::updateStageTree()
{
  qSlicerMedialABCInputsWidget* inputs = this->UI->InputsSection;
  inputs->clearStages();
  if (!this->Runner->hasResults())
    return;
  vtkSlicerMedialABCLogic* logic = this->Runner->logic();
  auto stage = [logic](int artery, const char* name) {
    return qSlicerMedialABCInputsWidget::Stage{name, logic->GetStageRecomputed(artery, name),
                                               logic->GetStageMilliseconds(artery, name), logic->GetStageSize(artery, name)};
  };
  for (int a = 0; a < logic->GetNumberOfArteries(); ++a)
  {
    std::vector<qSlicerMedialABCInputsWidget::Stage> stages;
    for (int s = 0; s < vtkSlicerMedialABCLogic::GetNumberOfStages(); ++s)
      stages.push_back(stage(a, vtkSlicerMedialABCLogic::GetStageName(s)));
    inputs->addStages(this->UI->ThresholdsSection->plotArteryName(a), stages, true);
  }
  if (logic->HasLVSurface())
  {
    std::vector<qSlicerMedialABCInputsWidget::Stage> stages;
    for (const char* s : {"check", "tets-lv", "segment-lv"}) // artery -1: the LV's stages
      stages.push_back(stage(-1, s));
    inputs->addStages("LV", stages, false);
  }
}

// --- thresholds -----------------------------------------------------------------------------------------

void qSlicerMedialABCModuleWidget::onThresholdControlsChanged()
{
  if (this->Updating)
    return;
  Node* node = this->parameterNode();
  const bool percentile = this->UI->ThresholdsSection->thetaMaxPercentile();
  const bool modeChanged = percentile != (node->GetThetaMaxMode() == Node::ThetaMaxModePercentile);
  if (modeChanged)
  {
    // Switching modes starts from the other mode's stored value (or the value now in use).
    node->SetThetaMaxMode(percentile ? Node::ThetaMaxModePercentile : Node::ThetaMaxModeDegrees);
    if (node->GetThetaMaxMode() == Node::ThetaMaxModeDegrees && this->Runner->hasResults() &&
        this->Runner->logic()->GetNumberOfArteries())
      node->SetThetaMaxDegrees(this->Runner->logic()->GetThetaMaxUsed(0));
    this->updateGUIFromMRML();
  }
  this->updateMRMLFromGUI();
  this->updateGUIFromMRML();
  this->requestRun();
}

void qSlicerMedialABCModuleWidget::updatePlots()
{
  if (this->Runner->isBusy())
    return; // the plots keep the last answer while the next one is computed
  qSlicerMedialABCThresholdsWidget* thresholds = this->UI->ThresholdsSection;
  const int a = thresholds->plotArtery();
  vtkSlicerMedialABCLogic* logic = this->Runner->logic();
  if (!this->Runner->hasResults() || a < 0 || a >= logic->GetNumberOfArteries())
  {
    thresholds->clearPlots();
    return;
  }
  // The slider spans the delta_i of all arteries (log scale), the threshold being common to them.
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  vtkNew<vtkDoubleArray> deltas;
  for (int k = 0; k < logic->GetNumberOfArteries(); ++k)
  {
    logic->GetDeltaProfile(k, deltas);
    for (double d : Values(deltas))
      if (d > 0)
        lo = std::min(lo, d), hi = std::max(hi, d);
  }
  if (hi > lo)
    thresholds->setDeltaRange(lo, hi);
  vtkNew<vtkDoubleArray> angles;
  logic->GetDeltaProfile(a, deltas);
  logic->GetNodalAngles(a, angles);
  thresholds->setPlots(Values(deltas), logic->GetDeltaMinUsed(a), Values(angles), logic->GetLogNormalMu(a),
                       logic->GetLogNormalSigma(a), logic->GetThetaMaxUsed(a));
}

// --- segments -------------------------------------------------------------------------------------------

void qSlicerMedialABCModuleWidget::onSegmentItemChanged()
{
  this->updateMRMLFromGUI();
  this->requestRun();
}

// --- sample case and report ---------------------------------------------------------------------------------

bool qSlicerMedialABCModuleWidget::openSampleCase(const QString& dir, QString* error)
{
  qSlicerMedialABCDemoCase demo;
  if (!qSlicerMedialABCDemoCase::Read(dir, &demo, error))
    return false;
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  auto modelNamed = [&](const QString& name) -> std::string {
    std::string found;
    for (const MRMLModel& m : scene->GetModels())
      if (m.name == name.toStdString())
        found = m.id; // the latest of that name
    return found;
  };
  Node* node = this->parameterNode();
  node->RemoveNodeReferenceIDs(Node::ArteryModelRole());
  node->RemoveNodeReferenceIDs(Node::ArteryRootsRole());
  for (const qSlicerMedialABCDemoCase::Artery& artery : demo.arteries)
  {
    const std::string model = modelNamed(artery.mesh);
    if (model.empty() || !artery.hasRootClick)
    {
      *error = demo.file + ": artery " + artery.name + " has no loaded mesh or no root_click";
      return false;
    }
    const std::string roots = this->rootsNodeFor(model);
    SetMarkupsPoints(*scene->GetMarkups(roots), {artery.rootClick}, scene->GetModel(model)->name + "-root");
    node->AddNodeReferenceID(Node::ArteryModelRole(), model);
    node->AddNodeReferenceID(Node::ArteryRootsRole(), roots);
  }
  const std::string lv = modelNamed(demo.lvMesh);
  node->RemoveNodeReferenceIDs(Node::LVModelRole());
  if (!lv.empty())
    node->SetNodeReferenceID(Node::LVModelRole(), lv);
  this->Host->sceneModified();
  this->updateGUIFromMRML();
  this->apply();
  return true;
}

// --- segmentations in ------------------------------------------------------------------------------------

namespace {
const char* const kBusyMessage = "a run is going on: wait for it to end, or cancel it, before opening a segmentation";
}

bool qSlicerMedialABCModuleWidget::openSegmentation(const QString& path, QString* error)
{
  if (this->Runner->isBusy())
  {
    *error = kBusyMessage; // before the file is read, rather than after the user chose its labels
    return false;
  }
  std::vector<qSlicerMedialABCLabel> labels;
  try
  {
    const WaitCursor wait;
    labels = ListLabels(ReadLabelmap(path.toStdString())); // the voxels go once they are counted
  }
  catch (const std::exception& e)
  {
    *error = QString::fromStdString(e.what());
    return false;
  }
  if (labels.empty())
  {
    *error = path + ": no voxel has a label other than 0";
    return false;
  }
  qSlicerMedialABCSegmentationDialog dialog(path, std::move(labels), true, this);
  error->clear();
  if (dialog.exec() != QDialog::Accepted)
    return false;
  return this->loadSegmentation(path, dialog.choice(), error);
}

bool qSlicerMedialABCModuleWidget::loadSegmentation(const QString& path, const qSlicerMedialABCSegmentationChoice& choice,
                                                    QString* error)
{
  if (this->Runner->isBusy())
  {
    *error = kBusyMessage;
    return false;
  }
  if (choice.arteries.empty())
  {
    *error = path + ": no label was chosen as an artery";
    return false;
  }
  const WaitCursor wait;
  const std::string file = path.toStdString();
  vtkNew<vtkSlicerMedialABCLogic> logic;
  auto refused = [&] { // the logic's line, naming the file where it does not
    const QString message = QString::fromStdString(logic->GetLastErrorMessage());
    *error = message.startsWith(path) ? message : path + ": " + message;
    return false;
  };
  for (const std::string& label : choice.arteries)
    if (logic->AddArteryFromLabelmap(file.c_str(), label.c_str()) < 0)
      return refused();
  if (!choice.lv.empty() && !logic->SetLVSurfaceFromLabelmap(file.c_str(), choice.lv.c_str()))
    return refused();
  // With the aorta, the logic finds each artery's ostium now (where its label touches the aorta's).
  if (!choice.aorta.empty() && !logic->SetAortaFromLabelmap(file.c_str(), choice.aorta.c_str()))
    return refused();

  // The meshes as the logic made them, as model nodes: the run's inputs are then these very meshes,
  // so the runner keeps this logic (and what it records of the labelmap) for the next run.
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const HeartPipeline& heart = logic->GetPipeline();
  const std::string stem = std::filesystem::path(file).stem().string();
  auto addModel = [scene, &stem](const SurfaceMesh& mesh, const std::string& label) {
    MRMLModel model;
    model.name = stem + "#" + label;
    model.polyData = PolyDataFromSurface(mesh);
    model.display.color = {0.9, 0.8, 0.7}; // as File > Open mesh shows a mesh
    return scene->AddModel(std::move(model));
  };
  Node* node = this->parameterNode();
  node->RemoveNodeReferenceIDs(Node::ArteryModelRole());
  node->RemoveNodeReferenceIDs(Node::ArteryRootsRole());
  int automatic = 0;
  for (std::size_t a = 0; a < choice.arteries.size(); ++a)
  {
    const std::string model = addModel(heart.Artery(int(a)).Input(), choice.arteries[a]);
    const std::string roots = this->rootsNodeFor(model);
    node->AddNodeReferenceID(Node::ArteryModelRole(), model);
    node->AddNodeReferenceID(Node::ArteryRootsRole(), roots);
    // The ostium as the artery's root, shown and movable as a picked one; the run given this point is
    // the run the logic makes from its automatic root.
    Vec3 ostium;
    if (logic->GetAutomaticRoot(int(a), ostium.data()))
    {
      SetMarkupsPoints(*scene->GetMarkups(roots), {ostium}, scene->GetModel(model)->name + "-root");
      ++automatic;
    }
  }
  node->RemoveNodeReferenceIDs(Node::LVModelRole());
  if (heart.HasLV())
    node->SetNodeReferenceID(Node::LVModelRole(), addModel(heart.LVInput(), choice.lv));
  this->Runner->adopt(logic);
  this->LastRunError.clear();
  this->Host->sceneModified();
  this->updateGUIFromMRML();
  const QString made = QString("%1 made from %2")
                         .arg(heart.HasLV() ? "the artery and LV meshes" : "the artery meshes", QString::fromStdString(stem));
  const int arteries = int(choice.arteries.size());
  if (choice.aorta.empty())
    this->UI->InputsSection->setMessage(made + ": pick each artery's root, then Apply");
  else if (automatic == arteries)
    this->UI->InputsSection->setMessage(made + ", the roots found where the arteries touch the aorta: Apply");
  else
    this->UI->InputsSection->setMessage(QString("%1; %2 of %3 arteries do not touch the aorta: pick their roots, then Apply")
                                          .arg(made)
                                          .arg(arteries - automatic)
                                          .arg(arteries));
  return true;
}

QString qSlicerMedialABCModuleWidget::reportTables() const
{
  return ReportTables(this->Host->scene());
}
