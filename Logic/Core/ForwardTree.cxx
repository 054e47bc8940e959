// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ForwardTree.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>

namespace medialabc {

ForwardTree ForwardDijkstra(const AdjacencyGraph& graph, const std::vector<int>& roots)
{
  const int n = graph.NodeCount();
  ForwardTree f;
  f.tree.parent.assign(n, Tree::kAbsent);
  f.dist.assign(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (int r : roots)
  {
    f.dist[r] = 0.0;
    f.tree.parent[r] = Tree::kRoot;
    heap.push({0.0, r});
  }
  std::vector<char> done(n, 0);
  while (!heap.empty())
  {
    const auto [d, u] = heap.top();
    heap.pop();
    if (done[u])
      continue;
    done[u] = 1;
    for (int k = graph.offset[u]; k < graph.offset[u + 1]; ++k)
    {
      const int v = graph.target[k];
      const double nd = d + graph.weight[k];
      if (nd < f.dist[v])
      {
        f.dist[v] = nd;
        f.tree.parent[v] = u;
        heap.push({nd, v});
      }
    }
  }
  return f;
}

int FindRootNode(const AdjacencyGraph& graph, const TetMesh& tets, const SurfaceQuery& surface, const Vec3& picked,
                 const std::string& file, double maxDistance, double tolerance)
{
  RequireSaneCoordinates(picked, file + ": root point");
  const double wall = surface.Inside(picked) ? 0.0 : surface.WallDistance(picked);
  if (wall > maxDistance)
  {
    std::ostringstream msg;
    msg.precision(3);
    msg << file << ": root point (" << picked[0] << ", " << picked[1] << ", " << picked[2] << ") is " << wall
        << " mm from the artery (more than " << maxDistance << " mm)";
    throw Error(msg.str());
  }
  // Balls larger than 20 mm are no vessel. Circumradii are cheap; the few candidate balls are then
  // checked to be inscribed (inside, and the wall about as far as the circumsphere says: a sliver's
  // circumcentre can land deep inside another branch with a huge circumradius).
  const double reach = wall + 20.0;
  std::vector<std::pair<double, int>> near, balls;
  for (int i = 0; i < graph.NodeCount(); ++i)
  {
    const double d = Distance(graph.position[i], picked);
    if (d > reach)
      continue;
    near.push_back({d, i});
    const double radius = Distance(graph.position[i], tets.points[tets.tets[i][0]]);
    if (d <= radius + tolerance)
      balls.push_back({-radius, i});
  }
  std::sort(balls.begin(), balls.end());
  for (const auto& [negRadius, i] : balls)
    if (surface.Inside(graph.position[i]) && surface.WallDistance(graph.position[i]) >= -0.75 * negRadius)
      return i;
  std::sort(near.begin(), near.end());
  for (const auto& [d, i] : near)
    if (surface.Inside(graph.position[i]))
      return i;
  throw Error(file + ": no tetrahedron of the artery lies near the root point");
}

} // namespace medialabc
