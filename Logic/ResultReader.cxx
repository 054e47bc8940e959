// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ResultReader.h"

#include "MedialABCIO.h"
#include "Tetrahedralization.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkCellType.h>
#include <vtkUnsignedCharArray.h>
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

/// A cell array's cells, flat: cell c is id[offset[c]] .. id[offset[c + 1] - 1].
struct Cells
{
  std::vector<vtkIdType> offset{0}, id;
  vtkIdType Count() const { return vtkIdType(offset.size()) - 1; }
  vtkIdType Size(vtkIdType c) const { return offset[c + 1] - offset[c]; }
};

/// The cells of `cells`, after checking what VTK's XML readers leave unchecked and vtkDataSet's cell
/// accessors then trust (an empty cell crashes vtkPolyData::GetCellPoints): offsets that rise from 0
/// to the connectivity's length, and point ids of existing points. Throws Error naming `file`.
Cells CheckedCells(vtkCellArray* cells, vtkIdType points, const std::string& file)
{
  Cells result;
  vtkDataArray* offsets = cells ? cells->GetOffsetsArray() : nullptr;
  vtkDataArray* ids = cells ? cells->GetConnectivityArray() : nullptr;
  if (!offsets || !ids || offsets->GetNumberOfTuples() == 0)
    return result;
  const vtkIdType n = offsets->GetNumberOfTuples() - 1, length = ids->GetNumberOfTuples();
  if (offsets->GetNumberOfComponents() != 1 || ids->GetNumberOfComponents() != 1 || offsets->GetTuple1(0) != 0)
    throw Error(file + ": malformed cell arrays");
  result.offset.resize(n + 1);
  for (vtkIdType c = 0; c <= n; ++c)
  {
    const double o = offsets->GetTuple1(c);
    if (!(o >= double(c > 0 ? result.offset[c - 1] : 0) && o <= double(length)))
      throw Error(file + ": cell " + std::to_string(c) + " has offsets outside its connectivity");
    result.offset[c] = vtkIdType(o);
  }
  if (result.offset[n] != length)
    throw Error(file + ": the cell offsets do not cover the connectivity");
  result.id.resize(length);
  for (vtkIdType k = 0; k < length; ++k)
  {
    const double v = ids->GetTuple1(k);
    if (!(v >= 0 && v < double(points)))
      throw Error(file + ": a cell names a point that does not exist");
    result.id[k] = vtkIdType(v);
  }
  return result;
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
  vtkNew<vtkXMLPolyDataReader> clReader;
  ReadXmlFile(clReader, clFile, "centerline");
  vtkPolyData* cl = clReader->GetOutput();
  if (cl->GetNumberOfPoints() == 0)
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
    RequireSaneCoordinates(f.position[i], clFile + ": point " + std::to_string(i));
    if (!(std::isfinite(f.radius[i]) && f.radius[i] >= 0))
      throw Error(clFile + ": point " + std::to_string(i) + " has a Radius that is negative or not finite");
  }
  if (cl->GetNumberOfVerts() + cl->GetNumberOfPolys() + cl->GetNumberOfStrips() > 0)
    throw Error(clFile + ": holds cells other than lines (not a medialabc centerline)");
  const Cells lines = CheckedCells(cl->GetLines(), n, clFile);
  if (lines.Count() != cells)
    throw Error(clFile + ": malformed cell arrays");
  f.segmentEnd.assign(lines.Count(), -1);
  for (vtkIdType c = 0; c < lines.Count(); ++c)
  {
    const int s = IntAt(segmentId, c, clFile);
    if (s < 0 || s >= lines.Count() || lines.Size(c) < 2)
      throw Error(clFile + ": malformed segment " + std::to_string(c));
    for (vtkIdType k = lines.offset[c]; k < lines.offset[c + 1]; ++k)
    {
      const vtkIdType p = lines.id[k];
      f.artery[p] = IntAt(arteryId, c, clFile);
      if (k > lines.offset[c])
      {
        f.parent[p] = int(lines.id[k - 1]);
        f.segment[p] = s;
      }
      else if (f.segment[p] < 0)
        f.segment[p] = s; // a root belongs to its first segment; a junction keeps the one it ends
    }
    f.segmentEnd[s] = int(lines.id[lines.offset[c + 1] - 1]);
  }
  // Every node's path up must reach a root: segments that close a loop are no centerline (the query
  // would answer from a tree that is not there). Each node is walked once: 1 on the walk, 2 done.
  std::vector<char> state(n, 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    std::vector<int> walk;
    int v = int(i);
    for (; v >= 0 && state[v] == 0; v = f.parent[v])
      state[v] = 1, walk.push_back(v);
    if (v >= 0 && state[v] == 1)
      throw Error(clFile + ": its segments close a loop at point " + std::to_string(v) + " (not a medialabc centerline)");
    for (int w : walk)
      state[w] = 2;
  }

  vtkNew<vtkXMLUnstructuredGridReader> lvReader;
  ReadXmlFile(lvReader, lvFile, "tetrahedral mesh");
  SavedResult saved;
  saved.lvTets = lvReader->GetOutput();
  vtkUnstructuredGrid* lv = saved.lvTets;
  if (lv->GetNumberOfCells() == 0)
    throw Error(lvFile + ": not a readable tetrahedral mesh");
  const vtkIdType tets = lv->GetNumberOfCells();
  vtkDataArray* tetNode = RequireArray(lv->GetCellData()->GetArray("NodeId"), tets, lvFile, "NodeId");
  vtkDataArray* tetArtery = RequireArray(lv->GetCellData()->GetArray("ArteryId"), tets, lvFile, "ArteryId");

  const Cells lvCells = CheckedCells(lv->GetCells(), lv->GetNumberOfPoints(), lvFile);
  vtkUnsignedCharArray* types = lv->GetCellTypesArray();
  if (lvCells.Count() != tets || !types || types->GetNumberOfTuples() != tets)
    throw Error(lvFile + ": malformed cell arrays");
  std::map<std::pair<int, int>, int> global;
  for (vtkIdType i = 0; i < n; ++i)
    global[{f.artery[i], f.localNode[i]}] = int(i);
  std::vector<double> nodeVolume(n, 0.0);
  double total = 0.0;
  saved.tetNode.resize(tets);
  for (vtkIdType t = 0; t < tets; ++t)
  {
    const auto it = global.find({IntAt(tetArtery, t, lvFile), IntAt(tetNode, t, lvFile)});
    if (it == global.end() || types->GetValue(t) != VTK_TETRA)
      throw Error(lvFile + ": cell " + std::to_string(t) + " names no node of the centerline");
    if (lvCells.Size(t) != 4)
      throw Error(lvFile + ": cell " + std::to_string(t) + " is a tetrahedron without 4 points");
    Vec3 p[4];
    for (int k = 0; k < 4; ++k)
    {
      lv->GetPoint(lvCells.id[lvCells.offset[t] + k], p[k].data());
      RequireSaneCoordinates(p[k], lvFile + ": point " + std::to_string(lvCells.id[lvCells.offset[t] + k]));
    }
    const double volume = TetVolume(p[0], p[1], p[2], p[3]);
    nodeVolume[it->second] += volume;
    total += volume;
    saved.tetNode[t] = it->second;
  }
  saved.index = std::make_unique<TerritoryIndex>(std::move(f), std::move(nodeVolume), total);
  return saved;
}

} // namespace medialabc
