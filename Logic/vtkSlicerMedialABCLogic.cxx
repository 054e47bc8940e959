// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkSlicerMedialABCLogic.h"

#include "Guarded.h"

#include "HeartPipeline.h"
#include "InputLimits.h"
#include "MedialABCIO.h"
#include "OutputFolder.h"
#include "ResultWriter.h"
#include "TreeUtils.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <sstream>

using namespace medialabc;

namespace {

const char* const kLVStages[] = {"check", "cdt-lv", "segment-lv"};

/// The artery stage of that name, or -1.
int ArteryStage(const char* name)
{
  for (int s = 0; name && s < kStageCount; ++s)
    if (std::strcmp(name, StageName(Stage(s))) == 0)
      return s;
  return -1;
}

bool IsLVStage(const char* name)
{
  for (const char* s : kLVStages)
    if (name && std::strcmp(name, s) == 0)
      return true;
  return false;
}

template <typename A>
vtkSmartPointer<A> NamedArray(const char* name)
{
  auto a = vtkSmartPointer<A>::New();
  a->SetName(name);
  return a;
}

std::string Number(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

} // namespace

struct vtkSlicerMedialABCLogic::Internals
{
  struct ArteryInput
  {
    std::string name; // as given: the file named in messages
    std::vector<Vec3> roots, splits;
  };
  HeartPipeline heart;
  std::vector<ArteryInput> arteries;
  ArteryParameters common;    // every artery's, without its roots and split points
  HeartParameters heartParameters;
  nlohmann::json frames = nlohmann::json::object(); // input -> the frame it was read in
  bool hasResults = false;
  ProgressFunction progress;
  std::atomic<bool> cancelRequested{false};
  bool cancelled = false; // the last Update()

  // Outputs, built on first request after an Update().
  vtkSmartPointer<vtkPolyData> centerline, arterySurfaces, lvSurface, atRiskSurface;
  vtkSmartPointer<vtkUnstructuredGrid> lvTets, atRiskTets;
  vtkSmartPointer<vtkTable> segmentTable;

  // The last query.
  bool hasQuery = false;
  std::vector<AtRisk> single;
  AtRisk all;

  void ClearOutputs()
  {
    centerline = arterySurfaces = lvSurface = atRiskSurface = nullptr;
    lvTets = atRiskTets = nullptr;
    segmentTable = nullptr;
    ClearQuery();
  }
  void ClearQuery()
  {
    hasQuery = false;
    single.clear();
    all = AtRisk();
    atRiskSurface = nullptr;
    atRiskTets = nullptr;
  }
};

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
    in.arteries.push_back({label, {}, {}});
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
    in.arteries.push_back({file, {}, {}});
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
  in.arteries.push_back({file, {}, {}});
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
  in.hasResults = false;
  in.cancelled = false;
  in.cancelRequested = false;
  in.ClearOutputs();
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
    if (!in.heartParameters.noTerritorySegments.empty() && !in.heart.HasLV())
      throw Error("segments without territory need an LV surface");
    for (std::size_t a = 0; a < in.arteries.size(); ++a)
    {
      if (in.arteries[a].roots.empty())
        throw Error(in.arteries[a].name + ": no root point given for this artery");
      ArteryParameters p = common;
      p.rootPoints = in.arteries[a].roots;
      p.splitPoints = in.arteries[a].splits;
      in.heart.Artery(int(a)).SetParameters(p);
    }
    HeartParameters hp = in.heartParameters;
    hp.lvAssignment = common.assignment;
    hp.repairLV = common.repair;
    in.heart.SetParameters(hp);
    try
    {
      in.heart.Update([&in](int artery, const char* stage) {
        if (in.cancelRequested)
          return false;
        if (in.progress)
          in.progress(artery, stage);
        return true;
      });
    }
    catch (const medialabc::Cancelled&)
    {
      in.cancelled = true;
      throw;
    }
  });
  return in.hasResults;
}

bool vtkSlicerMedialABCLogic::HasResults() { return this->Internal->hasResults; }

const HeartPipeline& vtkSlicerMedialABCLogic::GetPipeline() const { return this->Internal->heart; }

// Outputs ----------------------------------------------------------------------------------------------

vtkPolyData* vtkSlicerMedialABCLogic::GetCenterline()
{
  return Protected(this->LastErrorMessage, static_cast<vtkPolyData*>(nullptr), [&]() -> vtkPolyData* {
    Internals& in = *this->Internal;
    if (!in.hasResults)
      return nullptr;
    if (!in.centerline)
      in.centerline = CenterlinePolyData(in.heart.Arteries());
    return in.centerline;
  });
}

