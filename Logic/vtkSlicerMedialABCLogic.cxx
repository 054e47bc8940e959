// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkSlicerMedialABCLogic.h"
#include "vtkSlicerMedialABCLogicInternals.h"

#include "Guarded.h"

#include "HeartPipeline.h"
#include "InputLimits.h"
#include "LabelmapOstium.h"
#include "LabelmapSurface.h"
#include "MedialABCIO.h"
#include "OutputFolder.h"
#include "ProgressRelay.h"
#include "ResultWriter.h"

#include <vtkCommand.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

using namespace medialabc;

namespace {

std::string Number(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

} // namespace

vtkStandardNewMacro(vtkSlicerMedialABCLogic);

vtkSlicerMedialABCLogic::vtkSlicerMedialABCLogic()
  : Internal(std::make_unique<Internals>())
{
}

vtkSlicerMedialABCLogic::~vtkSlicerMedialABCLogic() = default;

void vtkSlicerMedialABCLogic::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Arteries: " << this->Internal->arteries.size() << "\n";
  for (const Internals::ArteryInput& a : this->Internal->arteries)
    os << indent.GetNextIndent() << a.name << ": " << a.roots.size() << " root(s), " << a.splits.size()
       << " split point(s)\n";
  os << indent << "LVSurface: " << (this->Internal->heart.HasLV() ? this->Internal->heart.LVFile() : "(none)") << "\n";
  const ArteryParameters& p = this->Internal->common;
  os << indent << "DeltaMin: " << (p.deltaMin ? Number(*p.deltaMin) + " mm" : std::string("auto")) << "\n";
  os << indent << "ThetaMax: "
     << (p.thetaMaxDegrees ? Number(*p.thetaMaxDegrees) + " degrees" : Number(p.thetaMaxPercentile) + " percentile")
     << "\n";
  os << indent << "Assignment: " << GetAssignmentAsString(int(p.assignment)) << "\n";
  os << indent << "LVTetsMethod: " << GetLVTetsMethodAsString(int(this->Internal->heartParameters.lvTets)) << "\n";
  os << indent << "Prune: " << p.prune << "\n";
  os << indent << "Recenter: " << p.recenter << "\n";
  os << indent << "PlaceJunctions: " << p.placeJunctions << "\n";
  os << indent << "Repair: " << p.repair << "\n";
  os << indent << "NoTerritorySegments:";
  for (int s : this->Internal->heartParameters.noTerritorySegments)
    os << " " << s;
  os << "\n";
  os << indent << "HasResults: " << this->Internal->hasResults << "\n";
  os << indent << "LastErrorMessage: " << this->LastErrorMessage << "\n";
}

const char* vtkSlicerMedialABCLogic::GetAssignmentAsString(int assignment)
{
  return assignment >= 0 && assignment < Assignment_Last ? AssignmentAsString(medialabc::Assignment(assignment)) : "";
}

int vtkSlicerMedialABCLogic::GetAssignmentFromString(const char* name)
{
  for (int a = 0; a < Assignment_Last; ++a)
    if (name && std::strcmp(name, GetAssignmentAsString(a)) == 0)
      return a;
  return -1;
}

const char* vtkSlicerMedialABCLogic::GetLVTetsMethodAsString(int method)
{
  return method >= 0 && method < LVTetsMethod_Last ? LVTetsAsString(medialabc::LVTets(method)) : "";
}

int vtkSlicerMedialABCLogic::GetLVTetsMethodFromString(const char* name)
{
  for (int m = 0; m < LVTetsMethod_Last; ++m)
    if (name && std::strcmp(name, GetLVTetsMethodAsString(m)) == 0)
      return m;
  return -1;
}

int vtkSlicerMedialABCLogic::GetNumberOfStages() { return kStageCount; }

const char* vtkSlicerMedialABCLogic::GetStageName(int stage)
{
  return stage >= 0 && stage < kStageCount ? StageName(Stage(stage)) : "";
}

// Inputs -----------------------------------------------------------------------------------------------

