// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCPipelineRunner.h"

#include <QMetaObject>
#include <QThread>

#include <atomic>

#include <limits>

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
    this->Thread->wait();
    delete this->Thread;
  }
}

bool qSlicerMedialABCPipelineRunner::sameMeshes(const RunInputs& inputs) const
{
  if (!this->Heart || inputs.arteries.size() != this->ArteryMeshes.size() || inputs.hasLV != this->HasLV)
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
    this->Heart = std::make_unique<HeartPipeline>();
    SetPipelineInputs(*this->Heart, inputs);
    this->ArteryMeshes.clear();
    for (const RunInputs::Artery& a : inputs.arteries)
      this->ArteryMeshes.push_back(a.mesh);
    this->HasLV = inputs.hasLV;
    this->LVMesh = inputs.hasLV ? inputs.lv : SurfaceMesh{};
  }
  for (int a = 0; a < this->Heart->ArteryCount(); ++a)
  {
    ArteryParameters p = inputs.common;
    p.rootPoints = inputs.arteries[a].roots;
    p.splitPoints = a < int(splitPoints.size()) ? splitPoints[a] : std::vector<Vec3>{};
    this->Heart->Artery(a).SetParameters(p);
  }
  this->Heart->SetParameters(inputs.heart);

  this->Results = false;
  this->Error.clear();
  this->Cancelled = false;
  this->CancelRequested = false;
  HeartPipeline* heart = this->Heart.get();
  // One HeartPipeline::Update (the LV's check and cdt-lv on a second thread beside the arteries); its
  // progress callback reports each stage before it runs and stops the run there when Cancel was asked.
  const int steps = heart->ArteryCount() * kStageCount + (heart->HasLV() ? 3 : 0);
  this->Records.assign(heart->ArteryCount(), std::vector<StageRecord>(kStageCount));
  this->Thread = QThread::create([this, heart, steps] {
    std::atomic<int> started{0};
    auto progress = [this, heart, steps, &started](int a, const char* stage) {
      if (this->CancelRequested)
        return false;
      const int step = started++;
      const QString what = (a < 0 ? QString("the LV") : QString::fromStdString(heart->Artery(a).File())) + ": " + stage;
      QMetaObject::invokeMethod(this, [this, step, steps, what] { emit this->progress(step, steps, what); });
      return true;
    };
    try
    {
      heart->Update(progress);
      this->Cancelled = this->CancelRequested.load(); // asked for after the last stage had started
      this->Results = !this->Cancelled;
    }
    catch (const medialabc::Cancelled&)
    {
      this->Cancelled = true;
    }
    catch (const std::exception& e)
    {
      this->Error = QString::fromStdString(e.what());
    }
    for (int a = 0; a < heart->ArteryCount(); ++a)
      for (int s = 0; s < kStageCount; ++s)
        this->Records[a][s] = heart->Artery(a).Record(Stage(s));
  });
  connect(this->Thread, &QThread::finished, this, &qSlicerMedialABCPipelineRunner::onThreadFinished);
  this->Thread->start();
  return true;
}

void qSlicerMedialABCPipelineRunner::cancel()
{
  this->CancelRequested = true;
}

void qSlicerMedialABCPipelineRunner::reset()
{
  this->Results = false;
  if (this->Thread)
  {
    this->CancelRequested = true;
    this->Discard = true; // the pipeline goes when the thread is done with it
    return;
  }
  this->Heart.reset();
  this->ArteryMeshes.clear();
  this->HasLV = false;
  this->LVMesh = SurfaceMesh{};
  this->Records.clear();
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
    this->Heart.reset(); // the stage cache of a pipeline that threw is not to be trusted
  emit this->progress(1, 1, QString());
  emit this->finished(this->Results, this->Error, this->Cancelled);
}

int qSlicerMedialABCPipelineRunner::nearestArtery(const Vec3& p) const
{
  if (!this->hasComputed())
    return -1;
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int a = 0; a < this->Heart->ArteryCount(); ++a)
  {
    const double d = this->Heart->Artery(a).Surface().WallDistance(p);
    if (d < bestDistance)
      bestDistance = d, best = a;
  }
  return best;
}