vtkPolyData* vtkSlicerMedialABCLogic::GetArterySurfaces()
{
  return Protected(this->LastErrorMessage, static_cast<vtkPolyData*>(nullptr), [&]() -> vtkPolyData* {
    Internals& in = *this->Internal;
    if (!in.hasResults)
      return nullptr;
    if (!in.arterySurfaces)
      in.arterySurfaces = ArterySurfacesPolyData(in.heart.Arteries());
    return in.arterySurfaces;
  });
}

vtkPolyData* vtkSlicerMedialABCLogic::GetLVSurface()
{
  return Protected(this->LastErrorMessage, static_cast<vtkPolyData*>(nullptr), [&]() -> vtkPolyData* {
    Internals& in = *this->Internal;
    if (!in.hasResults || !in.heart.HasLV())
      return nullptr;
    if (!in.lvSurface)
      in.lvSurface = LVSurfacePolyData(in.heart);
    return in.lvSurface;
  });
}

vtkUnstructuredGrid* vtkSlicerMedialABCLogic::GetLVTets()
{
  return Protected(this->LastErrorMessage, static_cast<vtkUnstructuredGrid*>(nullptr), [&]() -> vtkUnstructuredGrid* {
    Internals& in = *this->Internal;
    if (!in.hasResults || !in.heart.HasLV())
      return nullptr;
    if (!in.lvTets)
      in.lvTets = LVTetGrid(in.heart);
    return in.lvTets;
  });
}

vtkTable* vtkSlicerMedialABCLogic::GetSegmentTable()
{
  return Protected(this->LastErrorMessage, static_cast<vtkTable*>(nullptr), [&]() -> vtkTable* {
    Internals& in = *this->Internal;
    if (!in.hasResults)
      throw Error("no results yet: Update() (Python: run()) has not succeeded");
    if (in.segmentTable)
      return in.segmentTable;
    in.segmentTable = SegmentVtkTable(BuildSegmentRows(in.heart), in.heart.HasLV());
    return in.segmentTable;
  });
}

int vtkSlicerMedialABCLogic::GetNumberOfSegments()
{
  return this->Internal->hasResults ? int(this->Internal->heart.Forest().segmentEnd.size()) : 0;
}

int vtkSlicerMedialABCLogic::GetNumberOfSegments(int artery)
{
  if (!this->Internal->hasResults || artery < 0 || artery >= this->GetNumberOfArteries())
    return 0;
  return this->Internal->heart.Artery(artery).Result().segments.Count();
}

int vtkSlicerMedialABCLogic::GetFirstSegmentId(int artery)
{
  if (!this->Internal->hasResults || artery < 0 || artery >= this->GetNumberOfArteries())
    return -1;
  return this->Internal->heart.SegmentOffsets()[artery];
}

#define MEDIALABC_ARTERY_RESULT(artery, otherwise)                                                          \
  if (!this->Internal->hasResults || (artery) < 0 || (artery) >= this->GetNumberOfArteries())              \
    return otherwise;                                                                                      \
  const ArteryResult& r = this->Internal->heart.Artery(artery).Result()

/// Inside Protected: the reason an artery's results cannot be read, as the error message.
#define MEDIALABC_REQUIRE_ARTERY_RESULT(artery)                                                             \
  if (!this->Internal->hasResults)                                                                         \
    throw Error("no results yet: Update() (Python: run()) has not succeeded");                             \
  if ((artery) < 0 || (artery) >= this->GetNumberOfArteries())                                             \
    throw Error("there is no artery " + std::to_string(artery))

double vtkSlicerMedialABCLogic::GetDeltaMinUsed(int artery)
{
  MEDIALABC_ARTERY_RESULT(artery, std::nan(""));
  return r.deltaMin;
}

double vtkSlicerMedialABCLogic::GetThetaMaxUsed(int artery)
{
  MEDIALABC_ARTERY_RESULT(artery, std::nan(""));
  return r.thetaMax;
}

double vtkSlicerMedialABCLogic::GetLogNormalMu(int artery)
{
  MEDIALABC_ARTERY_RESULT(artery, std::nan(""));
  return r.angleFit.mu;
}

double vtkSlicerMedialABCLogic::GetLogNormalSigma(int artery)
{
  MEDIALABC_ARTERY_RESULT(artery, std::nan(""));
  return r.angleFit.sigma;
}