int vtkSlicerMedialABCLogic::AddArtery(vtkPolyData* surface, const char* name)
{
  Internals& in = *this->Internal;
  const std::string label = name && *name ? name : "artery" + std::to_string(in.arteries.size());
  int index = -1;
  Guarded(this->LastErrorMessage, [&] {
    SurfaceMesh mesh = FromPolyData(surface, label);
    index = int(in.arteries.size());
    in.heart.AddArtery("artery" + std::to_string(index), label, std::move(mesh));
    in.arteries.emplace_back();
    in.arteries.back().name = label;
    in.frames[label] = "LPS";
  });
  this->Modified();
  return index;
}

int vtkSlicerMedialABCLogic::AddArteryFromFile(const char* path)
{
  Internals& in = *this->Internal;
  int index = -1;
  Guarded(this->LastErrorMessage, [&] {
    const std::string file = path ? path : "";
    RequireMemory({RequireReadable(file)});
    Frame frame = Frame::LPS;
    SurfaceMesh mesh = ReadSurfaceMeshLPS(file, Frame::LPS, &frame);
    index = int(in.arteries.size());
    in.heart.AddArtery("artery" + std::to_string(index), file, std::move(mesh));
    in.arteries.emplace_back();
    in.arteries.back().name = file;
    in.frames[file] = FrameName(frame);
  });
  this->Modified();
  return index;
}

int vtkSlicerMedialABCLogic::AddArtery(SurfaceMesh mesh, const std::string& file, const std::string& frame)
{
  Internals& in = *this->Internal;
  const int index = int(in.arteries.size());
  in.heart.AddArtery("artery" + std::to_string(index), file, std::move(mesh));
  in.arteries.emplace_back();
    in.arteries.back().name = file;
  in.frames[file] = frame;
  this->Modified();
  return index;
}

void vtkSlicerMedialABCLogic::SetLVSurface(SurfaceMesh mesh, const std::string& file, const std::string& frame)
{
  this->Internal->heart.SetLV(file, std::move(mesh));
  this->Internal->frames[file] = frame;
  this->Modified();
}

int vtkSlicerMedialABCLogic::GetNumberOfArteries() { return int(this->Internal->arteries.size()); }

const char* vtkSlicerMedialABCLogic::GetArteryName(int artery)
{
  if (artery < 0 || artery >= this->GetNumberOfArteries())
    return "";
  return this->Internal->arteries[artery].name.c_str();
}

bool vtkSlicerMedialABCLogic::AddRootPoint(int artery, double x, double y, double z)
{
  if (artery < 0 || artery >= this->GetNumberOfArteries())
  {
    this->LastErrorMessage = "AddRootPoint: there is no artery " + std::to_string(artery);
    return false;
  }
  if (!SaneCoordinates({x, y, z}))
  {
    this->LastErrorMessage = "AddRootPoint: coordinates must be finite and within +-100000 mm";
    return false;
  }
  this->Internal->arteries[artery].roots.push_back({x, y, z});
  this->Modified();
  return true;
}

bool vtkSlicerMedialABCLogic::RemoveAllRootPoints(int artery)
{
  if (artery < 0 || artery >= this->GetNumberOfArteries())
    return false;
  this->Internal->arteries[artery].roots.clear();
  this->Modified();
  return true;
}

int vtkSlicerMedialABCLogic::GetNumberOfRootPoints(int artery)
{
  if (artery < 0 || artery >= this->GetNumberOfArteries())
    return 0;
  return int(this->Internal->arteries[artery].roots.size());
}

bool vtkSlicerMedialABCLogic::AddSplitPoint(int artery, double x, double y, double z)
{
  if (artery < 0 || artery >= this->GetNumberOfArteries())
  {
    this->LastErrorMessage = "AddSplitPoint: there is no artery " + std::to_string(artery);
    return false;
  }
  this->Internal->arteries[artery].splits.push_back({x, y, z});
  this->Modified();
  return true;
}

bool vtkSlicerMedialABCLogic::RemoveAllSplitPoints(int artery)
{
  if (artery < 0 || artery >= this->GetNumberOfArteries())
    return false;
  this->Internal->arteries[artery].splits.clear();
  this->Modified();
  return true;
}

bool vtkSlicerMedialABCLogic::SetLVSurface(vtkPolyData* surface) { return this->SetLVSurface(surface, "LV"); }

