// SPDX-License-Identifier: AGPL-3.0-or-later
#include "HeartPipeline.h"

#include "ArterySegmentation.h"
#include "DelaunayLV.h"
#include "LVSegmentation.h"
#include "Propagation.h"
#include "Tetrahedralization.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <limits>

namespace medialabc {
namespace {

template <typename F>
void Timed(StageRecord& record, long long size, F&& work)
{
  const auto start = std::chrono::steady_clock::now();
  work();
  record.ran = true;
  record.size = size;
  record.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

AxisForest BuildAxisForest(const std::vector<const ArteryPipeline*>& arteries, std::vector<int>& offsets)
{
  AxisForest f;
  offsets.clear();
  int segmentBase = 0;
  for (std::size_t a = 0; a < arteries.size(); ++a)
  {
    const ArteryResult& r = arteries[a]->Result();
    offsets.push_back(segmentBase);
    std::vector<int> global(r.axis.parent.size(), -1);
    for (std::size_t n = 0; n < r.axis.parent.size(); ++n)
      if (r.axis.Contains(int(n)))
      {
        global[n] = f.NodeCount();
        f.position.push_back(r.axisPosition[n]);
        f.radius.push_back(r.radius[n]);
        f.segment.push_back(segmentBase + r.segments.segmentOfNode[n]);
        f.artery.push_back(int(a));
        f.localNode.push_back(int(n));
        f.parent.push_back(-1);
      }
    for (std::size_t n = 0; n < r.axis.parent.size(); ++n)
      if (r.axis.parent[n] >= 0)
        f.parent[global[n]] = global[r.axis.parent[n]];
    for (const auto& nodes : r.segments.nodes)
      f.segmentEnd.push_back(global[nodes.back()]);
    segmentBase += r.segments.Count();
  }
  return f;
}

HeartPipeline::HeartPipeline() = default;
HeartPipeline::~HeartPipeline() = default;

ArteryPipeline& HeartPipeline::AddArtery(std::string name, std::string file, SurfaceMesh raw)
{
  arteries_.push_back(std::make_unique<ArteryPipeline>(std::move(name), std::move(file), std::move(raw)));
  forestStale_ = lvSegmentsStale_ = true;
  return *arteries_.back();
}

void HeartPipeline::SetLV(std::string file, SurfaceMesh raw)
{
  lvFile_ = std::move(file);
  lvRaw_ = std::move(raw);
  hasLV_ = true;
  lvMeshStale_ = lvSegmentsStale_ = true;
}

void HeartPipeline::SetParameters(const HeartParameters& p)
{
  if (p.lvAssignment != parameters_.lvAssignment || p.noTerritorySegments != parameters_.noTerritorySegments)
    lvSegmentsStale_ = true;
  if (p.repairLV != parameters_.repairLV || p.lvTets != parameters_.lvTets)
    lvMeshStale_ = true;
  if (p.aha != parameters_.aha)
  {
    const std::lock_guard<std::mutex> lock(ahaMutex_);
    aha_ = AhaCache();
  }
  parameters_ = p;
}

const HeartPipeline::AhaCache& HeartPipeline::Aha() const
{
  const std::lock_guard<std::mutex> lock(ahaMutex_);
  if (!aha_.found && aha_.error.empty())
  {
    try
    {
      if (!hasLV_)
        throw Error("no LV: the AHA segments need one");
      aha_.frame = FindAhaFrame(lv_.tets, forest_, parameters_.aha);
      aha_.segment = AhaSegments(lv_.tets, aha_.frame);
      aha_.found = true;
    }
    catch (const Error& e)
    {
      aha_.error = e.what();
      if (aha_.error.empty())
        aha_.error = "no AHA frame";
    }
  }
  return aha_;
}

const AhaFrame& HeartPipeline::AhaFrameOfLV() const
{
  const AhaCache& a = Aha();
  if (!a.found)
    throw Error(a.error);
  return a.frame;
}

const std::vector<int>& HeartPipeline::AhaSegmentsOfLV() const
{
  const AhaCache& a = Aha();
  if (!a.found)
    throw Error(a.error);
  return a.segment;
}

std::vector<std::string> HeartPipeline::InputFiles() const
{
  std::vector<std::string> files;
  for (const auto& a : arteries_)
    files.push_back(a->File());
  if (hasLV_)
    files.push_back(lvFile_);
  return files;
}

std::vector<const ArteryPipeline*> HeartPipeline::Arteries() const
{
  std::vector<const ArteryPipeline*> view;
  for (const auto& a : arteries_)
    view.push_back(a.get());
  return view;
}

const StageRecord& HeartPipeline::LVRecord(const std::string& stage) const
{
  return stage == "check" ? checkRecord_ : stage == "tets-lv" ? tetsRecord_ : segmentRecord_;
}

void HeartPipeline::WarnIfApart()
{
  const std::string prefix = "the LV lies ";
  auto& w = lv_.diagnostics.warnings;
  w.erase(std::remove_if(w.begin(), w.end(), [&](const std::string& s) { return s.rfind(prefix, 0) == 0; }), w.end());
  const NodeLocator& lvVertices = *lvVertexLocator_;
  double gap = std::numeric_limits<double>::infinity();
  for (int g = 0; g < forest_.NodeCount() && gap > 20.0; ++g) // a node near the LV ends the search
    gap = std::min(gap, Distance(forest_.position[g], lv_.surface.points[lvVertices.Nearest(forest_.position[g])]) -
                          forest_.radius[g]);
  // Coronary arteries run on the epicardium; a gap of centimetres means different frames or units.
  if (gap > 20.0)
    w.push_back(prefix + std::to_string(int(gap)) + " mm from the nearest artery: are the meshes in the same frame?");
}

void HeartPipeline::UpdateLVMesh(const ProgressCallback& progress)
{
  auto proceed = [&](const char* stage) {
    if (progress && !progress(-1, stage))
      throw Cancelled(lvFile_ + ": cancelled before stage " + stage);
  };
  proceed("check");
  Timed(checkRecord_, 0, [&] { lv_.surface = CheckedSurface(lvRaw_, lvFile_, parameters_.repairLV, lv_.diagnostics); });
  checkRecord_.size = lv_.diagnostics.faces;
  proceed("tets-lv");
  Timed(tetsRecord_, 0, [&] {
    lv_.tetsMethod = parameters_.lvTets;
    lv_.tets = lv_.tetsMethod == LVTets::Cdt ? ConstrainedDelaunay(lv_.surface, lvFile_)
                                             : InteriorDelaunay(lv_.surface, lvFile_);
    lv_.faceTet = SurfaceFaceTets(lv_.tets, lv_.surface);
    lv_.tetVolume.resize(lv_.tets.tets.size());
    lv_.tetCentre.resize(lv_.tets.tets.size());
    lv_.volume = 0.0;
    for (std::size_t t = 0; t < lv_.tets.tets.size(); ++t)
    {
      lv_.volume += lv_.tetVolume[t] = TetVolume(lv_.tets, int(t));
      lv_.tetCentre[t] = TetCentroid(lv_.tets, int(t));
    }
  });
  tetsRecord_.size = (long long)lv_.tets.tets.size();
  std::vector<int> ids(lv_.surface.points.size());
  for (std::size_t i = 0; i < ids.size(); ++i)
    ids[i] = int(i);
  lvVertexLocator_ = std::make_unique<NodeLocator>(lv_.surface.points, ids);
  lvNearest_.Clear();
  lvMeshStale_ = false;
  lvSegmentsStale_ = true;
}

void HeartPipeline::Update(const ProgressCallback& progress)
{
  {
    const std::lock_guard<std::mutex> lock(ahaMutex_); // the frame is of the results this Update() makes
    aha_ = AhaCache();
  }
  checkRecord_.ran = tetsRecord_.ran = segmentRecord_.ran = false;
  // The LV mesh stages need nothing from the arteries: they run on a second thread meanwhile.
  std::exception_ptr lvError, arteryError;
  std::thread lvThread;
  if (hasLV_ && lvMeshStale_)
    lvThread = std::thread([&] {
      try
      {
        UpdateLVMesh(progress);
      }
      catch (...)
      {
        lvError = std::current_exception();
      }
    });
  // Artery k's update; its error, if any, goes to errors[k]. Any stage that ran changes the axis,
  // also in an update cancelled or failed part way.
  std::vector<std::exception_ptr> errors(arteries_.size());
  std::vector<char> ran(arteries_.size(), 0);
  auto updateArtery = [&](std::size_t k) {
    try
    {
      arteries_[k]->Update(progress, int(k));
    }
    catch (...)
    {
      errors[k] = std::current_exception();
    }
    for (int s = 0; s < kStageCount; ++s)
      ran[k] = ran[k] || arteries_[k]->Record(Stage(s)).ran;
  };
  if (lvThread.joinable()) // the LV's tets have the second core: the arteries take turns on this one
  {
    for (std::size_t k = 0; k < arteries_.size() && !(k > 0 && errors[k - 1]); ++k)
      updateArtery(k);
  }
  else // no LV mesh to build (a threshold change, or no LV): the arteries are independent, a thread each
  {
    std::vector<std::thread> others;
    for (std::size_t k = 1; k < arteries_.size(); ++k)
      others.emplace_back(updateArtery, k);
    if (!arteries_.empty())
      updateArtery(0);
    for (auto& t : others)
      t.join();
  }
  for (std::size_t k = 0; k < arteries_.size(); ++k)
  {
    forestStale_ = forestStale_ || ran[k];
    if (errors[k] && !arteryError)
      arteryError = errors[k];
  }
  if (lvThread.joinable())
    lvThread.join();
  if (arteryError) // the arteries come first on the command line: their problem is reported first
    std::rethrow_exception(arteryError);
  if (lvError)
    std::rethrow_exception(lvError);

  if (forestStale_ || forest_.NodeCount() == 0)
  {
    forest_ = BuildAxisForest(Arteries(), segmentOffsets_);
    forestStale_ = false;
    lvSegmentsStale_ = true;
  }
  for (int s : parameters_.noTerritorySegments)
    if (s < 0 || s >= int(forest_.segmentEnd.size()))
      throw Error("--no-territory " + std::to_string(s) + ": there is no such segment (0.." +
                  std::to_string(int(forest_.segmentEnd.size()) - 1) + ")");
  if (!hasLV_)
    return;

  if (lvSegmentsStale_)
  {
    if (progress && !progress(-1, "segment-lv"))
      throw Cancelled(lvFile_ + ": cancelled before stage segment-lv");
    Timed(segmentRecord_, (long long)lv_.tets.tets.size(), [&] {
      std::vector<int> supplying;
      for (int g = 0; g < forest_.NodeCount(); ++g)
        if (std::find(parameters_.noTerritorySegments.begin(), parameters_.noTerritorySegments.end(),
                      forest_.segment[g]) == parameters_.noTerritorySegments.end())
          supplying.push_back(g);
      if (supplying.empty())
        throw Error("every segment is marked as supplying no myocardium");
      lv_.tetNode = lvNearest_.Assign(lv_.tetCentre, forest_.position, supplying);
      if (parameters_.lvAssignment == Assignment::Paper)
      {
        std::vector<Vec3> nodes;
        for (int g : supplying)
          nodes.push_back(forest_.position[g]);
        std::vector<int> surfaceVertices;
        std::vector<char> onSurface(lv_.tets.points.size(), 0);
        for (const auto& tri : lv_.surface.triangles)
          for (int v : tri)
            onSurface[v] = 1;
        for (std::size_t v = 0; v < onSurface.size(); ++v)
          if (onSurface[v])
            surfaceVertices.push_back(int(v));
        std::vector<std::pair<int, int>> seeds = InitialLVAssociation(lv_.tets, surfaceVertices, nodes);
        for (auto& [tet, k] : seeds)
          k = supplying[k];
        const std::vector<int> grown = PropagateAssignment(lv_.tets, seeds, forest_.position, forest_.segment);
        for (std::size_t t = 0; t < grown.size(); ++t)
          if (grown[t] >= 0) // a cell no seed reaches keeps its nearest node
            lv_.tetNode[t] = grown[t];
      }
      WarnIfApart();
      lv_.nodeVolume.assign(forest_.NodeCount(), 0.0);
      for (std::size_t t = 0; t < lv_.tetNode.size(); ++t)
        lv_.nodeVolume[lv_.tetNode[t]] += lv_.tetVolume[t];
      index_ = std::make_unique<TerritoryIndex>(forest_, lv_.nodeVolume, lv_.volume);
    });
    lvSegmentsStale_ = false;
  }
}

std::vector<int> HeartPipeline::LVFaceNodes() const
{
  std::vector<int> node(lv_.faceTet.size(), -1);
  for (std::size_t f = 0; f < node.size(); ++f)
    if (lv_.faceTet[f] >= 0)
      node[f] = lv_.tetNode[lv_.faceTet[f]];
  return node;
}

std::vector<int> HeartPipeline::ArteryFaceNodes(int a) const
{
  const ArteryResult& r = arteries_[a]->Result();
  std::vector<int> global(r.axis.parent.size(), -1); // local node -> global node
  for (int g = 0; g < forest_.NodeCount(); ++g)
    if (forest_.artery[g] == a)
      global[forest_.localNode[g]] = g;
  std::vector<int> node(r.faceTet.size(), -1);
  for (std::size_t f = 0; f < node.size(); ++f)
  {
    const int tet = r.faceTet[f];
    const int local = tet < 0 ? -1 : r.tetNode[tet];
    if (local >= 0 && local < int(global.size()))
      node[f] = global[local];
  }
  return node;
}

} // namespace medialabc
