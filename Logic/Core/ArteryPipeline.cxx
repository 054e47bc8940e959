// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ArteryPipeline.h"

#include "ArterySegmentation.h"
#include "BackwardTree.h"
#include "CycleCuts.h"
#include "LoopRecut.h"
#include "OutrageousRemoval.h"
#include "Parallel.h"
#include "Propagation.h"
#include "Recentering.h"
#include "SpurPruning.h"
#include "Tetrahedralization.h"
#include "TreeUtils.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

namespace medialabc {

const char* StageName(Stage stage)
{
  static const char* names[kStageCount] = {"check",      "cdt",     "graph",      "forward",
                                           "backward",   "outrageous", "shave", "straighten",
                                           "prune",      "recenter",   "junction",   "segment-axis", "segment-artery"};
  return names[int(stage)];
}

int StageIndex(const char* name)
{
  for (int s = 0; name && s < kStageCount; ++s)
    if (std::strcmp(name, StageName(Stage(s))) == 0)
      return s;
  return -1;
}

ArteryPipeline::ArteryPipeline(std::string name, std::string file, SurfaceMesh raw)
  : name_(std::move(name)), file_(std::move(file)), raw_(std::move(raw))
{
}

ArteryPipeline::~ArteryPipeline() = default;

void RequireValid(const ArteryParameters& p, const std::string& file)
{
  for (const Vec3& r : p.rootPoints)
    RequireSaneCoordinates(r, file + ": root point");
  for (const Vec3& s : p.splitPoints)
    RequireSaneCoordinates(s, file + ": split point");
  if (p.deltaMin && !(std::isfinite(*p.deltaMin) && *p.deltaMin >= 0))
    throw Error(file + ": delta_min must be a finite length >= 0 mm");
  if (!(std::isfinite(p.deltaMinScale) && p.deltaMinScale > 0 && p.deltaMinScale <= 100))
    throw Error(file + ": the delta_min scale must lie in (0, 100]");
  if (p.thetaMaxDegrees && !(*p.thetaMaxDegrees > 0 && *p.thetaMaxDegrees <= 180))
    throw Error(file + ": theta_max must lie in (0, 180] degrees");
  if (!p.thetaMaxDegrees && !(p.thetaMaxPercentile > 0 && p.thetaMaxPercentile < 100))
    throw Error(file + ": the theta_max percentile must lie strictly between 0 and 100");
}

void ArteryPipeline::SetParameters(const ArteryParameters& p)
{
  Stage from = Stage::Count;
  auto stale = [&](Stage s) { from = std::min(from, s); };
  if (p.repair != parameters_.repair)
    stale(Stage::Check);
  if (p.rootPoints != parameters_.rootPoints)
    stale(Stage::Forward);
  if (p.deltaMin != parameters_.deltaMin || p.deltaMinScale != parameters_.deltaMinScale)
    stale(Stage::Shave);
  if (p.thetaMaxDegrees != parameters_.thetaMaxDegrees || p.thetaMaxPercentile != parameters_.thetaMaxPercentile)
    stale(Stage::Straighten);
  if (p.prune != parameters_.prune)
    stale(Stage::Prune);
  if (p.recenter != parameters_.recenter)
    stale(Stage::Recenter);
  if (p.placeJunctions != parameters_.placeJunctions)
    stale(Stage::Junction);
  if (p.splitPoints != parameters_.splitPoints)
    stale(Stage::SegmentAxis);
  if (p.assignment != parameters_.assignment)
    stale(Stage::SegmentArtery);
  parameters_ = p;
  firstStale_ = std::min(firstStale_, int(from));
}

void ArteryPipeline::Update(const ProgressCallback& progress, int index)
{
  for (auto& r : records_)
    r.ran = false;
  if (parameters_.rootPoints.empty())
    throw Error(file_ + ": no root point given for this artery");
  RequireValid(parameters_, file_);
  for (int s = firstStale_; s < kStageCount; ++s)
  {
    if (progress && !progress(index, StageName(Stage(s))))
      throw Cancelled(file_ + ": cancelled before stage " + StageName(Stage(s)));
    const auto start = std::chrono::steady_clock::now();
    Run(Stage(s));
    records_[s].ran = true;
    records_[s].milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    firstStale_ = s + 1;
  }
}

void ArteryPipeline::Run(Stage stage)
{
  ArteryResult& r = result_;
  long long& size = records_[int(stage)].size;
  switch (stage)
  {
    case Stage::Check:
      r.surface = CheckedSurface(raw_, file_, parameters_.repair, r.diagnostics);
      query_ = std::make_unique<SurfaceQuery>(r.surface);
      size = r.diagnostics.faces;
      break;
    case Stage::Cdt:
      r.tets = ConstrainedDelaunay(r.surface, file_);
      size = (long long)r.tets.tets.size();
      break;
    case Stage::Graph:
      r.graph = BuildAdjacencyGraph(r.tets);
      recenterCache_.Clear();
      radiusAt_.clear();
      graphWall_.clear();
      tetNearest_.Clear();
      r.faceTet = BoundaryFaceTets(r.tets, r.surface);
      size = r.graph.LinkCount();
      break;
    case Stage::Forward:
    {
      r.rootNodes.clear();
      for (const Vec3& p : parameters_.rootPoints)
      {
        const int node = FindRootNode(r.graph, r.tets, *query_, p, file_);
        if (std::find(r.rootNodes.begin(), r.rootNodes.end(), node) == r.rootNodes.end())
          r.rootNodes.push_back(node);
      }
      r.forward = ForwardDijkstra(r.graph, r.rootNodes);
      size = (long long)r.forward.tree.Size();
      break;
    }
    case Stage::Backward:
      r.backward = BackwardDijkstra(r.graph, r.forward);
      size = (long long)r.backward.Size();
      break;
    case Stage::Outrageous:
      r.outrageous = RemoveOutrageous(r.backward, r.graph.position, *query_, r.tets);
      size = (long long)r.outrageous.Size();
      break;
    case Stage::Shave:
      r.contributions = ComputeHairContributions(r.outrageous, LinkLengths(r.outrageous, r.graph.position));
      r.deltaMin = parameters_.deltaMin.value_or(r.contributions.MeanDelta()) * parameters_.deltaMinScale;
      r.shaved = ShaveHairs(r.outrageous, r.contributions, r.deltaMin);
      size = (long long)r.shaved.Size();
      break;
    case Stage::Straighten:
      r.nodalAngles = ComputeNodalAngles(r.shaved, r.graph.position);
      if (parameters_.thetaMaxDegrees)
      {
        r.thetaMax = *parameters_.thetaMaxDegrees;
        r.angleFit = r.nodalAngles.degrees.size() >= 2 ? FitLogNormal(r.nodalAngles.degrees) : LogNormal{};
      }
      else if (r.nodalAngles.degrees.size() >= 2)
      {
        r.angleFit = FitLogNormal(r.nodalAngles.degrees);
        r.thetaMax = std::min(180.0, LogNormalPercentile(r.angleFit, parameters_.thetaMaxPercentile)); // no angle exceeds 180°
      }
      else
        r.thetaMax = 180.0; // too few chain nodes to fit: nothing is bumpy
      r.straightened = Straighten(r.shaved, r.graph.position, r.thetaMax);
      size = (long long)r.straightened.Size();
      break;
    case Stage::Prune:
      r.loopCuts.clear();
      if (parameters_.prune)
      {
        // On a surface with handles the loops are opened at their narrowest first (LoopRecut.h).
        graphWall_.resize(r.graph.position.size(), std::numeric_limits<double>::quiet_NaN());
        auto wall = [&](int v) {
          if (std::isnan(graphWall_[v]))
            graphWall_[v] = query_->WallDistance(r.graph.position[v]);
          return graphWall_[v];
        };
        const Tree opened =
          r.diagnostics.genus > 0 ? RecutLoops(r.straightened, r.graph.position, wall, *query_, &r.loopCuts) : r.straightened;
        r.pruned = PruneSpurs(opened, r.graph.position, *query_, kSpurFactor, &graphWall_);
      }
      else
        r.pruned = r.straightened;
      size = (long long)r.pruned.Size();
      break;
    case Stage::Recenter:
      r.centred = parameters_.recenter ? Recenter(r.shaved, r.pruned, r.graph.position, *query_, r.tets, {}, &recenterCache_)
                                       : r.graph.position;
      r.centredRadius.resize(r.centred.size(), 0.0);
      radiusAt_.resize(r.centred.size(), Vec3{NAN, NAN, NAN});
      ParallelFor(int(r.pruned.parent.size()), [&](int n) {
        if (r.pruned.Contains(n) && r.centred[n] != radiusAt_[n])
        {
          r.centredRadius[n] = query_->WallDistance(r.centred[n]);
          radiusAt_[n] = r.centred[n];
        }
      });
      size = (long long)r.pruned.Size();
      break;
    case Stage::Junction:
      if (parameters_.placeJunctions)
      {
        PlacedJunctions placed = PlaceJunctions(r.pruned, r.centred, r.centredRadius, *query_, r.tets);
        r.axis = std::move(placed.axis);
        r.axisPosition = std::move(placed.position);
        r.radius = std::move(placed.radius);
        r.junctionMoves = std::move(placed.moves);
      }
      else
        r.axis = r.pruned, r.axisPosition = r.centred, r.radius = r.centredRadius, r.junctionMoves.clear();
      size = (long long)r.junctionMoves.size();
      break;
    case Stage::SegmentAxis:
    {
      const std::vector<int> axisNodes = Members(r.axis);
      const std::vector<int> splits = NearestNodes(parameters_.splitPoints, axisNodes, r.axisPosition);
      r.segments = SegmentAxis(r.axis, splits);
      size = r.segments.Count();
      // Where loops were cut: where `prune` opened them, and the cut ends it left (none near those).
      r.cycleCuts = r.loopCuts;
      if (r.diagnostics.genus > 0)
        for (const Vec3& c : FindCycleCuts(r.axis, r.axisPosition, r.radius))
          if (std::none_of(r.loopCuts.begin(), r.loopCuts.end(), [&](const Vec3& o) { return Distance(c, o) < 3.0; }))
            r.cycleCuts.push_back(c);
      break;
    }
    case Stage::SegmentArtery:
    {
      const std::vector<int> axisNodes = Members(r.axis);
      if (parameters_.assignment == Assignment::Nearest)
        r.tetNode = AssignTetsToNearestNode(r.tets, axisNodes, r.axisPosition, &tetNearest_);
      else
      {
        std::vector<std::pair<int, int>> seeds; // node id == the id of its own tet
        for (int n : axisNodes)
          seeds.push_back({n, n});
        r.tetNode = PropagateAssignment(r.tets, seeds, r.axisPosition, r.segments.segmentOfNode);
      }
      size = (long long)r.tetNode.size();
      break;
    }
    case Stage::Count:
      break;
  }
}

} // namespace medialabc
