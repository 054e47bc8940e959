// SPDX-License-Identifier: AGPL-3.0-or-later
#include "DelaunayLV.h"

#include "ArterySegmentation.h"
#include "SpatialOrder.h"
#include "SurfaceQuery.h"
#include "Tetrahedralization.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/intersections.h>

#include <limits>
#include <memory>

namespace medialabc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>; // the surface vertex id
using Cb = CGAL::Triangulation_cell_base_with_info_3<int, Kernel, CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
using Cell = Delaunay::Cell_handle;

constexpr signed char kInside = 1, kOutside = -1;

/// Whether the plane through a and generators i, j of g (p, q, r of the cell's cone at a, then b, t
/// of the triangle's wedge at a) weakly separates the cone from the wedge. The two generators that
/// span the plane lie on it and are not evaluated: a predicate that is exactly zero costs CGAL's exact
/// arithmetic. A collinear a, g[i], g[j] spans no plane.
bool Separates(const Point& a, const Point* g, int i, int j)
{
  if (CGAL::collinear(a, g[i], g[j]))
    return false;
  bool conePos = true, coneNeg = true, wedgePos = true, wedgeNeg = true;
  for (int k = 0; k < 5; ++k)
    if (k != i && k != j)
    {
      const CGAL::Orientation o = CGAL::orientation(a, g[i], g[j], g[k]);
      bool& pos = k < 3 ? conePos : wedgePos;
      bool& neg = k < 3 ? coneNeg : wedgeNeg;
      pos = pos && o != CGAL::NEGATIVE;
      neg = neg && o != CGAL::POSITIVE;
    }
  return (conePos && wedgeNeg) || (coneNeg && wedgePos);
}

/// A cell (a, p, q, r) and a surface triangle (a, b, t) that share only a: whether the triangle meets
/// the cell's interior or lies in the plane of one of its facets. Near a both are cones, and two
/// cones with one apex have disjoint interiors exactly when a plane through the apex separates them;
/// the candidates (a Minkowski sum's facets) are the planes through a and two of the generators.
bool CutsAtVertex(const Point& a, const Point& p, const Point& q, const Point& r, const Point& b, const Point& t)
{
  const Point g[5] = {p, q, r, b, t};
  // The triangle's own plane first: it rejects most cells of a vertex's star.
  CGAL::Orientation side[3];
  bool above = true, below = true;
  for (int k = 0; k < 3; ++k)
  {
    side[k] = CGAL::orientation(a, b, t, g[k]);
    above = above && side[k] != CGAL::NEGATIVE;
    below = below && side[k] != CGAL::POSITIVE;
  }
  if (above || below)
  {
    // Disjoint interiors, but a facet of the cell through a may lie in the triangle's plane: the
    // flood must not cross it, so the cell counts as cut (rare: flat stretches of surface).
    for (int k = 0; k < 3; ++k)
      if (side[k] == CGAL::ZERO && side[(k + 1) % 3] == CGAL::ZERO)
        return true;
    return false;
  }
  for (int k = 0; k < 3; ++k)
    if (Separates(a, g, k, (k + 1) % 3))
      return false;
  for (int k = 0; k < 3; ++k)
    for (int w = 3; w < 5; ++w)
      if (Separates(a, g, k, w))
        return false;
  return true;
}

/// A cell (a, b, p, q) and a surface triangle (a, b, t) that share the edge ab: whether the triangle
/// enters the cell's dihedral wedge at ab, or lies on one of its two facets there.
bool CutsAtEdge(const Point& a, const Point& b, const Point& p, const Point& q, const Point& t)
{
  const CGAL::Orientation toP = CGAL::orientation(a, b, p, t), toQ = CGAL::orientation(a, b, q, t);
  return (toP == CGAL::ZERO || toP == CGAL::orientation(a, b, p, q)) &&
         (toQ == CGAL::ZERO || toQ == CGAL::orientation(a, b, q, p));
}