bool vtkSlicerMedialABCLogic::SetLVSurface(vtkPolyData* surface, const char* name)
{
  Internals& in = *this->Internal;
  const std::string label = name && *name ? name : "LV";
  const bool ok = Guarded(this->LastErrorMessage, [&] {
    in.heart.SetLV(label, FromPolyData(surface, label));
    in.frames[label] = "LPS";
  });
  this->Modified();
  return ok;
}

bool vtkSlicerMedialABCLogic::SetLVSurfaceFromFile(const char* path)
{
  Internals& in = *this->Internal;
  const bool ok = Guarded(this->LastErrorMessage, [&] {
    const std::string file = path ? path : "";
    RequireMemory({RequireReadable(file)});
    Frame frame = Frame::LPS;
    in.heart.SetLV(file, ReadSurfaceMeshLPS(file, Frame::LPS, &frame));
    in.frames[file] = FrameName(frame);
  });
  this->Modified();
  return ok;
}

bool vtkSlicerMedialABCLogic::HasLVSurface() { return this->Internal->heart.HasLV(); }

// Inputs from a labelmap -------------------------------------------------------------------------------

namespace {

/// The labelmap last read and the records of the inputs made from labelmaps (the logic's Internals).
struct LabelmapState
{
  std::string& file;
  std::shared_ptr<const Labelmap>& map;
  nlohmann::json& records;
};

/// The labelmap `file`, read unless it was the last one read.
const Labelmap& CachedLabelmap(LabelmapState state, const std::string& file)
{
  if (!state.map || state.file != file)
  {
    state.map = nullptr;
    state.map = std::make_shared<const Labelmap>(ReadLabelmap(file));
    state.file = file;
  }
  return *state.map;
}

/// The surface of `label` in the labelmap `file` (read once for its several labels), named `name`
/// ("FILE#label"), and the record of how it was made into `state.records`.
SurfaceMesh LabelmapMesh(LabelmapState state, const std::string& file, const std::string& label, const std::string& name,
                         LabelmapSegment* resolved = nullptr)
{
  const Labelmap& map = CachedLabelmap(state, file);
  const LabelmapSegment segment = ResolveLabel(map, label, file);
  const LabelSurfaceOptions options;
  const LabelSurface surface = ExtractLabelSurface(map, segment, label, options);
  SurfaceMesh mesh = FromPolyData(surface.surface, name);
  nlohmann::json warnings = map.warnings;
  for (const std::string& w : surface.warnings)
    warnings.push_back(w);
  nlohmann::json record = {{"file", file},
                           {"label", label},
                           {"value", segment.label},
                           {"voxel_size_mm", {map.Spacing(0), map.Spacing(1), map.Spacing(2)}},
                           {"voxels", surface.voxels},
                           {"smoothing_iterations", options.smoothingIterations},
                           {"smoothing_pass_band", options.passBand},
                           {"faces", surface.diagnostics.faces},
                           {"vertices", surface.diagnostics.vertices},
                           {"volume_mm3", surface.volume},
                           {"warnings", warnings}};
  if (map.layers > 1)
    record["layer"] = segment.layer;
  state.records[name] = record;
  if (resolved)
    *resolved = segment;
  return mesh;
}

} // namespace

void vtkSlicerMedialABCLogic::Internals::FindAutomaticRoots()
{
  Internals& in = *this;
  for (auto& artery : in.arteries)
  {
    if (in.aorta.file.empty() || artery.labelmapFile != in.aorta.file || artery.automaticRoot ||
        !artery.automaticRootError.empty())
      continue;
    const Labelmap& map = CachedLabelmap({in.labelmapFile, in.labelmap, in.labelmaps}, in.aorta.file);
    try
    {
      const Ostium ostium = FindOstium(map, artery.segment, in.aorta.segment, artery.label, in.aorta.label);
      artery.automaticRoot = ostium.point;
      in.labelmaps[artery.name]["automatic_root"] = {{"aorta_label", in.aorta.label},
                                                     {"point_lps", ostium.point},
                                                     {"contact_voxels", ostium.contactVoxels},
                                                     {"places", ostium.pieces},
                                                     {"warnings", ostium.warnings}};
    }
    catch (const Error& e)
    {
      artery.automaticRootError = e.what();
    }
  }
}