double vtkSlicerMedialABCLogic::GetLVVolume()
{
  return this->Internal->hasResults && this->Internal->heart.HasLV() ? this->Internal->heart.LV().volume : 0.0;
}

namespace {

/// The record of `stage` of artery `artery` (-1: the LV), or null.
const StageRecord* Record(const HeartPipeline& heart, int artery, const char* stage)
{
  if (artery == -1)
    return heart.HasLV() && IsLVStage(stage) ? &heart.LVRecord(stage) : nullptr;
  const int s = ArteryStage(stage);
  if (artery < 0 || artery >= heart.ArteryCount() || s < 0)
    return nullptr;
  return &heart.Artery(artery).Record(Stage(s));
}

} // namespace

double vtkSlicerMedialABCLogic::GetStageMilliseconds(int artery, const char* stage)
{
  const StageRecord* r = Record(this->Internal->heart, artery, stage);
  return r ? r->milliseconds : -1.0;
}

bool vtkSlicerMedialABCLogic::GetStageRecomputed(int artery, const char* stage)
{
  const StageRecord* r = Record(this->Internal->heart, artery, stage);
  return r && r->ran;
}

long long vtkSlicerMedialABCLogic::GetStageSize(int artery, const char* stage)
{
  const StageRecord* r = Record(this->Internal->heart, artery, stage);
  return r ? r->size : -1;
}

bool vtkSlicerMedialABCLogic::GetAxisNodePositions(int artery, vtkPoints* positions)
{
  return Protected(this->LastErrorMessage, false, [&]() -> bool {
    MEDIALABC_ARTERY_RESULT(artery, false);
    if (!positions)
      return false;
    const std::vector<int> nodes = Members(r.axis);
    positions->SetDataTypeToDouble();
    positions->SetNumberOfPoints(vtkIdType(nodes.size()));
    for (std::size_t i = 0; i < nodes.size(); ++i)
      positions->SetPoint(vtkIdType(i), r.axisPosition[nodes[i]].data());
    return true;
  });
}

bool vtkSlicerMedialABCLogic::GetAxisNodeRadii(int artery, vtkDoubleArray* radii)
{
  return Protected(this->LastErrorMessage, false, [&]() -> bool {
    MEDIALABC_ARTERY_RESULT(artery, false);
    if (!radii)
      return false;
    const std::vector<int> nodes = Members(r.axis);
    radii->SetNumberOfComponents(1);
    radii->SetNumberOfValues(vtkIdType(nodes.size()));
    if (!radii->GetName())
      radii->SetName("Radius");
    for (std::size_t i = 0; i < nodes.size(); ++i)
      radii->SetValue(vtkIdType(i), r.radius[nodes[i]]);
    return true;
  });
}

bool vtkSlicerMedialABCLogic::GetAxisNodeIds(int artery, vtkIntArray* nodeIds)
{
  return Protected(this->LastErrorMessage, false, [&]() -> bool {
    MEDIALABC_ARTERY_RESULT(artery, false);
    if (!nodeIds)
      return false;
    const std::vector<int> nodes = Members(r.axis);
    nodeIds->SetNumberOfComponents(1);
    nodeIds->SetNumberOfValues(vtkIdType(nodes.size()));
    if (!nodeIds->GetName())
      nodeIds->SetName("NodeId");
    for (std::size_t i = 0; i < nodes.size(); ++i)
      nodeIds->SetValue(vtkIdType(i), nodes[i]);
    return true;
  });
}

bool vtkSlicerMedialABCLogic::GetAxisNodeParents(int artery, vtkIntArray* parents)
{
  return Protected(this->LastErrorMessage, false, [&]() -> bool {
    MEDIALABC_ARTERY_RESULT(artery, false);
    if (!parents)
      return false;
    const std::vector<int> nodes = Members(r.axis);
    std::vector<int> indexOf(r.axis.parent.size(), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      indexOf[nodes[i]] = int(i);
    parents->SetNumberOfComponents(1);
    parents->SetNumberOfValues(vtkIdType(nodes.size()));
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      const int p = r.axis.parent[nodes[i]];
      parents->SetValue(vtkIdType(i), p >= 0 ? indexOf[p] : -1);
    }
    return true;
  });
}