/// Whether surface triangle `tri` may hold points of both sides inside the cell on vertices `cell`,
/// or lie on one of its facets: then neither its side nor a flood across it can be trusted. Exact,
/// conservative only where they share no vertex (touching counts).
bool Cuts(const std::array<int, 4>& cell, const std::array<int, 3>& tri, const std::vector<Point>& point)
{
  int shared[4], other[4], sharedCount = 0, otherCount = 0;
  bool triShared[3] = {false, false, false};
  for (int id : cell)
  {
    bool isShared = false;
    for (int j = 0; j < 3; ++j)
      if (tri[j] == id)
        isShared = triShared[j] = true;
    (isShared ? shared[sharedCount++] : other[otherCount++]) = id;
  }
  int triOther[3], triOtherCount = 0;
  for (int j = 0; j < 3; ++j)
    if (!triShared[j])
      triOther[triOtherCount++] = tri[j];
  switch (sharedCount)
  {
  case 0:
    return CGAL::do_intersect(Kernel::Tetrahedron_3(point[other[0]], point[other[1]], point[other[2]], point[other[3]]),
                              Kernel::Triangle_3(point[tri[0]], point[tri[1]], point[tri[2]]));
  case 1:
    return CutsAtVertex(point[shared[0]], point[other[0]], point[other[1]], point[other[2]], point[triOther[0]],
                        point[triOther[1]]);
  case 2:
    return CutsAtEdge(point[shared[0]], point[shared[1]], point[other[0]], point[other[1]], point[triOther[0]]);
  default: // the triangle is a facet of the cell: it was found as one
    return false;
  }
}

} // namespace