int vtkSlicerMedialABCLogic::AddArteryFromLabelmap(const char* path, const char* label)
{
  Internals& in = *this->Internal;
  int index = -1;
  Guarded(this->LastErrorMessage, [&] {
    const std::string file = path ? path : "", given = label ? label : "";
    const std::string name = file + "#" + given;
    LabelmapSegment segment;
    SurfaceMesh mesh = LabelmapMesh({in.labelmapFile, in.labelmap, in.labelmaps}, file, given, name, &segment);
    index = int(in.arteries.size());
    in.heart.AddArtery("artery" + std::to_string(index), name, std::move(mesh));
    Internals::ArteryInput artery;
    artery.name = name;
    artery.labelmapFile = file;
    artery.segment = segment;
    artery.label = given;
    in.arteries.push_back(std::move(artery));
    in.frames[name] = "LPS";
    in.FindAutomaticRoots();
  });
  this->Modified();
  return index;
}

bool vtkSlicerMedialABCLogic::SetLVSurfaceFromLabelmap(const char* path, const char* label)
{
  Internals& in = *this->Internal;
  const bool ok = Guarded(this->LastErrorMessage, [&] {
    const std::string file = path ? path : "", given = label ? label : "";
    const std::string name = file + "#" + given;
    in.heart.SetLV(name, LabelmapMesh({in.labelmapFile, in.labelmap, in.labelmaps}, file, given, name));
    in.frames[name] = "LPS";
  });
  this->Modified();
  return ok;
}

bool vtkSlicerMedialABCLogic::SetAortaFromLabelmap(const char* path, const char* label)
{
  Internals& in = *this->Internal;
  const bool ok = Guarded(this->LastErrorMessage, [&] {
    const std::string file = path ? path : "", given = label ? label : "";
    const Labelmap& map = CachedLabelmap({in.labelmapFile, in.labelmap, in.labelmaps}, file);
    const LabelmapSegment segment = ResolveLabel(map, given, file);
    bool present = false;
    for (int k = 0; k < map.dims[2] && !present; ++k)
      for (int j = 0; j < map.dims[1] && !present; ++j)
        for (int i = 0; i < map.dims[0] && !present; ++i)
          present = map.At(i, j, k, segment.layer) == segment.label;
    if (!present)
      throw Error(file + ": the aorta's label " + given + " has no voxel");
    in.aorta = {file, given, segment};
    for (auto& artery : in.arteries) // found again for this aorta
    {
      artery.automaticRoot.reset();
      artery.automaticRootError.clear();
      if (in.labelmaps.contains(artery.name))
        in.labelmaps[artery.name].erase("automatic_root");
    }
    in.FindAutomaticRoots();
  });
  this->Modified();
  return ok;
}

bool vtkSlicerMedialABCLogic::GetAutomaticRoot(int artery, double lps[3])
{
  if (artery < 0 || artery >= this->GetNumberOfArteries() || !this->Internal->arteries[artery].automaticRoot)
    return false;
  const Vec3& p = *this->Internal->arteries[artery].automaticRoot;
  std::copy(p.begin(), p.end(), lps);
  return true;
}

const nlohmann::json& vtkSlicerMedialABCLogic::GetLabelmapInputs() const { return this->Internal->labelmaps; }

// Parameters -------------------------------------------------------------------------------------------

void vtkSlicerMedialABCLogic::SetDeltaMin(double mm)
{
  if (this->Internal->common.deltaMin == mm)
    return;
  this->Internal->common.deltaMin = mm;
  this->Modified();
}

void vtkSlicerMedialABCLogic::SetDeltaMinAuto()
{
  if (!this->Internal->common.deltaMin)
    return;
  this->Internal->common.deltaMin.reset();
  this->Modified();
}

bool vtkSlicerMedialABCLogic::GetDeltaMinAuto() { return !this->Internal->common.deltaMin; }

double vtkSlicerMedialABCLogic::GetDeltaMin() { return this->Internal->common.deltaMin.value_or(0.0); }

