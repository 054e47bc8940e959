// SPDX-License-Identifier: AGPL-3.0-or-later
// vtkSlicerMedialABCLogic: obstruction queries on the last results, the myocardium at risk as numbers,
// segment ids and VTK data.
#include "vtkSlicerMedialABCLogic.h"
#include "vtkSlicerMedialABCLogicInternals.h"

#include "Guarded.h"

#include "HeartPipeline.h"
#include "ResultWriter.h"
#include "SensitivitySweep.h"

#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <chrono>
#include <cmath>

using namespace medialabc;

namespace {

template <typename A>
vtkSmartPointer<A> NamedArray(const char* name)
{
  auto a = vtkSmartPointer<A>::New();
  a->SetName(name);
  return a;
}

} // namespace

// Obstructions -----------------------------------------------------------------------------------------

bool vtkSlicerMedialABCLogic::Query(vtkPoints* obstructions)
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

const std::vector<SensitivitySetting>& vtkSlicerMedialABCLogic::GetSensitivitySweep() const
{
  return this->Internal->sweep;
}

const char* vtkSlicerMedialABCLogic::GetSensitivityRange(int obstruction)
{
  Internals& in = *this->Internal;
  in.sweepRange.clear();
  if (obstruction >= 0 && obstruction < int(in.sweepPoints.size()) && !in.sweep.empty())
    in.sweepRange = SensitivityRange(in.sweep, obstruction);
  return in.sweepRange.c_str();
}

vtkTable* vtkSlicerMedialABCLogic::ComputeSensitivity(vtkPoints* obstructions)
{
  Internals& in = *this->Internal;
  in.sensitivityTable = nullptr;
  in.sweep.clear(); // a failed sweep leaves none
  in.sweepPoints.clear();
  return Protected(this->LastErrorMessage, static_cast<vtkTable*>(nullptr), [&]() -> vtkTable* {
    if (!in.hasResults)
      throw Error("no results: Update() has not succeeded");
    std::vector<Vec3> points;
    for (vtkIdType i = 0; obstructions && i < obstructions->GetNumberOfPoints(); ++i)
    {
      points.emplace_back();
      obstructions->GetPoint(i, points.back().data());
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<SensitivitySetting> sweep = SweepSensitivity(*this, points); // its Update()s clear the last one
    in.sweepMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    in.sweep = std::move(sweep);
    in.sweepPoints = points;
    in.sensitivityTable = SensitivityTable(in.sweep);
    return in.sensitivityTable;
  });
}
