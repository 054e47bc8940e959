// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCPipelineRunner.h"

#include "HeartPipeline.h"

#include <QMetaObject>
#include <QThread>

#include <atomic>
#include <memory>

using namespace medialabc;

namespace {

bool Equal(const SurfaceMesh& a, const SurfaceMesh& b)
{
  return a.points == b.points && a.triangles == b.triangles;
}

} // namespace

qSlicerMedialABCPipelineRunner::qSlicerMedialABCPipelineRunner(QObject* parent)
  : QObject(parent)
{
}

qSlicerMedialABCPipelineRunner::~qSlicerMedialABCPipelineRunner()
{
  if (this->Thread)
  {
    this->CancelRequested = true;
    this->Logic->Cancel();
    this->Thread->wait();
    delete this->Thread;
  }
}

bool qSlicerMedialABCPipelineRunner::sameMeshes(const RunInputs& inputs) const
{
  if (!this->Logic || inputs.arteries.size() != this->ArteryMeshes.size() || inputs.hasLV != this->HasLV)
    return false;
  for (std::size_t a = 0; a < inputs.arteries.size(); ++a)
    if (!Equal(inputs.arteries[a].mesh, this->ArteryMeshes[a]))
      return false;
  return !inputs.hasLV || Equal(inputs.lv, this->LVMesh);
}

bool qSlicerMedialABCPipelineRunner::start(const RunInputs& inputs, const std::vector<std::vector<Vec3>>& splitPoints)
{
  if (this->Thread)
    return false;
  if (!this->sameMeshes(inputs))
  {
    this->Logic = vtkSmartPointer<vtkSlicerMedialABCLogic>::New();
    for (const RunInputs::Artery& a : inputs.arteries)
      this->Logic->AddArtery(a.mesh, a.file, "LPS");
    if (inputs.hasLV)
      this->Logic->SetLVSurface(inputs.lv, inputs.lvFile, "LPS");
    this->ArteryMeshes.clear();
    for (const RunInputs::Artery& a : inputs.arteries)
      this->ArteryMeshes.push_back(a.mesh);
    this->HasLV = inputs.hasLV;
    this->LVMesh = inputs.hasLV ? inputs.lv : SurfaceMesh{};
  }
  vtkSlicerMedialABCLogic* logic = this->Logic;
  for (int a = 0; a < logic->GetNumberOfArteries(); ++a)
  {
    logic->RemoveAllRootPoints(a);
    for (const Vec3& r : inputs.arteries[a].roots)
      logic->AddRootPoint(a, r[0], r[1], r[2]);
    logic->RemoveAllSplitPoints(a);
    if (a < int(splitPoints.size()))
      for (const Vec3& s : splitPoints[a])
        logic->AddSplitPoint(a, s[0], s[1], s[2]);
  }
  logic->SetParameters(inputs.common, inputs.heart);

  this->Results = false;
  this->Error.clear();
  this->Cancelled = false;
  this->CancelRequested = false;
  // One Update of the logic (the LV's check and tets-lv on a second thread beside the arteries); its
  // progress function reports each stage before it runs; cancel() stops the run there.
  const int steps = logic->GetNumberOfArteries() * logic->GetNumberOfStages() + (logic->HasLVSurface() ? 3 : 0);
  std::vector<QString> names;
  for (int a = 0; a < logic->GetNumberOfArteries(); ++a)
    names.push_back(QString::fromStdString(logic->GetArteryName(a)));
  auto started = std::make_shared<std::atomic<int>>(0);
  logic->SetProgressFunction([this, logic, names, steps, started](int a, const char* stage) {
    if (this->CancelRequested) // asked for before the thread had reached Update()
      logic->Cancel();
    const int step = (*started)++;
    const QString what = (a < 0 ? QString("the LV") : names[a]) + ": " + stage;
    QMetaObject::invokeMethod(this, [this, step, steps, what] { emit this->progress(step, steps, what); });
  });
  this->Thread = QThread::create([this, logic] {
    if (logic->Update())
    {
      this->Cancelled = this->CancelRequested.load(); // asked for after the last stage had started
      this->Results = !this->Cancelled;
    }
    else if (logic->GetLastUpdateCancelled() || this->CancelRequested)
      this->Cancelled = true;
    else
      this->Error = QString::fromStdString(logic->GetLastErrorMessage());
  });
  connect(this->Thread, &QThread::finished, this, &qSlicerMedialABCPipelineRunner::onThreadFinished);
  this->Thread->start();
  return true;
}

bool qSlicerMedialABCPipelineRunner::adopt(vtkSlicerMedialABCLogic* logic)
{
  if (this->Thread)
    return false;
  this->Logic = logic;
  this->Results = false;
  const HeartPipeline& heart = logic->GetPipeline();
  this->ArteryMeshes.clear();
  for (const ArteryPipeline* a : heart.Arteries())
    this->ArteryMeshes.push_back(a->Input());
  this->HasLV = heart.HasLV();
  this->LVMesh = heart.HasLV() ? heart.LVInput() : SurfaceMesh{};
  return true;
}

void qSlicerMedialABCPipelineRunner::cancel()
{
  this->CancelRequested = true;
  if (this->Logic)
    this->Logic->Cancel();
}

void qSlicerMedialABCPipelineRunner::reset()
{
  this->Results = false;
  if (this->Thread)
  {
    this->cancel();
    this->Discard = true; // the logic goes when the thread is done with it
    return;
  }
  this->Logic = nullptr;
  this->ArteryMeshes.clear();
  this->HasLV = false;
  this->LVMesh = SurfaceMesh{};
}

void qSlicerMedialABCPipelineRunner::onThreadFinished()
{
  this->Thread->wait();
  delete this->Thread;
  this->Thread = nullptr;
  if (this->Discard)
  {
    this->Discard = false;
    this->Error.clear();
    this->Cancelled = true;
    this->reset();
  }
  if (!this->Error.isEmpty())
    this->Logic = nullptr; // the stage cache of a logic whose run threw is not to be trusted
  emit this->progress(1, 1, QString());
  emit this->finished(this->Results, this->Error, this->Cancelled);
}

int qSlicerMedialABCPipelineRunner::nearestArtery(const Vec3& p) const
{
  return this->hasComputed() ? this->Logic->FindNearestArtery(p[0], p[1], p[2]) : -1;
}