bool vtkSlicerMedialABCLogic::GetAxisNodeSegments(int artery, vtkIntArray* segments)
{
  return Protected(this->LastErrorMessage, false, [&]() -> bool {
    MEDIALABC_ARTERY_RESULT(artery, false);
    if (!segments)
      return false;
    const std::vector<int> nodes = Members(r.axis);
    const int offset = this->Internal->heart.SegmentOffsets()[artery];
    segments->SetNumberOfComponents(1);
    segments->SetNumberOfValues(vtkIdType(nodes.size()));
    if (!segments->GetName())
      segments->SetName("SegmentId");
    for (std::size_t i = 0; i < nodes.size(); ++i)
      segments->SetValue(vtkIdType(i), offset + r.segments.segmentOfNode[nodes[i]]);
    return true;
  });
}

bool vtkSlicerMedialABCLogic::GetDeltaProfile(int artery, vtkDoubleArray* deltas)
{
  return Protected(this->LastErrorMessage, false, [&]() -> bool {
    MEDIALABC_REQUIRE_ARTERY_RESULT(artery);
    MEDIALABC_ARTERY_RESULT(artery, false);
    if (!deltas)
      throw Error("GetDeltaProfile needs an output array");
    deltas->SetNumberOfComponents(1);
    deltas->SetNumberOfValues(vtkIdType(r.contributions.delta.size()));
    for (std::size_t i = 0; i < r.contributions.delta.size(); ++i)
      deltas->SetValue(vtkIdType(i), r.contributions.delta[i]);
    return true;
  });
}

bool vtkSlicerMedialABCLogic::GetNodalAngles(int artery, vtkDoubleArray* degrees)
{
  return Protected(this->LastErrorMessage, false, [&]() -> bool {
    MEDIALABC_REQUIRE_ARTERY_RESULT(artery);
    MEDIALABC_ARTERY_RESULT(artery, false);
    if (!degrees)
      throw Error("GetNodalAngles needs an output array");
    degrees->SetNumberOfComponents(1);
    degrees->SetNumberOfValues(vtkIdType(r.nodalAngles.degrees.size()));
    for (std::size_t i = 0; i < r.nodalAngles.degrees.size(); ++i)
      degrees->SetValue(vtkIdType(i), r.nodalAngles.degrees[i]);
    return true;
  });
}

#undef MEDIALABC_ARTERY_RESULT
#undef MEDIALABC_REQUIRE_ARTERY_RESULT

// Obstructions -----------------------------------------------------------------------------------------

