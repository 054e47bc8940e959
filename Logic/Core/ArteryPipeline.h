// SPDX-License-Identifier: AGPL-3.0-or-later
// The stages of one artery, `check` through `segment-artery`, with a stage cache: changing a
// parameter marks only the stages after it stale (a root: from `forward`; delta_min: from `shave`;
// theta_max: from `straighten`), so the CDT and the graph are never rebuilt for a threshold.
#pragma once

#include "AdjacencyGraph.h"
#include "AxisSegmentation.h"
#include "ForwardTree.h"
#include "HairShaving.h"
#include "JunctionPlacement.h"
#include "LogNormalFit.h"
#include "MeshCheck.h"
#include "NearestUpdate.h"
#include "Recentering.h"
#include "Straightening.h"
#include "SurfaceQuery.h"
#include "Types.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace medialabc {

enum class Stage
{
  Check,
  Cdt,
  Graph,
  Forward,
  Backward,
  Outrageous,
  Shave,
  Straighten,
  Prune,
  Recenter,
  Junction,
  SegmentAxis,
  SegmentArtery,
  Count
};
constexpr int kStageCount = int(Stage::Count);
const char* StageName(Stage stage);
/// The artery stage of that name (as StageName gives it), -1 for any other name (null too).
int StageIndex(const char* name);

/// Called before each stage runs, with the artery's index (-1: the LV) and the stage's name; false
/// stops the update there (it throws Cancelled). May be called from several threads at once (the LV's
/// mesh stages beside the arteries; each artery its own when the LV mesh is already built).
using ProgressCallback = std::function<bool(int artery, const char* stage)>;

struct ArteryParameters
{
  std::vector<Vec3> rootPoints;             // picked points, mm, in the mesh frame
  std::optional<double> deltaMin;           // mm; unset: the mean of the delta_i (Appendix A)
  double deltaMinScale = 1.0;               // delta_min used = this x (deltaMin or the mean): the sensitivity sweep
  std::optional<double> thetaMaxDegrees;    // set: used as is; unset: the percentile below
  double thetaMaxPercentile = 95.0;         // of the log-normal fit of the nodal angles (Appendix B)
  bool prune = true;                        // the extra `prune` stage
  bool recenter = true;                     // the extra `recenter` stage
  bool placeJunctions = true;               // the extra `junction` stage
  std::vector<Vec3> splitPoints;            // manual split points (§5.1), snapped to the nearest axis node
  Assignment assignment = Assignment::Nearest; // `segment-artery`
  bool repair = false;                      // `check` repairs what it can (MeshRepair)
};

/// Throws Error naming `file` unless the parameters are usable: points finite and within
/// ±kCoordinateLimitMm, delta_min finite and >= 0, theta_max in (0, 180], the percentile in (0, 100).
void RequireValid(const ArteryParameters& p, const std::string& file);

struct StageRecord
{
  bool ran = false;      // recomputed by the last Update()
  double milliseconds = 0.0;
  long long size = 0;    // what the stage produced: faces, tets, links, tree nodes, segments
};

/// Everything the stages produced, as flat arrays indexed by node (= tet) ids.
struct ArteryResult
{
  SurfaceMesh surface;             // cleaned, outward oriented
  MeshDiagnostics diagnostics;
  TetMesh tets;
  AdjacencyGraph graph;
  std::vector<int> rootNodes;
  ForwardTree forward;
  Tree backward, outrageous, shaved, straightened;
  HairContributions contributions;
  double deltaMin = 0.0;
  NodalAngles nodalAngles;
  LogNormal angleFit;
  double thetaMax = 0.0;
  std::vector<Vec3> loopCuts;      // with genus > 0: where `prune` opened the axis's loops at their narrowest
  Tree pruned;                     // straightened, loops re-opened, then pruned
  std::vector<Vec3> centred;       // node positions after `recenter` (circumcentres where it is off)
  std::vector<double> centredRadius; // per node of `pruned`: distance to the wall at `centred`, mm
  Tree axis;                       // the medial axis: `pruned` with branch points at the take-offs
  std::vector<Vec3> axisPosition;  // node positions after `junction`
  std::vector<double> radius;      // per node: distance to the wall, mm (0 off the axis)
  std::vector<JunctionMove> junctionMoves; // the side branches `junction` moved
  AxisSegments segments;
  std::vector<Vec3> cycleCuts;     // with genus > 0: where the axis's loops were cut open
  std::vector<int> tetNode;        // per tet: the axis node it is assigned to
  std::vector<int> faceTet;        // per surface triangle: its tet
};

class ArteryPipeline
{
public:
  ArteryPipeline(std::string name, std::string file, SurfaceMesh raw);
  ~ArteryPipeline();

  void SetParameters(const ArteryParameters& parameters);
  const ArteryParameters& Parameters() const { return parameters_; }

  /// Runs the stale stages; throws Error (naming the file) on bad input. `progress` (may be empty) hears
  /// of each stage before it runs, as artery `index`; a stage it stops stays stale for the next Update.
  void Update(const ProgressCallback& progress = {}, int index = 0);

  const std::string& Name() const { return name_; }
  const std::string& File() const { return file_; }
  /// The mesh as given, before `check`.
  const SurfaceMesh& Input() const { return raw_; }
  const ArteryResult& Result() const { return result_; }
  const StageRecord& Record(Stage stage) const { return records_[int(stage)]; }
  const SurfaceQuery& Surface() const { return *query_; }

private:
  void Run(Stage stage);

  std::string name_, file_;
  SurfaceMesh raw_;
  ArteryParameters parameters_;
  ArteryResult result_;
  std::unique_ptr<SurfaceQuery> query_;
  RecenterCache recenterCache_;        // ray casts per node, kept across threshold changes
  std::vector<Vec3> radiusAt_;         // where radius[n] was last measured
  NearestAssignment tetNearest_;       // the last nearest-node assignment of the tets, to update
  std::vector<double> graphWall_;      // wall distance at each graph node's circumcentre (NaN: not yet)
  StageRecord records_[kStageCount];
  int firstStale_ = 0;
};

} // namespace medialabc