TetMesh InteriorDelaunay(const SurfaceMesh& surface, const std::string& file, InteriorDelaunayStats* stats)
{
  const int n = int(surface.points.size());
  std::vector<Point> point(n);
  std::vector<std::pair<Point, int>> input(n);
  for (int i = 0; i < n; ++i)
    input[i] = {point[i] = Point(surface.points[i][0], surface.points[i][1], surface.points[i][2]), i};
  Delaunay dt;
  dt.insert(input.begin(), input.end()); // spatially sorted by CGAL
  if (dt.dimension() < 3)
    throw Error(file + ": the LV surface's vertices span no volume");
  if (int(dt.number_of_vertices()) != n)
    throw Error(file + ": the LV surface has coincident vertices");

  // The finite cells as flat arrays: vertex ids, and the cell across each facet (-1: an infinite one).
  int cellCount = 0;
  for (Cell c : dt.all_cell_handles())
    c->info() = dt.is_infinite(c) ? -1 : cellCount++;
  std::vector<std::array<int, 4>> cellVertex(cellCount), cellNeighbor(cellCount);
  for (Cell c : dt.finite_cell_handles())
    for (int k = 0; k < 4; ++k)
    {
      cellVertex[c->info()][k] = c->vertex(k)->info();
      cellNeighbor[c->info()][k] = c->neighbor(k)->info();
    }
  dt.clear();

  // Vertex -> its cells (CSR), for facet look-ups and the stars of the triangles that are not facets.
  std::vector<int> first(n + 1, 0), incident(4 * std::size_t(cellCount));
  for (const auto& cell : cellVertex)
    for (int v : cell)
      ++first[v + 1];
  for (int v = 0; v < n; ++v)
    first[v + 1] += first[v];
  {
    std::vector<int> next(first.begin(), first.end() - 1);
    for (int id = 0; id < cellCount; ++id)
      for (int v : cellVertex[id])
        incident[next[v]++] = id;
  }
  auto indexOf = [&](int id, int v) {
    const auto& cell = cellVertex[id];
    return cell[0] == v ? 0 : cell[1] == v ? 1 : cell[2] == v ? 2 : cell[3] == v ? 3 : -1;
  };

  // Surface triangles that are Delaunay facets: each tells the side of its two cells.
  std::vector<signed char> side(cellCount, 0), claim(cellCount, 0);
  std::vector<unsigned char> surfaceFacet(cellCount, 0); // bit k: the facet opposite vertex k
  std::vector<char> cut(cellCount, 0);
  std::vector<int> missing;
  auto mark = [&](int id, int facet, signed char s) {
    if (id < 0)
      return;
    surfaceFacet[id] |= (unsigned char)(1u << facet);
    if (claim[id] != 0 && claim[id] != s) // two of its facets disagree: it holds both sides
      cut[id] = 1;
    claim[id] = s;
  };
  for (std::size_t f = 0; f < surface.triangles.size(); ++f)
  {
    const auto& tri = surface.triangles[f];
    int c = -1, l = -1;
    for (int e = first[tri[0]]; e < first[tri[0] + 1] && c < 0; ++e)
      if (indexOf(incident[e], tri[1]) >= 0 && indexOf(incident[e], tri[2]) >= 0)
      {
        c = incident[e];
        l = 6 - indexOf(c, tri[0]) - indexOf(c, tri[1]) - indexOf(c, tri[2]);
      }
    if (c < 0) // every facet has a finite cell, which lies in the star of each of its corners
    {
      missing.push_back(int(f));
      continue;
    }
    // The surface faces outward: the cell whose far vertex lies where the normal points is outside.
    const bool cOutside =
      CGAL::orientation(point[tri[0]], point[tri[1]], point[tri[2]], point[cellVertex[c][l]]) == CGAL::POSITIVE;
    const int other = cellNeighbor[c][l];
    mark(c, l, cOutside ? kOutside : kInside);
    if (other >= 0)
      mark(other, 6 - indexOf(other, tri[0]) - indexOf(other, tri[1]) - indexOf(other, tri[2]), cOutside ? kInside : kOutside);
  }

  // The cells a missing triangle cuts: a walk from the stars of its corners across cut cells (the
  // cells it meets are connected through facets, and those near a corner are in the corner's star).
  std::vector<int> testedFor(cellCount, -1), walk;
  for (std::size_t m = 0; m < missing.size(); ++m)
  {
    const auto& tri = surface.triangles[missing[m]];
    walk.clear();
    auto visit = [&](int id) {
      if (id < 0 || testedFor[id] == int(m))
        return;
      testedFor[id] = int(m);
      if (Cuts(cellVertex[id], tri, point))
      {
        cut[id] = 1;
        walk.push_back(id);
      }
    };
    for (int v : tri)
      for (int e = first[v]; e < first[v + 1]; ++e)
        visit(incident[e]);
    for (std::size_t w = 0; w < walk.size(); ++w)
      for (int nb : cellNeighbor[walk[w]])
        visit(nb);
  }

  std::unique_ptr<SurfaceQuery> query;
  int exactTests = 0;
  auto testExactly = [&](int id) {
    if (!query)
      query = std::make_unique<SurfaceQuery>(surface);
    const auto& cell = cellVertex[id];
    const Vec3 centre = 0.25 * (surface.points[cell[0]] + surface.points[cell[1]] + surface.points[cell[2]] + surface.points[cell[3]]);
    side[id] = query->Inside(centre) ? kInside : kOutside;
    ++exactTests;
  };
  for (int id = 0; id < cellCount; ++id)
    if (cut[id])
      testExactly(id);

  // The flood: uncut cells keep the side of their surface facets, the infinite cells are outside,
  // and a facet that is no surface triangle joins two uncut cells of one side.
  std::vector<int> stack;
  auto reach = [&](int id, signed char s) {
    if (!cut[id] && side[id] == 0)
    {
      side[id] = s;
      stack.push_back(id);
    }
  };
  for (int id = 0; id < cellCount; ++id)
    if (!cut[id] && claim[id] != 0)
      reach(id, claim[id]);
  for (int id = 0; id < cellCount; ++id)
    for (int k = 0; k < 4; ++k)
      if (cellNeighbor[id][k] < 0 && !(surfaceFacet[id] >> k & 1))
        reach(id, kOutside);
  auto flood = [&] {
    while (!stack.empty())
    {
      const int id = stack.back();
      stack.pop_back();
      for (int k = 0; k < 4; ++k)
        if (cellNeighbor[id][k] >= 0 && !(surfaceFacet[id] >> k & 1))
          reach(cellNeighbor[id][k], side[id]);
    }
  };
  flood();
  for (int id = 0; id < cellCount; ++id) // pockets walled in by cut cells
    if (side[id] == 0)
    {
      testExactly(id);
      stack.push_back(id);
      flood();
    }

  // Every facet of an uncut cell must agree with the surface; if one does not, a cut was missed
  // (it never has been): then every cell is tested on its own.
  bool consistent = true;
  for (int id = 0; id < cellCount && consistent; ++id)
    if (!cut[id])
      for (int k = 0; k < 4; ++k)
      {
        const int nb = cellNeighbor[id][k];
        const signed char across = nb < 0 ? kOutside : cut[nb] ? 0 : side[nb];
        const bool onSurface = surfaceFacet[id] >> k & 1;
        if (across != 0 && (onSurface ? across == side[id] : across != side[id]))
          consistent = false;
      }
  if (!consistent)
    for (int id = 0; id < cellCount; ++id)
      testExactly(id);

  TetMesh mesh;
  mesh.points = surface.points;
  std::vector<int> kept(cellCount, -1);
  for (int id = 0; id < cellCount; ++id)
    if (side[id] == kInside)
    {
      kept[id] = int(mesh.tets.size());
      mesh.tets.push_back(cellVertex[id]);
    }
  if (mesh.tets.empty())
    throw Error(file + ": no Delaunay cell lies inside the LV surface");
  mesh.neighbors.resize(mesh.tets.size());
  for (int id = 0; id < cellCount; ++id)
    if (kept[id] >= 0)
      for (int k = 0; k < 4; ++k)
      {
        const int nb = cellNeighbor[id][k];
        mesh.neighbors[kept[id]][k] = nb < 0 ? -1 : kept[nb];
      }
  SortTetsSpatially(mesh);
  if (stats)
    *stats = {cellCount, int(missing.size()), exactTests, !consistent};
  return mesh;
}

