// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MeshCheck.h"

#include "MeshRepair.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace medialabc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;

std::uint64_t EdgeKey(int a, int b)
{
  if (a > b)
    std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

int FindRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

int CountSelfIntersections(const SurfaceMesh& mesh)
{
  CgalMesh cm;
  std::vector<CgalMesh::Vertex_index> v;
  v.reserve(mesh.points.size());
  for (const Vec3& p : mesh.points)
    v.push_back(cm.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  for (const auto& t : mesh.triangles)
    if (cm.add_face(v[t[0]], v[t[1]], v[t[2]]) == CgalMesh::null_face())
      return -1;
  std::vector<std::pair<CgalMesh::Face_index, CgalMesh::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(cm, std::back_inserter(pairs));
  return int(pairs.size());
}

} // namespace

SurfaceMesh CleanMesh(const SurfaceMesh& mesh, MeshDiagnostics& diag)
{
  // Exact duplicates by sorting (ties by index, so each group's first is its earliest vertex); new ids
  // in order of first occurrence. O(V log V), no per-vertex allocation.
  const int n = int(mesh.points.size());
  std::vector<int> order(n), first(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return mesh.points[a] != mesh.points[b] ? mesh.points[a] < mesh.points[b] : a < b;
  });
  for (int k = 0; k < n; ++k)
    first[order[k]] = k > 0 && mesh.points[order[k]] == mesh.points[order[k - 1]] ? first[order[k - 1]] : order[k];
  SurfaceMesh out;
  std::vector<int> remap(n);
  for (int i = 0; i < n; ++i)
  {
    if (first[i] == i)
    {
      remap[i] = int(out.points.size());
      out.points.push_back(mesh.points[i]);
    }
    else
      remap[i] = remap[first[i]];
  }
  diag.mergedVertices = int(mesh.points.size() - out.points.size());

  // Degenerate faces dropped; of faces with the same three vertices, the first is kept.
  std::vector<std::array<int, 3>> faces;
  std::vector<std::pair<std::array<int, 3>, int>> keys; // sorted vertex ids, face index
  for (const auto& t : mesh.triangles)
  {
    std::array<int, 3> f{remap[t[0]], remap[t[1]], remap[t[2]]};
    const Vec3 normal = Cross(out.points[f[1]] - out.points[f[0]], out.points[f[2]] - out.points[f[0]]);
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || Norm(normal) == 0.0)
    {
      ++diag.degenerateFaces;
      continue;
    }
    std::array<int, 3> key = f;
    std::sort(key.begin(), key.end());
    keys.push_back({key, int(faces.size())});
    faces.push_back(f);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> duplicate(faces.size(), 0);
  for (std::size_t k = 1; k < keys.size(); ++k)
    if (keys[k].first == keys[k - 1].first)
      duplicate[keys[k].second] = 1;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (duplicate[f])
      ++diag.duplicateFaces;
    else
      out.triangles.push_back(faces[f]);
  }
  // Vertices referenced by no face would become isolated TetGen points; drop them.
  std::vector<int> used(out.points.size(), -1);
  SurfaceMesh compact;
  for (auto& f : out.triangles)
    for (int& v : f)
    {
      if (used[v] < 0)
      {
        used[v] = int(compact.points.size());
        compact.points.push_back(out.points[v]);
      }
      v = used[v];
    }
  compact.triangles = std::move(out.triangles);
  return compact;
}