void vtkSlicerMedialABCLogic::SetThetaMaxPercentile(double percentile)
{
  ArteryParameters& p = this->Internal->common;
  if (!p.thetaMaxDegrees && p.thetaMaxPercentile == percentile)
    return;
  p.thetaMaxDegrees.reset();
  p.thetaMaxPercentile = percentile;
  this->Modified();
}

void vtkSlicerMedialABCLogic::SetThetaMaxDegrees(double degrees)
{
  if (this->Internal->common.thetaMaxDegrees == degrees)
    return;
  this->Internal->common.thetaMaxDegrees = degrees;
  this->Modified();
}

bool vtkSlicerMedialABCLogic::GetThetaMaxIsPercentile() { return !this->Internal->common.thetaMaxDegrees; }

double vtkSlicerMedialABCLogic::GetThetaMaxPercentile() { return this->Internal->common.thetaMaxPercentile; }

double vtkSlicerMedialABCLogic::GetThetaMaxDegrees() { return this->Internal->common.thetaMaxDegrees.value_or(0.0); }

void vtkSlicerMedialABCLogic::SetAssignment(int assignment)
{
  if (int(this->Internal->common.assignment) == assignment)
    return;
  this->Internal->common.assignment = medialabc::Assignment(assignment); // checked by Update()
  this->Modified();
}

int vtkSlicerMedialABCLogic::GetAssignment() { return int(this->Internal->common.assignment); }

void vtkSlicerMedialABCLogic::SetLVTetsMethod(int method)
{
  if (int(this->Internal->heartParameters.lvTets) == method)
    return;
  this->Internal->heartParameters.lvTets = medialabc::LVTets(method); // checked by Update()
  this->Modified();
}

int vtkSlicerMedialABCLogic::GetLVTetsMethod() { return int(this->Internal->heartParameters.lvTets); }

namespace {

/// Sets `field` and tells whether it changed.
bool Changed(bool& field, bool value)
{
  const bool changed = field != value;
  field = value;
  return changed;
}

} // namespace

void vtkSlicerMedialABCLogic::SetPrune(bool prune)
{
  if (Changed(this->Internal->common.prune, prune))
    this->Modified();
}

bool vtkSlicerMedialABCLogic::GetPrune() { return this->Internal->common.prune; }

void vtkSlicerMedialABCLogic::SetRecenter(bool recenter)
{
  if (Changed(this->Internal->common.recenter, recenter))
    this->Modified();
}

bool vtkSlicerMedialABCLogic::GetRecenter() { return this->Internal->common.recenter; }

void vtkSlicerMedialABCLogic::SetPlaceJunctions(bool place)
{
  if (Changed(this->Internal->common.placeJunctions, place))
    this->Modified();
}

bool vtkSlicerMedialABCLogic::GetPlaceJunctions() { return this->Internal->common.placeJunctions; }

void vtkSlicerMedialABCLogic::SetRepair(bool repair)
{
  ArteryParameters& p = this->Internal->common;
  if (Changed(p.repair, repair))
    this->Modified();
  this->Internal->heartParameters.repairLV = repair;
}

bool vtkSlicerMedialABCLogic::GetRepair() { return this->Internal->common.repair; }

void vtkSlicerMedialABCLogic::AddNoTerritorySegment(int segmentId)
{
  this->Internal->heartParameters.noTerritorySegments.push_back(segmentId);
  this->Modified();
}

void vtkSlicerMedialABCLogic::RemoveAllNoTerritorySegments()
{
  this->Internal->heartParameters.noTerritorySegments.clear();
  this->Modified();
}

int vtkSlicerMedialABCLogic::GetNumberOfNoTerritorySegments()
{
  return int(this->Internal->heartParameters.noTerritorySegments.size());
}

int vtkSlicerMedialABCLogic::GetNoTerritorySegment(int index)
{
  if (index < 0 || index >= this->GetNumberOfNoTerritorySegments())
    return -1;
  return this->Internal->heartParameters.noTerritorySegments[index];
}