std::vector<int> SurfaceFaceTets(const TetMesh& mesh, const SurfaceMesh& surface)
{
  std::vector<int> faceTet = BoundaryFaceTets(mesh, surface);
  std::vector<int> first(mesh.points.size() + 1, 0), incident;
  bool built = false;
  for (std::size_t f = 0; f < faceTet.size(); ++f)
  {
    if (faceTet[f] >= 0)
      continue;
    if (!built) // vertex -> tets, only when some triangle needs it
    {
      for (const auto& t : mesh.tets)
        for (int v : t)
          ++first[v + 1];
      for (std::size_t v = 0; v + 1 < first.size(); ++v)
        first[v + 1] += first[v];
      incident.resize(4 * mesh.tets.size());
      std::vector<int> next(first.begin(), first.end() - 1);
      for (std::size_t t = 0; t < mesh.tets.size(); ++t)
        for (int v : mesh.tets[t])
          incident[next[v]++] = int(t);
      built = true;
    }
    const auto& tri = surface.triangles[f];
    const Vec3 centre = (1.0 / 3.0) * (surface.points[tri[0]] + surface.points[tri[1]] + surface.points[tri[2]]);
    double best = std::numeric_limits<double>::infinity();
    for (int v : tri)
      if (std::size_t(v) + 1 < first.size())
        for (int e = first[v]; e < first[v + 1]; ++e)
        {
          const Vec3 d = TetCentroid(mesh, incident[e]) - centre;
          if (Dot(d, d) < best)
          {
            best = Dot(d, d);
            faceTet[f] = incident[e];
          }
        }
  }
  return faceTet;
}

} // namespace medialabc
