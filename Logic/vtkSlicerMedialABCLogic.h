// SPDX-License-Identifier: AGPL-3.0-or-later
// The vtkObject facade of the Medial-ABC core (docs/DESIGN.md): vtkPolyData in; vtkPolyData,
// vtkUnstructuredGrid and vtkTable out. It owns a medialabc::HeartPipeline, whose stage cache makes a
// new delta_min re-run from `shave`, a new theta_max from `straighten`, a new root from `forward`; the
// CDTs, graphs and LV tets are never rebuilt for a threshold.
//
// Contract: every point (surfaces, roots, obstructions) is in LPS millimetres. The public API uses only
// VTK-wrappable types and no method lets an exception escape: a method that can fail on bad input returns
// false (or -1) and leaves one line in GetLastErrorMessage() -- the same text `medialabc run` prints after
// its "medialabc: " prefix. Outputs are built on first request after a successful Update() and belong to
// the logic (valid until the next Update()).
#pragma once

#include "Types.h"

#include <vtkObject.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkDoubleArray;
class vtkIntArray;
class vtkPoints;
class vtkPolyData;
class vtkTable;
class vtkUnstructuredGrid;
#ifndef __VTK_WRAP__
#include <nlohmann/json_fwd.hpp>
namespace medialabc {
class HeartPipeline;
struct ArteryParameters;
struct HeartParameters;
struct SensitivitySetting;
struct SurfaceMesh;
}
#endif

class vtkSlicerMedialABCLogic : public vtkObject
{
public:
  static vtkSlicerMedialABCLogic* New();
  vtkTypeMacro(vtkSlicerMedialABCLogic, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The core's medialabc::Assignment, the one definition of the assignment methods (as the parameter node's).
  enum AssignmentType
  {
    AssignmentNearest = int(medialabc::Assignment::Nearest), // exact nearest axis node (default)
    AssignmentPaper = int(medialabc::Assignment::Paper), // the paper's seed-propagate-resolve heuristic (§5.2, §5.3)
    Assignment_Last
  };
  static const char* GetAssignmentAsString(int assignment);
  /// -1 for an unknown name.
  static int GetAssignmentFromString(const char* name);

  /// The core's medialabc::LVTets: how stage `tets-lv` makes the LV's tets.
  enum LVTetsMethodType
  {
    LVTetsDelaunay = int(medialabc::LVTets::Delaunay), // the Delaunay cells inside the LV (default)
    LVTetsCdt = int(medialabc::LVTets::Cdt),           // TetGen's constrained Delaunay tetrahedralization
    LVTetsMethod_Last
  };
  static const char* GetLVTetsMethodAsString(int method);
  /// -1 for an unknown name.
  static int GetLVTetsMethodFromString(const char* name);

  /// Stage names of docs/DESIGN.md, in pipeline order (artery stages `check` .. `segment-artery`).
  static int GetNumberOfStages();
  static const char* GetStageName(int stage);

  // Inputs -------------------------------------------------------------------------------------------
  /// Adds an artery surface (triangles, LPS mm); `name` names it in messages (the CLI uses the file name).
  /// Returns the artery's index, or -1 with the reason in GetLastErrorMessage().
  int AddArtery(vtkPolyData* surface, const char* name);
  /// Reads an artery mesh file as `medialabc run --artery` does (a SPACE tag is honoured, untagged files
  /// are LPS). Returns the artery's index, or -1.
  int AddArteryFromFile(const char* path);
  int GetNumberOfArteries();
  const char* GetArteryName(int artery);
  /// A root point (ostium click), LPS mm. Several roots on one surface give a forest.
  bool AddRootPoint(int artery, double x, double y, double z);
  bool RemoveAllRootPoints(int artery);
  int GetNumberOfRootPoints(int artery);
  /// A manual split point of the medial axis (§5.1), snapped to the nearest axis node.
  bool AddSplitPoint(int artery, double x, double y, double z);
  bool RemoveAllSplitPoints(int artery);

