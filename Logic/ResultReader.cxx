// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ResultReader.h"

#include "MedialABCIO.h"
#include "Tetrahedralization.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkCellType.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

namespace medialabc {
namespace {

/// `a` if it exists with one component and at least `tuples` tuples; throws Error naming `file` otherwise.
vtkDataArray* RequireArray(vtkDataArray* a, vtkIdType tuples, const std::string& file, const char* name)
{
  if (!a)
    throw Error(file + ": has no '" + name + "' array (not a medialabc result)");
  if (a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() < tuples)
    throw Error(file + ": the '" + std::string(name) + "' array is not one value per point or cell");
  return a;
}

/// Tuple i of `a` as an int; throws Error naming `file` if it is not an integer in int's range.
int IntAt(vtkDataArray* a, vtkIdType i, const std::string& file)
{
  const double v = a->GetTuple1(i);
  if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) || v != std::floor(v))
    throw Error(file + ": '" + std::string(a->GetName() ? a->GetName() : "") + "' value " + std::to_string(v) +
                " is not an integer id");
  return int(v);
}

/// Fills `ids` with the points of `cell`; throws Error naming `file` if one of them does not exist.
void RequireCellPoints(vtkDataSet* data, vtkIdType cell, vtkIdList* ids, const std::string& file)
{
  data->GetCellPoints(cell, ids);
  for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    if (ids->GetId(k) < 0 || ids->GetId(k) >= data->GetNumberOfPoints())
      throw Error(file + ": cell " + std::to_string(cell) + " names a point that does not exist");
}

} // namespace

SavedResult ReadSavedResult(const std::string& dir)
{
  namespace fs = std::filesystem;
  const std::string clFile = dir + "/centerline.vtp", lvFile = dir + "/lv_territories.vtu";
  if (!fs::is_directory(dir))
    throw Error(dir + ": no such result folder");
  if (!fs::exists(clFile))
    throw Error(clFile + ": missing (not a medialabc result folder)");
  if (!fs::exists(lvFile))
    throw Error(lvFile + ": missing (the run had no --lv, so there is no territory to query)");

  const QuietVtkWarnings quiet;
  RequireXmlCountsFit(clFile);
  RequireXmlCountsFit(lvFile);
  vtkNew<vtkXMLPolyDataReader> clReader;
  clReader->SetFileName(clFile.c_str());
  clReader->Update();
  vtkPolyData* cl = clReader->GetOutput();
  if (clReader->GetErrorCode() != 0 || cl->GetNumberOfPoints() == 0)
    throw Error(clFile + ": not a readable centerline");
  const vtkIdType points = cl->GetNumberOfPoints(), cells = cl->GetNumberOfCells();
  vtkDataArray* radius = RequireArray(cl->GetPointData()->GetArray("Radius"), points, clFile, "Radius");
  vtkDataArray* nodeId = RequireArray(cl->GetPointData()->GetArray("NodeId"), points, clFile, "NodeId");
  vtkDataArray* segmentId = RequireArray(cl->GetCellData()->GetArray("SegmentId"), cells, clFile, "SegmentId");
  vtkDataArray* arteryId = RequireArray(cl->GetCellData()->GetArray("ArteryId"), cells, clFile, "ArteryId");

  AxisForest f;
  const vtkIdType n = cl->GetNumberOfPoints();
  f.position.resize(n);
  f.radius.resize(n);
  f.parent.assign(n, -1);
  f.segment.assign(n, -1);
  f.artery.assign(n, -1);
  f.localNode.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    cl->GetPoint(i, f.position[i].data());
    f.radius[i] = radius->GetTuple1(i);
    f.localNode[i] = IntAt(nodeId, i, clFile);
  }
  f.segmentEnd.assign(cl->GetNumberOfCells(), -1);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cl->GetNumberOfCells(); ++c)
  {
    RequireCellPoints(cl, c, ids, clFile);
    const int s = IntAt(segmentId, c, clFile);
    if (s < 0 || s >= cl->GetNumberOfCells() || ids->GetNumberOfIds() < 2)
      throw Error(clFile + ": malformed segment " + std::to_string(c));
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType p = ids->GetId(k);
      f.artery[p] = IntAt(arteryId, c, clFile);
      if (k > 0)
      {
        f.parent[p] = int(ids->GetId(k - 1));
        f.segment[p] = s;
      }
      else if (f.segment[p] < 0)
        f.segment[p] = s; // a root belongs to its first segment; a junction keeps the one it ends
    }
    f.segmentEnd[s] = int(ids->GetId(ids->GetNumberOfIds() - 1));
  }

  vtkNew<vtkXMLUnstructuredGridReader> lvReader;
  lvReader->SetFileName(lvFile.c_str());
  lvReader->Update();
  SavedResult saved;
  saved.lvTets = lvReader->GetOutput();
  vtkUnstructuredGrid* lv = saved.lvTets;
  if (lvReader->GetErrorCode() != 0 || lv->GetNumberOfCells() == 0)
    throw Error(lvFile + ": not a readable tetrahedral mesh");
  const vtkIdType tets = lv->GetNumberOfCells();
  vtkDataArray* tetNode = RequireArray(lv->GetCellData()->GetArray("NodeId"), tets, lvFile, "NodeId");
  vtkDataArray* tetArtery = RequireArray(lv->GetCellData()->GetArray("ArteryId"), tets, lvFile, "ArteryId");

  std::map<std::pair<int, int>, int> global;
  for (vtkIdType i = 0; i < n; ++i)
    global[{f.artery[i], f.localNode[i]}] = int(i);
  std::vector<double> nodeVolume(n, 0.0);
  double total = 0.0;
  saved.tetNode.resize(lv->GetNumberOfCells());
  for (vtkIdType t = 0; t < lv->GetNumberOfCells(); ++t)
  {
    const auto it = global.find({IntAt(tetArtery, t, lvFile), IntAt(tetNode, t, lvFile)});
    if (it == global.end() || lv->GetCellType(t) != VTK_TETRA)
      throw Error(lvFile + ": cell " + std::to_string(t) + " names no node of the centerline");
    RequireCellPoints(lv, t, ids, lvFile);
    if (ids->GetNumberOfIds() != 4)
      throw Error(lvFile + ": cell " + std::to_string(t) + " is a tetrahedron without 4 points");
    Vec3 p[4];
    for (int k = 0; k < 4; ++k)
      lv->GetPoint(ids->GetId(k), p[k].data());
    const double volume = TetVolume(p[0], p[1], p[2], p[3]);
    nodeVolume[it->second] += volume;
    total += volume;
    saved.tetNode[t] = it->second;
  }
  saved.index = std::make_unique<TerritoryIndex>(std::move(f), std::move(nodeVolume), total);
  return saved;
}

} // namespace medialabc