void vtkSlicerMedialABCLogic::SetParameters(const ArteryParameters& common, const HeartParameters& heart)
{
  Internals& in = *this->Internal;
  in.common = common;
  in.common.rootPoints.clear();
  in.common.splitPoints.clear();
  in.heartParameters = heart;
  in.heartParameters.lvAssignment = common.assignment;
  in.heartParameters.repairLV = common.repair;
  this->Modified();
}

void vtkSlicerMedialABCLogic::GetParameters(ArteryParameters& common, HeartParameters& heart) const
{
  common = this->Internal->common;
  heart = this->Internal->heartParameters;
}

void vtkSlicerMedialABCLogic::SetProgressFunction(ProgressFunction progress)
{
  this->Internal->progress = std::move(progress);
}

// Running ----------------------------------------------------------------------------------------------

void vtkSlicerMedialABCLogic::Cancel() { this->Internal->cancelRequested = true; }

bool vtkSlicerMedialABCLogic::GetLastUpdateCancelled() { return this->Internal->cancelled; }

bool vtkSlicerMedialABCLogic::Update()
{
  Internals& in = *this->Internal;
  if (in.updating) // from a progress observer
  {
    this->LastErrorMessage = "Update() is already running";
    return false;
  }
  in.updating = true;
  in.labelmap = nullptr; // the labelmap read for its labels is not needed any more
  in.labelmapFile.clear();
  in.hasResults = false;
  in.cancelled = false;
  in.cancelRequested = false;
  in.ClearOutputs();
  in.sweep.clear(); // a sweep is of the results it was made on
  in.sweepPoints.clear();
  in.hasResults = Guarded(this->LastErrorMessage, [&] {
    if (in.arteries.empty())
      throw Error("no artery surface given");
    const ArteryParameters& common = in.common;
    if (common.deltaMin && !(*common.deltaMin >= 0 && std::isfinite(*common.deltaMin)))
      throw Error("delta_min must be auto or a length >= 0 mm, got " + Number(*common.deltaMin));
    if (!common.thetaMaxDegrees && !(common.thetaMaxPercentile > 0 && common.thetaMaxPercentile < 100))
      throw Error("the theta_max percentile must lie strictly between 0 and 100, got " +
                  Number(common.thetaMaxPercentile));
    if (common.thetaMaxDegrees && !(*common.thetaMaxDegrees > 0 && *common.thetaMaxDegrees <= 180))
      throw Error("theta_max must lie in (0, 180] degrees, got " + Number(*common.thetaMaxDegrees));
    if (int(common.assignment) < 0 || int(common.assignment) >= Assignment_Last)
      throw Error("the assignment must be nearest or paper, got " + std::to_string(int(common.assignment)));
    if (int(in.heartParameters.lvTets) < 0 || int(in.heartParameters.lvTets) >= LVTetsMethod_Last)
      throw Error("the LV's tets must be delaunay or cdt, got " + std::to_string(int(in.heartParameters.lvTets)));
    if (!in.heartParameters.noTerritorySegments.empty() && !in.heart.HasLV())
      throw Error("segments without territory need an LV surface");
    for (std::size_t a = 0; a < in.arteries.size(); ++a)
    {
      const Internals::ArteryInput& artery = in.arteries[a];
      if (artery.roots.empty() && !artery.automaticRootError.empty())
        throw Error(artery.name + ": " + artery.automaticRootError);
      if (artery.roots.empty() && !artery.automaticRoot)
        throw Error(artery.name + ": no root point given for this artery");
      ArteryParameters p = common;
      p.rootPoints = artery.roots.empty() ? std::vector<Vec3>{*artery.automaticRoot} : artery.roots;
      p.splitPoints = in.arteries[a].splits;
      in.heart.Artery(int(a)).SetParameters(p);
    }
    HeartParameters hp = in.heartParameters;
    hp.lvAssignment = common.assignment;
    hp.repairLV = common.repair;
    in.heart.SetParameters(hp);
    // Progress goes to the observers on this thread: the pipeline runs on a worker, whose stages (and
    // the LV's, on a thread of their own) wait while their announcement is handed on.
    const int arteryCount = int(in.arteries.size());
    const double fullRun = arteryCount * kStageCount + (in.heart.HasLV() ? 1 : 0); // segment-lv ends it
    double& fraction = in.progressFraction;
    fraction = 0;
    auto deliver = [&](int artery, const char* stage) {
      in.progressArtery = artery;
      in.progressStage = stage;
      const int position = artery >= 0 ? artery * kStageCount + std::max(0, StageIndex(stage))
                           : std::strcmp(stage, "segment-lv") == 0 ? arteryCount * kStageCount
                                                                 : 0; // check, tets-lv: beside the arteries
      fraction = std::max(fraction, position / fullRun);
      try
      {
        if (in.progress)
          in.progress(artery, stage);
        this->InvokeEvent(vtkCommand::ProgressEvent, &fraction);
      }
      catch (...) // the run stops before the announced stage; Update() fails with this error
      {
        in.cancelRequested = true;
        throw;
      }
    };
    try
    {
      RunRelayingProgress(
        [&in](const PostProgress& post) {
          in.heart.Update([&in, &post](int artery, const char* stage) {
            if (in.cancelRequested)
              return false;
            post(artery, stage);
            return !in.cancelRequested;
          });
        },
        deliver);
    }
    catch (const medialabc::Cancelled&)
    {
      in.cancelled = true;
      throw;
    }
  });
  in.updating = false;
  in.progressArtery = -1;
  in.progressStage.clear();
  in.progressFraction = 0;
  return in.hasResults;
}