  /// The LV myocardium surface (LPS mm); replaces an earlier one.
  bool SetLVSurface(vtkPolyData* surface);
  bool SetLVSurface(vtkPolyData* surface, const char* name);
  bool SetLVSurfaceFromFile(const char* path);
  bool HasLVSurface();

  // Inputs from a labelmap (NIfTI, NRRD, .seg.nrrd, MetaImage; see LabelmapReader) -------------------
  /// The surface of label `label` (a number, or a .seg.nrrd segment name) of the labelmap `path`, made
  /// as `medialabc mesh` makes it (default LabelSurfaceOptions), added as an artery named "FILE#label".
  /// A file used for several labels is read once (until Update() or a new file). Returns the artery's
  /// index, or -1 with the reason in GetLastErrorMessage(). How the mesh was made goes to summary.json.
  int AddArteryFromLabelmap(const char* path, const char* label);
  /// The LV myocardium from label `label` of the labelmap `path`, as AddArteryFromLabelmap.
  bool SetLVSurfaceFromLabelmap(const char* path, const char* label);
  /// The aorta: label `label` of the labelmap `path`. Each artery made from the same labelmap, before or
  /// after, is then rooted at its ostium (FindOstium: where its label touches the aorta's) whenever it
  /// has no root point of its own. False with the reason when the label has no voxel.
  bool SetAortaFromLabelmap(const char* path, const char* label);
  /// The automatic root of `artery` (LPS mm), if it has one; used only while it has no root points.
  bool GetAutomaticRoot(int artery, double lps[3]);

  // Parameters, common to all arteries (as on the command line) --------------------------------------
  // Held as the core's medialabc::ArteryParameters and HeartParameters, the one parameter type; the
  // parameter node (vtkMRMLMedialABCParameterNode) is their MRML form (see the node adapters).
  /// delta_min in mm (>= 0), or the default: the mean of the delta_i (Appendix A).
  void SetDeltaMin(double mm);
  void SetDeltaMinAuto();
  bool GetDeltaMinAuto();
  /// 0 when automatic.
  double GetDeltaMin();
  /// theta_max as a percentile (0, 100) of the log-normal fit of the nodal angles (default 95), or in
  /// degrees (0, 180].
  void SetThetaMaxPercentile(double percentile);
  void SetThetaMaxDegrees(double degrees);
  bool GetThetaMaxIsPercentile();
  double GetThetaMaxPercentile();
  /// 0 when theta_max is a percentile.
  double GetThetaMaxDegrees();
  /// AssignmentNearest or AssignmentPaper, for `segment-artery` and `segment-lv`.
  void SetAssignment(int assignment);
  int GetAssignment();
  void SetAssignmentFromString(const char* name) { this->SetAssignment(GetAssignmentFromString(name)); }
  const char* GetAssignmentAsString() { return GetAssignmentAsString(this->GetAssignment()); }
  /// The extra stages `prune`, `recenter` and `junction` (on by default).
  void SetPrune(bool prune);
  bool GetPrune();
  vtkBooleanMacro(Prune, bool);
  void SetRecenter(bool recenter);
  bool GetRecenter();
  vtkBooleanMacro(Recenter, bool);
  void SetPlaceJunctions(bool place);
  bool GetPlaceJunctions();
  vtkBooleanMacro(PlaceJunctions, bool);
  /// `check` repairs what it can, and says so in the diagnostics (`--repair`).
  void SetRepair(bool repair);
  bool GetRepair();
  vtkBooleanMacro(Repair, bool);
  /// LVTetsDelaunay or LVTetsCdt, for `tets-lv` (`--lv-tets`); a change rebuilds the LV's tets.
  void SetLVTetsMethod(int method);
  int GetLVTetsMethod();
  void SetLVTetsMethodFromString(const char* name) { this->SetLVTetsMethod(GetLVTetsMethodFromString(name)); }
  const char* GetLVTetsMethodAsString() { return GetLVTetsMethodAsString(this->GetLVTetsMethod()); }
  /// A global SegmentId whose nodes supply no myocardium (`--no-territory`); needs an LV.
  void AddNoTerritorySegment(int segmentId);
  void RemoveAllNoTerritorySegments();
  int GetNumberOfNoTerritorySegments();
  int GetNoTerritorySegment(int index);

