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

/// Whether a plane through a, x, y weakly separates the cone at a over p, q, r from the wedge at a
/// over b, t (all signs exact). A collinear a, x, y spans no plane.
bool Separates(const Point& a, const Point& x, const Point& y, const Point* cone, const Point* wedge)
{
  if (CGAL::collinear(a, x, y))
    return false;
  bool conePos = true, coneNeg = true, wedgePos = true, wedgeNeg = true;
  for (int i = 0; i < 3; ++i)
  {
    const CGAL::Orientation o = CGAL::orientation(a, x, y, cone[i]);
    conePos = conePos && o != CGAL::NEGATIVE;
    coneNeg = coneNeg && o != CGAL::POSITIVE;
  }
  for (int i = 0; i < 2; ++i)
  {
    const CGAL::Orientation o = CGAL::orientation(a, x, y, wedge[i]);
    wedgePos = wedgePos && o != CGAL::NEGATIVE;
    wedgeNeg = wedgeNeg && o != CGAL::POSITIVE;
  }
  return (conePos && wedgeNeg) || (coneNeg && wedgePos);
}

/// A cell (a, p, q, r) and a surface triangle (a, b, t) that share only a: whether the triangle meets
/// the cell's interior or lies in the plane of one of its facets. Near a both are cones, and two
/// cones with one apex have disjoint interiors exactly when a plane through the apex separates them;
/// the candidates (a Minkowski sum's facets) are the planes through a and two of the generators.
bool CutsAtVertex(const Point& a, const Point& p, const Point& q, const Point& r, const Point& b, const Point& t)
{
  const Point cone[3] = {p, q, r}, wedge[2] = {b, t};
  // The triangle's own plane first: it rejects most cells of a vertex's star.
  if (Separates(a, b, t, cone, wedge))
  {
    // Disjoint interiors, but a facet of the cell through a may lie in the triangle's plane: the
    // flood must not cross it, so the cell counts as cut (rare: flat stretches of surface).
    for (int i = 0; i < 3; ++i)
      if (CGAL::orientation(a, b, t, cone[i]) == CGAL::ZERO && CGAL::orientation(a, b, t, cone[(i + 1) % 3]) == CGAL::ZERO)
        return true;
    return false;
  }
  for (int i = 0; i < 3; ++i)
    if (Separates(a, cone[i], cone[(i + 1) % 3], cone, wedge))
      return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j)
      if (Separates(a, cone[i], wedge[j], cone, wedge))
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

