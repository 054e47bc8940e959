// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/FromPolyData.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <cmath>

namespace medialabc {
namespace {

/// Throws unless every cell of `cells` names only points below `points` (VTK's readers do not check).
void RequireValidIds(vtkCellArray* cells, vtkIdType points, const std::string& name)
{
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
    for (vtkIdType k = 0; k < n; ++k)
      if (ids[k] < 0 || ids[k] >= points)
        throw Error(name + ": a face names a vertex that does not exist (index " + std::to_string(ids[k]) + " of " +
                    std::to_string(points) + " vertices)");
}

} // namespace

SurfaceMesh FromPolyData(vtkPolyData* polyData, const std::string& name)
{
  if (!polyData || polyData->GetNumberOfPolys() == 0)
    throw Error(name + ": not a mesh (no polygons)");
  RequireValidIds(polyData->GetPolys(), polyData->GetNumberOfPoints(), name);
  RequireValidIds(polyData->GetStrips(), polyData->GetNumberOfPoints(), name);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(polyData);
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  triangles->Update();
  vtkPolyData* t = triangles->GetOutput();
  SurfaceMesh out;
  out.points.resize(t->GetNumberOfPoints());
  for (vtkIdType i = 0; i < t->GetNumberOfPoints(); ++i)
  {
    t->GetPoint(i, out.points[i].data());
    for (double c : out.points[i])
      if (!std::isfinite(c))
        throw Error(name + ": non-finite (NaN or infinite) vertex coordinates");
  }
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  auto polys = t->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    if (n == 3)
      out.triangles.push_back({int(ids[0]), int(ids[1]), int(ids[2])});
  if (out.triangles.empty())
    throw Error(name + ": not a mesh (no triangles)");
  return out;
}

vtkSmartPointer<vtkPolyData> PolyDataFromSurface(const SurfaceMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(mesh.points.size()));
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    points->SetPoint(vtkIdType(i), mesh.points[i].data());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : mesh.triangles)
  {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  return polyData;
}

} // namespace medialabc