  // Running --------------------------------------------------------------------------------------------
  /// Runs the stale stages. False on bad input, with one line in GetLastErrorMessage(); the previous
  /// outputs are then gone (nothing half-computed is presented as a result).
  /// Before each stage it invokes vtkCommand::ProgressEvent (call data: a double, the fraction of a
  /// full run's stages before this one) on the thread that called Update(), whichever of the
  /// pipeline's threads runs the stage; GetProgressArtery() and GetProgressStage() say which stage
  /// starts. An observer may call Cancel(): the stage announced then does not run.
  bool Update();
  /// Asks the running Update() to stop before its next stage (from another thread, or from a progress
  /// observer): it then returns false with GetLastUpdateCancelled() true. What ran is kept, so the next
  /// Update() goes on from there.
  void Cancel();
  /// The stage announced by the last progress event: the artery's index (-1: the LV) and the stage's
  /// name; "" and -1 outside Update().
  int GetProgressArtery();
  const char* GetProgressStage();
  /// The last progress event's fraction (its call data); 0 outside Update().
  double GetProgress();
  /// Whether the last Update() was stopped by Cancel().
  bool GetLastUpdateCancelled();
  /// Empty after a success.
  const char* GetLastErrorMessage() { return this->LastErrorMessage.c_str(); }
  /// Whether the last Update() succeeded (its outputs are available).
  bool HasResults();

  // Outputs (after a successful Update()) ---------------------------------------------------------------
  /// centerline.vtp: a polyline per segment; point data Radius, NodeId; cell data SegmentId,
  /// ParentSegmentId, ArteryId.
  vtkPolyData* GetCenterline();
  /// arteries.vtp: the artery surfaces with cell data SegmentId, ArteryId.
  vtkPolyData* GetArterySurfaces();
  /// lv_territories.vtp: the LV surface with cell data SegmentId (null without an LV).
  vtkPolyData* GetLVSurface();
  /// lv_territories.vtu: the LV tets with cell data SegmentId, NodeId, ArteryId (null without an LV).
  vtkUnstructuredGrid* GetLVTets();
  /// segments.tsv as a table, the same columns.
  vtkTable* GetSegmentTable();
  /// `medialabc report`'s aha17.tsv as a table (Logic/AhaReport), in the frame found from the LV and the
  /// LAD; with the share at risk of the last Query(). Null (GetLastErrorMessage says why) without an LV
  /// or when the LV has no frame.
  vtkTable* GetAhaTable();
  /// All arteries; SegmentIds are global, in artery order.
  int GetNumberOfSegments();
  int GetNumberOfSegments(int artery);
  /// The global SegmentId of the artery's first segment.
  int GetFirstSegmentId(int artery);
  double GetDeltaMinUsed(int artery);
  double GetThetaMaxUsed(int artery);
  /// Log-normal MLE of the nodal angles (Appendix B): mean and standard deviation of ln(degrees).
  double GetLogNormalMu(int artery);
  double GetLogNormalSigma(int artery);
  /// The LV volume (mm^3), 0 without an LV.
  double GetLVVolume();

  /// Per stage of the last Update(): wall time (ms), whether it was recomputed, and its size (faces, tets,
  /// links, tree nodes, segments). `artery` -1 is the LV, whose stages are `check`, `tets-lv`, `segment-lv`.
  /// An unknown stage gives -1 (milliseconds, size) or false.
  double GetStageMilliseconds(int artery, const char* stage);
  bool GetStageRecomputed(int artery, const char* stage);
  long long GetStageSize(int artery, const char* stage);

