// SPDX-License-Identifier: AGPL-3.0-or-later
#include "LVSegmentation.h"

#include "Tetrahedralization.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <limits>
#include <unordered_set>

namespace medialabc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>; // >= 0: LV vertex id, < 0: -1 - node
using Tds = CGAL::Triangulation_data_structure_3<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

} // namespace

std::vector<std::pair<int, int>> InitialLVAssociation(const TetMesh& lv, const std::vector<int>& lvSurfaceVertices,
                                                      const std::vector<Vec3>& nodes)
{
  std::vector<std::pair<Kernel::Point_3, int>> points;
  points.reserve(lvSurfaceVertices.size() + nodes.size());
  for (int v : lvSurfaceVertices)
    points.emplace_back(Kernel::Point_3(lv.points[v][0], lv.points[v][1], lv.points[v][2]), v);
  for (std::size_t k = 0; k < nodes.size(); ++k)
    points.emplace_back(Kernel::Point_3(nodes[k][0], nodes[k][1], nodes[k][2]), -1 - int(k));
  const Delaunay dt(points.begin(), points.end());

  // Tets incident to each LV vertex.
  std::vector<std::vector<int>> incident(lv.points.size());
  for (std::size_t t = 0; t < lv.tets.size(); ++t)
    for (int v : lv.tets[t])
      incident[v].push_back(int(t));

  std::vector<std::pair<int, int>> seeds;
  std::vector<Delaunay::Vertex_handle> ring, nextRing, adjacent;
  for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v)
  {
    if (v->info() >= 0)
      continue;
    const int node = -1 - v->info();
    const Vec3& p = nodes[node];
    std::unordered_set<Delaunay::Vertex_handle> seen{v};
    ring.assign(1, v);
    int closest = -1;
    double closestDistance = std::numeric_limits<double>::infinity();
    for (int depth = 0, extra = -1; depth < 64 && !ring.empty() && extra != 0; ++depth)
    {
      nextRing.clear();
      for (const auto& u : ring)
      {
        adjacent.clear();
        dt.finite_adjacent_vertices(u, std::back_inserter(adjacent));
        for (const auto& w : adjacent)
          if (seen.insert(w).second)
          {
            nextRing.push_back(w);
            if (w->info() >= 0)
            {
              const double d = Distance(p, lv.points[w->info()]);
              if (d < closestDistance)
                closestDistance = d, closest = w->info();
            }
          }
      }
      ring.swap(nextRing);
      if (closest >= 0)
        extra = extra < 0 ? 1 : extra - 1; // one more ring after the first LV vertex
    }
    if (closest < 0)
      continue;
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int t : incident[closest])
    {
      const double d = Distance(p, TetCentroid(lv, t));
      if (d < bestDistance)
        bestDistance = d, best = t;
    }
    if (best >= 0)
      seeds.push_back({best, node});
  }
  return seeds;
}

} // namespace medialabc