/// Whether surface triangle `tri` may hold points of both sides inside finite cell c, or lie on one
/// of its facets: then neither its side nor a flood across it can be trusted. Exact, conservative
/// only where they share no vertex (touching counts).
bool Cuts(const Cell& c, const std::array<int, 3>& tri, const std::vector<Point>& point)
{
  int sharedCell[4], otherCell[4], sharedCount = 0, otherCount = 0;
  bool triShared[3] = {false, false, false};
  for (int k = 0; k < 4; ++k)
  {
    const int id = c->vertex(k)->info();
    bool shared = false;
    for (int j = 0; j < 3; ++j)
      if (tri[j] == id)
      {
        shared = triShared[j] = true;
      }
    (shared ? sharedCell[sharedCount++] : otherCell[otherCount++]) = id;
  }
  int triOther[3], triOtherCount = 0;
  for (int j = 0; j < 3; ++j)
    if (!triShared[j])
      triOther[triOtherCount++] = tri[j];
  switch (sharedCount)
  {
  case 0:
    return CGAL::do_intersect(Kernel::Tetrahedron_3(point[otherCell[0]], point[otherCell[1]], point[otherCell[2]], point[otherCell[3]]),
                              Kernel::Triangle_3(point[tri[0]], point[tri[1]], point[tri[2]]));
  case 1:
    return CutsAtVertex(point[sharedCell[0]], point[otherCell[0]], point[otherCell[1]], point[otherCell[2]],
                        point[triOther[0]], point[triOther[1]]);
  case 2:
    return CutsAtEdge(point[sharedCell[0]], point[sharedCell[1]], point[otherCell[0]], point[otherCell[1]],
                      point[triOther[0]]);
  default: // the triangle is a facet of c: it was found as one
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
  std::vector<Delaunay::Vertex_handle> vertex(n);
  for (auto v : dt.finite_vertex_handles())
    vertex[v->info()] = v;
  std::vector<Cell> cells;
  cells.reserve(dt.number_of_finite_cells());
  for (Cell c : dt.all_cell_handles())
    c->info() = -1;
  for (Cell c : dt.finite_cell_handles())
  {
    c->info() = int(cells.size());
    cells.push_back(c);
  }
  const int cellCount = int(cells.size());

  // Vertex -> its finite cells, for the stars of the triangles that are not facets.
  std::vector<int> first(n + 1, 0), incident(4 * std::size_t(cellCount));
  for (Cell c : cells)
    for (int k = 0; k < 4; ++k)
      ++first[c->vertex(k)->info() + 1];
  for (int v = 0; v < n; ++v)
    first[v + 1] += first[v];
  {
    std::vector<int> next(first.begin(), first.end() - 1);
    for (int id = 0; id < cellCount; ++id)
      for (int k = 0; k < 4; ++k)
        incident[next[cells[id]->vertex(k)->info()]++] = id;
  }

  // Surface triangles that are Delaunay facets: each tells the side of its two cells.
  std::vector<signed char> side(cellCount, 0), claim(cellCount, 0);
  std::vector<unsigned char> surfaceFacet(cellCount, 0); // bit k: the facet opposite vertex k
  std::vector<char> cut(cellCount, 0);
  std::vector<int> missing;
  auto mark = [&](const Cell& c, int facet, signed char s) {
    if (dt.is_infinite(c))
      return;
    const int id = c->info();
    surfaceFacet[id] |= (unsigned char)(1u << facet);
    if (claim[id] != 0 && claim[id] != s) // two of its facets disagree: it holds both sides
      cut[id] = 1;
    claim[id] = s;
  };
  for (std::size_t f = 0; f < surface.triangles.size(); ++f)
  {
    const auto& tri = surface.triangles[f];
    Cell c;
    int i = 0, j = 0, k = 0;
    if (!dt.is_facet(vertex[tri[0]], vertex[tri[1]], vertex[tri[2]], c, i, j, k))
    {
      missing.push_back(int(f));
      continue;
    }
    const int l = 6 - i - j - k;
    const Cell other = c->neighbor(l);
    // The surface faces outward: the cell whose far vertex lies where the normal points is outside.
    const bool cOutside = dt.is_infinite(c) || CGAL::orientation(point[tri[0]], point[tri[1]], point[tri[2]],
                                                                  c->vertex(l)->point()) == CGAL::POSITIVE;
    mark(c, l, cOutside ? kOutside : kInside);
    mark(other, other->index(c), cOutside ? kInside : kOutside);
  }

  // The cells a missing triangle cuts: a walk from the stars of its corners across cut cells (the
  // cells it meets are connected through facets, and those near a corner are in the corner's star).
  std::vector<int> testedFor(cellCount, -1), walk;
  for (std::size_t m = 0; m < missing.size(); ++m)
  {
    const auto& tri = surface.triangles[missing[m]];
    walk.clear();
    auto visit = [&](int id) {
      if (testedFor[id] == int(m))
        return;
      testedFor[id] = int(m);
      if (Cuts(cells[id], tri, point))
      {
        cut[id] = 1;
        walk.push_back(id);
      }
    };
    for (int v : tri)
      for (int e = first[v]; e < first[v + 1]; ++e)
        visit(incident[e]);
    for (std::size_t w = 0; w < walk.size(); ++w)
      for (int k = 0; k < 4; ++k)
      {
        const Cell nb = cells[walk[w]]->neighbor(k);
        if (!dt.is_infinite(nb))
          visit(nb->info());
      }
  }

  std::unique_ptr<SurfaceQuery> query;
  int exactTests = 0;
  auto testExactly = [&](int id) {
    if (!query)
      query = std::make_unique<SurfaceQuery>(surface);
    const Cell& c = cells[id];
    Vec3 centre{0.0, 0.0, 0.0};
    for (int k = 0; k < 4; ++k)
      centre = centre + surface.points[c->vertex(k)->info()];
    side[id] = query->Inside(0.25 * centre) ? kInside : kOutside;
    ++exactTests;
  };
  for (int id = 0; id < cellCount; ++id)
    if (cut[id])
      testExactly(id);

  // The flood: uncut cells keep the side of their surface facets, the infinite cells are outside,
  // and a facet that is no surface triangle joins two uncut cells of one side.
  std::vector<int> stack;
  for (int id = 0; id < cellCount; ++id)
    if (!cut[id] && claim[id] != 0)
    {
      side[id] = claim[id];
      stack.push_back(id);
    }
  auto reach = [&](int id, signed char s) {
    if (!cut[id] && side[id] == 0)
    {
      side[id] = s;
      stack.push_back(id);
    }
  };
  for (Cell c : dt.all_cell_handles())
    if (dt.is_infinite(c))
      for (int k = 0; k < 4; ++k)
      {
        const Cell nb = c->neighbor(k);
        if (!dt.is_infinite(nb) && !(surfaceFacet[nb->info()] >> nb->index(c) & 1))
          reach(nb->info(), kOutside);
      }
  auto flood = [&] {
    while (!stack.empty())
    {
      const int id = stack.back();
      stack.pop_back();
      for (int k = 0; k < 4; ++k)
        if (!(surfaceFacet[id] >> k & 1))
        {
          const Cell nb = cells[id]->neighbor(k);
          if (!dt.is_infinite(nb))
            reach(nb->info(), side[id]);
        }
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

  // Every facet between uncut cells must agree with the surface; if one does not, a cut was missed
  // (it never has been): then every cell is tested on its own.
  bool consistent = true;
  for (int id = 0; id < cellCount && consistent; ++id)
    if (!cut[id])
      for (int k = 0; k < 4; ++k)
      {
        const Cell nb = cells[id]->neighbor(k);
        const signed char across = dt.is_infinite(nb) ? kOutside : cut[nb->info()] ? 0 : side[nb->info()];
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
      const Cell& c = cells[id];
      mesh.tets.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
    }
  mesh.neighbors.resize(mesh.tets.size());
  for (int id = 0; id < cellCount; ++id)
    if (kept[id] >= 0)
      for (int k = 0; k < 4; ++k)
      {
        const Cell nb = cells[id]->neighbor(k);
        mesh.neighbors[kept[id]][k] = dt.is_infinite(nb) ? -1 : kept[nb->info()];
      }
  if (mesh.tets.empty())
    throw Error(file + ": no Delaunay cell lies inside the LV surface");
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