  // Bulk per-node arrays of an artery's medial axis, in increasing NodeId order (for numpy via
  // vtk.util.numpy_support). Each fills the object passed in; false on a bad artery or before results.
  bool GetAxisNodePositions(int artery, vtkPoints* positions);
  bool GetAxisNodeRadii(int artery, vtkDoubleArray* radii);
  /// NodeId of each axis node.
  bool GetAxisNodeIds(int artery, vtkIntArray* nodeIds);
  /// Index (in this same order) of each node's parent, -1 at a root.
  bool GetAxisNodeParents(int artery, vtkIntArray* parents);
  /// Global SegmentId of each node (a junction: the segment it ends).
  bool GetAxisNodeSegments(int artery, vtkIntArray* segments);
  /// The delta_i profile of `shave` (Appendix A, Fig. A1), leaves in shaving order.
  bool GetDeltaProfile(int artery, vtkDoubleArray* deltas);
  /// The nodal angles (degrees) of `straighten` (Appendix B, Fig. B1).
  bool GetNodalAngles(int artery, vtkDoubleArray* degrees);

  // Obstructions (stage `query`, Fig. 20; needs an LV) --------------------------------------------------
  /// Obstruction points (LPS mm) on the arteries; their union is at risk. False when a point lies more
  /// than 5 mm from every artery, or without results or an LV.
  bool Query(vtkPoints* obstructions);
  /// Of the union, mm^3 and fraction of the LV volume.
  double GetAtRiskVolume();
  double GetAtRiskFraction();
  /// Per obstruction of the last query: at-risk volume (mm^3), its segment, distance to the wall (mm).
  int GetNumberOfObstructions();
  double GetObstructionAtRiskVolume(int obstruction);
  int GetObstructionSegment(int obstruction);
  double GetObstructionDistance(int obstruction);
  /// Bifurcation lesions: the distance along the axis (mm) to the nearest branch point up- and
  /// downstream of an obstruction's node (NaN: none within 50 mm); whether one lies within max(2 mm,
  /// the vessel's radius there); and then the at-risk volume (mm^3) if the lesion also blocks that
  /// branch point's side branches, and if it does not (NaN when it is no bifurcation lesion).
  double GetObstructionUpstreamBranchPointDistance(int obstruction);
  double GetObstructionDownstreamBranchPointDistance(int obstruction);
  bool GetObstructionIsBifurcationLesion(int obstruction);
  double GetObstructionAtRiskVolumeWithSideBranch(int obstruction);
  double GetObstructionAtRiskVolumeWithoutSideBranch(int obstruction);
  /// Global SegmentIds whose distal end lies at or below an obstruction.
  bool GetAtRiskSegments(vtkIntArray* segments);
  /// The LV surface with cell data SegmentId and AtRisk (0/1).
  vtkPolyData* GetAtRiskSurface();
  /// at_risk.vtu of `medialabc query`: the LV tets with cell data AtRisk (0/1).
  vtkUnstructuredGrid* GetAtRiskTets();
  /// The sensitivity of the myocardium at risk behind each obstruction (LPS mm) to delta_min (x 0.5-2)
  /// and the theta_max percentile (90-99), the run's own setting first (SensitivitySweep: columns
  /// DeltaMinScale, ThetaMaxPercentile, Chosen, DeltaMin_mm_A, ThetaMax_deg_A, Segments, AtRisk_mm3_K,
  /// AtRiskFraction_K). Null with the reason when there are no results, no LV or no point. The logic
  /// holds its own results again afterwards (the last query is cleared).
  vtkTable* ComputeSensitivity(vtkPoints* obstructions);
  /// Of the last ComputeSensitivity() since Update(): "17.0 mL, 15.8-18.1 mL over the sweep" for an
  /// obstruction (0-based) of the points it was given; "" without one. WriteResults() writes that sweep
  /// too (summary.json's "sensitivity", sensitivity.tsv + schema), as `medialabc run --sensitivity` does.
  const char* GetSensitivityRange(int obstruction);

