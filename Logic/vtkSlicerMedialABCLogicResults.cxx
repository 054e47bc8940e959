// SPDX-License-Identifier: AGPL-3.0-or-later
// vtkSlicerMedialABCLogic: the results of the last Update() as VTK data (built on first request) and as
// per-artery numbers, stage records and axis-node arrays.
#include "vtkSlicerMedialABCLogic.h"

#include "vtkSlicerMedialABCLogicInternals.h"

#include "AhaReport.h"
#include "Guarded.h"

#include "HeartPipeline.h"
#include "ResultWriter.h"
#include "TreeUtils.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <cstring>
#include <limits>

using namespace medialabc;

namespace {

const char* const kLVStages[] = {"check", "tets-lv", "segment-lv"};

bool IsLVStage(const char* name)
{
  for (const char* s : kLVStages)
    if (name && std::strcmp(name, s) == 0)
      return true;
  return false;
}

} // namespace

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

vtkTable* vtkSlicerMedialABCLogic::GetAhaTable()
{
  return Protected(this->LastErrorMessage, static_cast<vtkTable*>(nullptr), [&]() -> vtkTable* {
    Internals& in = *this->Internal;
    if (!in.hasResults)
      throw Error("no results yet: Update() (Python: run()) has not succeeded");
    if (!in.heart.HasLV())
      throw Error("no LV: the AHA segments need one");
    std::vector<int> risk;
    if (in.hasQuery)
      risk = in.heart.Index().MarkAtRisk(in.all, in.heart.LV().tetNode);
    in.ahaTable = AhaVtkTable(BuildAhaTable(in.heart, in.hasQuery ? &risk : nullptr));
    return in.ahaTable;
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
  const int s = StageIndex(stage);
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

// The medial axes between runs --------------------------------------------------------------------------------

bool vtkSlicerMedialABCLogic::HasMedialAxes() { return this->Internal->heart.Forest().NodeCount() > 0; }

int vtkSlicerMedialABCLogic::FindNearestArtery(double x, double y, double z)
{
  if (!this->HasMedialAxes())
    return -1;
  const HeartPipeline& heart = this->Internal->heart;
  int nearest = -1;
  double nearestDistance = std::numeric_limits<double>::infinity();
  for (int a = 0; a < heart.ArteryCount(); ++a)
  {
    const double d = heart.Artery(a).Surface().WallDistance({x, y, z});
    if (d < nearestDistance)
      nearestDistance = d, nearest = a;
  }
  return nearest;
}
