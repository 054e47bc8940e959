// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ResultReader.h"

#include "Tetrahedralization.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkCellType.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <filesystem>
#include <map>

namespace medialabc {
namespace {

vtkDataArray* RequireArray(vtkDataArray* a, const std::string& file, const char* name)
{
  if (!a)
    throw Error(file + ": has no '" + name + "' array (not a medialabc result)");
  return a;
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

  vtkNew<vtkXMLPolyDataReader> clReader;
  clReader->SetFileName(clFile.c_str());
  clReader->Update();
  vtkPolyData* cl = clReader->GetOutput();
  if (clReader->GetErrorCode() != 0 || cl->GetNumberOfPoints() == 0)
    throw Error(clFile + ": not a readable centerline");
  vtkDataArray* radius = RequireArray(cl->GetPointData()->GetArray("Radius"), clFile, "Radius");
  vtkDataArray* nodeId = RequireArray(cl->GetPointData()->GetArray("NodeId"), clFile, "NodeId");
  vtkDataArray* segmentId = RequireArray(cl->GetCellData()->GetArray("SegmentId"), clFile, "SegmentId");
  vtkDataArray* arteryId = RequireArray(cl->GetCellData()->GetArray("ArteryId"), clFile, "ArteryId");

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
    f.localNode[i] = int(nodeId->GetTuple1(i));
  }
  f.segmentEnd.assign(cl->GetNumberOfCells(), -1);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cl->GetNumberOfCells(); ++c)
  {
    cl->GetCellPoints(c, ids);
    const int s = int(segmentId->GetTuple1(c));
    if (s < 0 || s >= cl->GetNumberOfCells() || ids->GetNumberOfIds() < 2)
      throw Error(clFile + ": malformed segment " + std::to_string(c));
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType p = ids->GetId(k);
      f.artery[p] = int(arteryId->GetTuple1(c));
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
  vtkDataArray* tetNode = RequireArray(lv->GetCellData()->GetArray("NodeId"), lvFile, "NodeId");
  vtkDataArray* tetArtery = RequireArray(lv->GetCellData()->GetArray("ArteryId"), lvFile, "ArteryId");

  std::map<std::pair<int, int>, int> global;
  for (vtkIdType i = 0; i < n; ++i)
    global[{f.artery[i], f.localNode[i]}] = int(i);
  std::vector<double> nodeVolume(n, 0.0);
  double total = 0.0;
  saved.tetNode.resize(lv->GetNumberOfCells());
  for (vtkIdType t = 0; t < lv->GetNumberOfCells(); ++t)
  {
    const auto it = global.find({int(tetArtery->GetTuple1(t)), int(tetNode->GetTuple1(t))});
    if (it == global.end() || lv->GetCellType(t) != VTK_TETRA)
      throw Error(lvFile + ": cell " + std::to_string(t) + " names no node of the centerline");
    lv->GetCellPoints(t, ids);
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