  /// Writes the result folder of `medialabc run` (centerline.vtp, arteries.vtp, lv_territories.vt[up],
  /// segments.tsv + schema, summary.json) atomically: `dir` appears only when everything was written.
  /// An existing `dir` must be empty or a MedialABC output folder; with `force`, a folder with other
  /// files gets MedialABC's files and keeps its own. A folder holding an input file is refused.
  bool WriteResults(const char* dir);
  bool WriteResults(const char* dir, bool force);

  // Static functions on raw VTK data ----------------------------------------------------------------------
  /// The medial axis of one artery surface (LPS mm) from its root points, with the default parameters,
  /// into `centerline` (as GetCenterline()). False on bad input (the reason goes to VTK's warning output).
  static bool ComputeMedialAxis(vtkPolyData* artery, vtkPoints* roots, vtkPolyData* centerline);

#ifndef __VTK_WRAP__
  // For the C++ callers above Logic (both command lines, the workbench's runner); not wrapped. --------------
  /// An artery mesh already read (LPS mm); `file` names it in messages and summary.json, `frame` ("LPS",
  /// "RAS") is the frame it was read in. Returns the artery's index.
  int AddArtery(medialabc::SurfaceMesh mesh, const std::string& file, const std::string& frame);
  /// The LV mesh already read (LPS mm), as AddArtery.
  void SetLVSurface(medialabc::SurfaceMesh mesh, const std::string& file, const std::string& frame);
  /// Every parameter from the core's types: thresholds, assignment, prune / recenter / junction / repair
  /// from `common` (its root and split points are ignored: AddRootPoint, AddSplitPoint), the no-territory
  /// segments from `heart`.
  void SetParameters(const medialabc::ArteryParameters& common, const medialabc::HeartParameters& heart);
  /// The parameters as SetParameters takes them (without root and split points).
  void GetParameters(medialabc::ArteryParameters& common, medialabc::HeartParameters& heart) const;
  /// Called by Update() before each stage, with the artery's index (-1: the LV) and the stage's name
  /// (docs/DESIGN.md), on the thread that called Update() (before the ProgressEvent); may be empty. One
  /// that throws stops the run before that stage, and Update() fails with its message.
  using ProgressFunction = std::function<void(int artery, const char* stage)>;
  void SetProgressFunction(ProgressFunction progress);
  /// The pipeline behind the facade, for reading its results (the writers, the scene code, the widgets).
  const medialabc::HeartPipeline& GetPipeline() const;
  /// How each input made from a labelmap was made (input name -> file, label, value, voxel size,
  /// smoothing, faces, warnings), for summary.json's "input_labelmaps"; an empty object when none.
  const nlohmann::json& GetLabelmapInputs() const;
  /// The last ComputeSensitivity()'s settings (empty without one since the last Update()).
  const std::vector<medialabc::SensitivitySetting>& GetSensitivitySweep() const;
#endif

  // The medial axes between runs (the panel's re-runs and split-point picking) ----------------------------
  /// Whether an Update() has built the medial axes (they stay when a later one is cancelled), so that a
  /// parameter change re-runs only the stale stages.
  bool HasMedialAxes();
  /// The artery whose wall is nearest to (x, y, z) (LPS mm); -1 while HasMedialAxes() is false.
  int FindNearestArtery(double x, double y, double z);

protected:
  vtkSlicerMedialABCLogic();
  ~vtkSlicerMedialABCLogic() override;

  std::string LastErrorMessage;

private:
  vtkSlicerMedialABCLogic(const vtkSlicerMedialABCLogic&) = delete;
  void operator=(const vtkSlicerMedialABCLogic&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};