bool vtkSlicerMedialABCLogic::QueryAtRisk(vtkPoints* obstructions)
{
  Internals& in = *this->Internal;
  in.ClearQuery();
  return in.hasQuery = Guarded(this->LastErrorMessage, [&] {
    if (!in.hasResults)
      throw Error("no results to query: Update() has not succeeded");
    if (!in.heart.HasLV())
      throw Error("obstruction queries need an LV surface");
    if (!obstructions || obstructions->GetNumberOfPoints() == 0)
      throw Error("no obstruction point given");
    std::vector<Vec3> points(std::size_t(obstructions->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < obstructions->GetNumberOfPoints(); ++i)
      obstructions->GetPoint(i, points[i].data());
    AtRiskSummary summary = in.heart.Index().QueryAll(points);
    in.all = std::move(summary.all);
    in.single = std::move(summary.single);
  });
}

double vtkSlicerMedialABCLogic::GetAtRiskVolume() { return this->Internal->hasQuery ? this->Internal->all.volumeMm3 : 0.0; }

double vtkSlicerMedialABCLogic::GetAtRiskFraction() { return this->Internal->hasQuery ? this->Internal->all.fraction : 0.0; }

int vtkSlicerMedialABCLogic::GetNumberOfObstructions() { return int(this->Internal->single.size()); }

double vtkSlicerMedialABCLogic::GetObstructionAtRiskVolume(int obstruction)
{
  if (obstruction < 0 || obstruction >= this->GetNumberOfObstructions())
    return std::nan("");
  return this->Internal->single[obstruction].volumeMm3;
}

int vtkSlicerMedialABCLogic::GetObstructionSegment(int obstruction)
{
  if (obstruction < 0 || obstruction >= this->GetNumberOfObstructions())
    return -1;
  return this->Internal->single[obstruction].segments.front();
}

double vtkSlicerMedialABCLogic::GetObstructionDistance(int obstruction)
{
  if (obstruction < 0 || obstruction >= this->GetNumberOfObstructions())
    return std::nan("");
  return this->Internal->single[obstruction].distanceMm;
}

double vtkSlicerMedialABCLogic::GetObstructionUpstreamBranchPointDistance(int obstruction)
{
  if (obstruction < 0 || obstruction >= this->GetNumberOfObstructions())
    return std::nan("");
  const NearBranchPoint& b = this->Internal->single[obstruction].bifurcation.upstream;
  return b.node >= 0 ? b.distanceMm : std::nan("");
}

double vtkSlicerMedialABCLogic::GetObstructionDownstreamBranchPointDistance(int obstruction)
{
  if (obstruction < 0 || obstruction >= this->GetNumberOfObstructions())
    return std::nan("");
  const NearBranchPoint& b = this->Internal->single[obstruction].bifurcation.downstream;
  return b.node >= 0 ? b.distanceMm : std::nan("");
}

bool vtkSlicerMedialABCLogic::GetObstructionIsBifurcationLesion(int obstruction)
{
  return obstruction >= 0 && obstruction < this->GetNumberOfObstructions() &&
         this->Internal->single[obstruction].bifurcation.lesion;
}

double vtkSlicerMedialABCLogic::GetObstructionAtRiskVolumeWithSideBranch(int obstruction)
{
  if (!this->GetObstructionIsBifurcationLesion(obstruction))
    return std::nan("");
  return this->Internal->single[obstruction].bifurcation.withSideBranchMm3;
}

double vtkSlicerMedialABCLogic::GetObstructionAtRiskVolumeWithoutSideBranch(int obstruction)
{
  if (!this->GetObstructionIsBifurcationLesion(obstruction))
    return std::nan("");
  return this->Internal->single[obstruction].bifurcation.withoutSideBranchMm3;
}

bool vtkSlicerMedialABCLogic::GetAtRiskSegments(vtkIntArray* segments)
{
  return Protected(this->LastErrorMessage, false, [&]() -> bool {
    if (!this->Internal->hasQuery || !segments)
      return false;
    const std::vector<int>& s = this->Internal->all.downstreamSegments;
    segments->SetNumberOfComponents(1);
    segments->SetNumberOfValues(vtkIdType(s.size()));
    for (std::size_t i = 0; i < s.size(); ++i)
      segments->SetValue(vtkIdType(i), s[i]);
    return true;
  });
}

vtkPolyData* vtkSlicerMedialABCLogic::GetAtRiskSurface()
{
  return Protected(this->LastErrorMessage, static_cast<vtkPolyData*>(nullptr), [&]() -> vtkPolyData* {
    Internals& in = *this->Internal;
    if (!in.hasQuery)
      return nullptr;
    if (!in.atRiskSurface)
    {
      const std::vector<int> risk = in.heart.Index().MarkAtRisk(in.all, in.heart.LVFaceNodes());
      in.atRiskSurface = LVSurfacePolyData(in.heart);
      auto atRisk = NamedArray<vtkIntArray>("AtRisk");
      atRisk->SetNumberOfValues(vtkIdType(risk.size()));
      for (std::size_t f = 0; f < risk.size(); ++f)
        atRisk->SetValue(vtkIdType(f), risk[f]);
      in.atRiskSurface->GetCellData()->AddArray(atRisk);
      in.atRiskSurface->GetCellData()->SetActiveScalars("AtRisk");
    }
    return in.atRiskSurface;
  });
}

vtkUnstructuredGrid* vtkSlicerMedialABCLogic::GetAtRiskTets()
{
  return Protected(this->LastErrorMessage, static_cast<vtkUnstructuredGrid*>(nullptr), [&]() -> vtkUnstructuredGrid* {
    Internals& in = *this->Internal;
    if (!in.hasQuery)
      return nullptr;
    if (!in.atRiskTets)
    {
      const std::vector<int> risk = in.heart.Index().MarkAtRisk(in.all, in.heart.LV().tetNode);
      in.atRiskTets = LVTetGrid(in.heart, &risk);
    }
    return in.atRiskTets;
  });
}

bool vtkSlicerMedialABCLogic::WriteResults(const char* dir) { return this->WriteResults(dir, false); }

bool vtkSlicerMedialABCLogic::WriteResults(const char* dir, bool force)
{
  Internals& in = *this->Internal;
  return Guarded(this->LastErrorMessage, [&] {
    if (!in.hasResults)
      throw Error("no results to write: Update() has not succeeded");
    if (!dir || !*dir)
      throw Error("WriteResults needs a folder");
    const nlohmann::json summary = {{"generator", "vtkSlicerMedialABCLogic"},
                                    {"units", "mm"},
                                    {"frame", "LPS"},
                                    {"input_frames", in.frames}};
    WriteOutputFolder(
      dir, "medialabc logic", [&](const std::string& tmp) { medialabc::WriteResults(tmp, in.heart, summary); },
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