MeshDiagnostics Diagnose(const SurfaceMesh& mesh, MeshDiagnostics diag)
{
  diag.vertices = int(mesh.points.size());
  diag.faces = int(mesh.triangles.size());
  diag.warnings.clear();

  // Directed use count of each undirected edge: +1 for a->b with a<b, -1 otherwise.
  struct EdgeUse
  {
    int faces = 0;
    int direction = 0;
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(mesh.triangles.size() * 2);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      EdgeUse& e = edges[EdgeKey(a, b)];
      ++e.faces;
      e.direction += (a < b) ? 1 : -1;
    }
  diag.edges = int(edges.size());
  std::vector<int> boundaryParent(mesh.points.size());
  std::iota(boundaryParent.begin(), boundaryParent.end(), 0);
  std::unordered_set<int> boundaryVertices;
  for (const auto& [key, e] : edges)
  {
    if (e.faces == 1)
    {
      ++diag.boundaryEdges;
      const int a = int(key >> 32), b = int(key & 0xffffffffu);
      boundaryParent[FindRoot(boundaryParent, a)] = FindRoot(boundaryParent, b);
      boundaryVertices.insert(a);
      boundaryVertices.insert(b);
    }
    else if (e.faces > 2)
      ++diag.nonManifoldEdges;
    else if (e.direction != 0)
      ++diag.inconsistentEdges;
  }
  std::unordered_set<int> loops;
  for (int v : boundaryVertices)
    loops.insert(FindRoot(boundaryParent, v));
  diag.boundaryLoops = int(loops.size());

  std::vector<int> parent(mesh.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : mesh.triangles)
  {
    parent[FindRoot(parent, t[0])] = FindRoot(parent, t[1]);
    parent[FindRoot(parent, t[1])] = FindRoot(parent, t[2]);
  }
  std::unordered_set<int> roots;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    roots.insert(FindRoot(parent, int(v)));
  diag.components = int(roots.size());

  diag.volume = 0.0;
  diag.area = 0.0;
  for (const auto& t : mesh.triangles)
  {
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    diag.volume += Dot(a, Cross(b, c)) / 6.0;
    diag.area += 0.5 * Norm(Cross(b - a, c - a));
  }
  if (!mesh.points.empty())
  {
    diag.boundsMin = diag.boundsMax = mesh.points[0];
    for (const Vec3& p : mesh.points)
      for (int k = 0; k < 3; ++k)
      {
        diag.boundsMin[k] = std::min(diag.boundsMin[k], p[k]);
        diag.boundsMax[k] = std::max(diag.boundsMax[k], p[k]);
      }
  }

  if (diag.IsClosedManifold())
  {
    const int chi = diag.vertices - diag.edges + diag.faces;
    diag.genus = std::max(0, (2 * diag.components - chi) / 2);
    diag.selfIntersections = CountSelfIntersections(mesh);
  }
  if (diag.genus > 0)
    diag.warnings.push_back("genus " + std::to_string(diag.genus) + ": the surface has handles; cycles of the medial axis will be cut");
  const double extent = Distance(diag.boundsMin, diag.boundsMax);
  if (extent > 0 && extent < 1.0)
    diag.warnings.push_back("bounding box diagonal is " + std::to_string(extent) + " mm: the mesh may be in metres");
  return diag;
}

std::string Problem(const MeshDiagnostics& d)
{
  if (d.faces == 0)
    return "no triangles";
  if (d.components > 1)
    return "not one piece: " + std::to_string(d.components) + " connected components (--repair keeps the largest)";
  if (d.boundaryEdges > 0)
    return "not watertight: " + std::to_string(d.boundaryEdges) + " boundary edges in " +
           std::to_string(d.boundaryLoops) + " holes (--repair fills them)";
  if (d.nonManifoldEdges > 0)
    return "not 2-manifold: " + std::to_string(d.nonManifoldEdges) + " edges shared by more than two triangles";
  if (d.inconsistentEdges > 0)
    return "inconsistent orientation: " + std::to_string(d.inconsistentEdges) +
           " edges with both triangles turning the same way";
  if (d.selfIntersections > 0)
    return "self-intersecting: " + std::to_string(d.selfIntersections) + " face pairs (--repair removes them)";
  if (d.selfIntersections < 0)
    return "the surface could not be built as a closed manifold (pinched vertices)";
  return "";
}

void RequireUsable(const MeshDiagnostics& d, const std::string& file)
{
  const std::string problem = Problem(d);
  if (!problem.empty())
    throw Error(file + ": " + problem);
}

SurfaceMesh CheckedSurface(const SurfaceMesh& raw, const std::string& file, bool repair, MeshDiagnostics& diag)
{
  diag = MeshDiagnostics{};
  for (std::size_t v = 0; v < raw.points.size(); ++v)
    if (!SaneCoordinates(raw.points[v]))
      RequireSaneCoordinates(raw.points[v], file + ": vertex " + std::to_string(v) + " (a wrong --scale or unit?)");
  SurfaceMesh surface = CleanMesh(raw, diag);
  diag = Diagnose(surface, diag);
  if (repair && !Problem(diag).empty())
  {
    std::vector<std::string> report;
    const SurfaceMesh repaired = RepairMesh(surface, RepairOptions{}, report);
    MeshDiagnostics after;
    surface = CleanMesh(repaired, after);
    after = Diagnose(surface, after);
    after.repairs = std::move(report);
    diag = std::move(after);
  }
  RequireUsable(diag, file);
  if (diag.volume < 0)
  {
    surface = Flipped(surface);
    diag = Diagnose(surface, diag);
    diag.warnings.push_back("triangles faced inward (negative volume); orientation reversed");
  }
  return surface;
}

SurfaceMesh Flipped(const SurfaceMesh& mesh)
{
  SurfaceMesh out = mesh;
  for (auto& t : out.triangles)
    std::swap(t[1], t[2]);
  return out;
}

} // namespace medialabc
