// SPDX-License-Identifier: AGPL-3.0-or-later
// The whole run: every artery's pipeline, then stages `tets-lv` and `segment-lv` (paper §5.3), where
// the LV tets go to the nodes of all arteries together, and the territory index behind `query`.
#pragma once

#include "AhaSegments.h"
#include "ArteryPipeline.h"
#include "NearestUpdate.h"
#include "NodeLocator.h"
#include "Territories.h"

#include <memory>
#include <mutex>

namespace medialabc {

struct HeartParameters
{
  Assignment lvAssignment = Assignment::Nearest;
  std::vector<int> noTerritorySegments; // global SegmentIds whose nodes supply no myocardium
  bool repairLV = false;
  AhaLandmarks aha; // the AHA frame's apex, base centre and anterior RV insertion, where the user gives them
  LVTets lvTets = LVTets::Delaunay; // how `tets-lv` makes the LV's tets
};

struct LVResult
{
  SurfaceMesh surface;
  MeshDiagnostics diagnostics;
  TetMesh tets;
  LVTets tetsMethod = LVTets::Delaunay; // how `tets` was made
  std::vector<int> faceTet;    // per LV surface triangle: its tet (SurfaceFaceTets)
  std::vector<double> tetVolume;
  std::vector<Vec3> tetCentre;    // centres of mass, for the assignment
  double volume = 0.0;         // sum of tet volumes, mm^3
  std::vector<int> tetNode;    // per LV tet: global axis node
  std::vector<double> nodeVolume; // per global node: LV volume assigned to it
};

class HeartPipeline
{
public:
  HeartPipeline();
  ~HeartPipeline();

  ArteryPipeline& AddArtery(std::string name, std::string file, SurfaceMesh raw);
  void SetLV(std::string file, SurfaceMesh raw);
  void SetParameters(const HeartParameters& parameters);

  /// Updates the arteries, then the LV stages that are stale. The LV's check and tets-lv run on a second
  /// thread beside the arteries; without them (a threshold change) each artery has a thread. Throws
  /// Error on bad input (the first artery's first), Cancelled when `progress` (see ProgressCallback)
  /// stops it; what ran is kept and the next Update goes on from there.
  void Update(const ProgressCallback& progress = {});

  int ArteryCount() const { return int(arteries_.size()); }
  ArteryPipeline& Artery(int i) { return *arteries_[i]; }
  const ArteryPipeline& Artery(int i) const { return *arteries_[i]; }
  std::vector<const ArteryPipeline*> Arteries() const;
  bool HasLV() const { return hasLV_; }
  const std::string& LVFile() const { return lvFile_; }
  /// The artery and LV file names given (for inputs given as meshes, their names).
  std::vector<std::string> InputFiles() const;
  /// The LV mesh as given, before `check`.
  const SurfaceMesh& LVInput() const { return lvRaw_; }
  const LVResult& LV() const { return lv_; }
  const HeartParameters& Parameters() const { return parameters_; }
  const std::vector<int>& SegmentOffsets() const { return segmentOffsets_; }
  const AxisForest& Forest() const { return forest_; }
  /// Only with an LV.
  const TerritoryIndex& Index() const { return *index_; }
  /// Per LV surface triangle: the global node its tet is assigned to (-1: none), for TerritoryIndex::MarkAtRisk.
  std::vector<int> LVFaceNodes() const;
  /// Per surface triangle of artery a: the global node its tet is assigned to (-1: none, or not on the axis).
  std::vector<int> ArteryFaceNodes(int a) const;
  /// LV stages: `check`, `tets-lv`, `segment-lv`.
  const StageRecord& LVRecord(const std::string& stage) const;
  /// The LV's AHA frame (FindAhaFrame from the LV's tets, the forest and the landmarks of the
  /// parameters) and each LV tet's segment (AhaSegments), found on first request after an Update() and
  /// kept until the next one. Throws Error, each time asked, when there is no frame (or no LV).
  const AhaFrame& AhaFrameOfLV() const;
  const std::vector<int>& AhaSegmentsOfLV() const;

private:
  /// Adds a warning to the LV diagnostics when no artery comes near the LV surface.
  void WarnIfApart();
  /// Stages `check` and `tets-lv` of the LV.
  void UpdateLVMesh(const ProgressCallback& progress);

  std::vector<std::unique_ptr<ArteryPipeline>> arteries_;
  std::string lvFile_;
  SurfaceMesh lvRaw_;
  bool hasLV_ = false, lvMeshStale_ = true, lvSegmentsStale_ = true;
  bool forestStale_ = true; // an axis changed since the forest was built
  HeartParameters parameters_;
  LVResult lv_;
  std::vector<int> segmentOffsets_;
  AxisForest forest_;
  std::unique_ptr<TerritoryIndex> index_;
  std::unique_ptr<NodeLocator> lvVertexLocator_; // LV surface vertices, for WarnIfApart
  /// The AHA frame and segments of the current results (AhaFrameOfLV): found once, on request.
  struct AhaCache
  {
    bool found = false;
    std::string error; // why there is no frame, once sought
    AhaFrame frame;
    std::vector<int> segment;
  };
  const AhaCache& Aha() const;
  mutable AhaCache aha_;
  mutable std::mutex ahaMutex_;
  NearestAssignment lvNearest_; // of the LV tets, kept for the next segment-lv
  StageRecord checkRecord_, tetsRecord_, segmentRecord_;
};

/// The forest of all arteries' axes; `offsets[a]` is artery a's first global SegmentId.
AxisForest BuildAxisForest(const std::vector<const ArteryPipeline*>& arteries, std::vector<int>& offsets);

} // namespace medialabc
