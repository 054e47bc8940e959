// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCPipelineRunner.h"

#include <QMetaObject>
#include <QThread>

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
  // A first run goes artery by artery, which gives progress steps and places to stop at; a re-run
  // (thresholds, roots, split points) is one HeartPipeline::Update, which knows which axes changed.
  const bool firstRun = heart->Forest().NodeCount() == 0;
  const int steps = firstRun ? heart->ArteryCount() + 1 : 1;
  this->Records.assign(heart->ArteryCount(), std::vector<StageRecord>(kStageCount));
  this->Thread = QThread::create([this, heart, firstRun, steps] {
    auto record = [this, heart](int a) {
      for (int s = 0; s < kStageCount; ++s)
        this->Records[a][s] = heart->Artery(a).Record(Stage(s));
    };
    try
    {
      if (firstRun)
        for (int a = 0; a < heart->ArteryCount(); ++a)
        {
          QMetaObject::invokeMethod(this, [this, a, steps, name = QString::fromStdString(heart->Artery(a).File())] {
            emit this->progress(a, steps, name);
          });
          heart->Artery(a).Update();
          record(a);
          if (this->CancelRequested)
          {
            this->Cancelled = true;
            return;
          }
        }
      QMetaObject::invokeMethod(this, [this, steps, lv = heart->HasLV()] {
        emit this->progress(steps - 1, steps, lv ? "the LV (cdt-lv, segment-lv)" : "the axes");
      });
      heart->Update();
      if (!firstRun)
        for (int a = 0; a < heart->ArteryCount(); ++a)
          record(a);
      this->Cancelled = this->CancelRequested.load();
      this->Results = !this->Cancelled;
    }
    catch (const std::exception& e)
    {
      this->Error = QString::fromStdString(e.what());
    }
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