int vtkSlicerMedialABCLogic::GetProgressArtery() { return this->Internal->progressArtery; }

const char* vtkSlicerMedialABCLogic::GetProgressStage() { return this->Internal->progressStage.c_str(); }

double vtkSlicerMedialABCLogic::GetProgress() { return this->Internal->progressFraction; }

bool vtkSlicerMedialABCLogic::HasResults() { return this->Internal->hasResults; }

const HeartPipeline& vtkSlicerMedialABCLogic::GetPipeline() const { return this->Internal->heart; }

bool vtkSlicerMedialABCLogic::WriteResults(const char* dir) { return this->WriteResults(dir, false); }

bool vtkSlicerMedialABCLogic::WriteResults(const char* dir, bool force)
{
  Internals& in = *this->Internal;
  return Guarded(this->LastErrorMessage, [&] {
    if (!in.hasResults)
      throw Error("no results to write: Update() has not succeeded");
    if (!dir || !*dir)
      throw Error("WriteResults needs a folder");
    nlohmann::json summary = {{"generator", "vtkSlicerMedialABCLogic"},
                                    {"units", "mm"},
                                    {"frame", "LPS"},
                                    {"input_frames", in.frames}};
    if (!in.labelmaps.empty())
      summary["input_labelmaps"] = in.labelmaps;
    if (!in.sweep.empty())
      summary["sensitivity"] = SensitivitySummary(in.sweep, in.sweepPoints, in.sweepMs);
    WriteOutputFolder(
      dir, "medialabc logic",
      [&](const std::string& tmp) {
        medialabc::WriteResults(tmp, in.heart, summary);
        if (!in.sweep.empty())
          WriteSensitivity(tmp, in.sweep);
      },
      OutputPolicy{force, in.heart.InputFiles(), {}});
  });
}

// Static functions -------------------------------------------------------------------------------------

bool vtkSlicerMedialABCLogic::ComputeMedialAxis(vtkPolyData* artery, vtkPoints* roots, vtkPolyData* centerline)
{
  std::string message;
  const bool ok = Guarded(message, [&] {
    if (!centerline)
      throw Error("ComputeMedialAxis needs an output vtkPolyData");
    ArteryPipeline pipeline("artery", "artery", FromPolyData(artery, "artery"));
    ArteryParameters p;
    for (vtkIdType i = 0; roots && i < roots->GetNumberOfPoints(); ++i)
    {
      Vec3 q;
      roots->GetPoint(i, q.data());
      p.rootPoints.push_back(q);
    }
    pipeline.SetParameters(p);
    pipeline.Update();
    centerline->ShallowCopy(CenterlinePolyData({&pipeline}));
  });
  if (!ok)
    vtkGenericWarningMacro(<< message);
  return ok;
}
