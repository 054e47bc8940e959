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

int FindRootNode(const AdjacencyGraph& graph, const SurfaceQuery& surface, const Vec3& picked,
                 const std::string& file, double maxDistance, double tolerance)
{
  const double wall = surface.Inside(picked) ? 0.0 : surface.WallDistance(picked);
  if (wall > maxDistance)
  {
    std::ostringstream msg;
    msg.precision(3);
    msg << file << ": root point (" << picked[0] << ", " << picked[1] << ", " << picked[2] << ") is " << wall
        << " mm from the artery (more than " << maxDistance << " mm)";
    throw Error(msg.str());
  }
  // Vessel radii stay well below 10 mm; wall distances are cheap, inside tests are not.
  const double reach = wall + 10.0;
  int best = -1;
  double bestRadius = -1.0;
  std::vector<std::pair<double, int>> near;
  for (int i = 0; i < graph.NodeCount(); ++i)
  {
    const double d = Distance(graph.position[i], picked);
    if (d > reach)
      continue;
    near.push_back({d, i});
    const double radius = surface.WallDistance(graph.position[i]);
    if (d <= radius + tolerance && radius > bestRadius && surface.Inside(graph.position[i]))
    {
      bestRadius = radius;
      best = i;
    }
  }
  std::sort(near.begin(), near.end());
  int nearest = -1;
  for (const auto& [d, i] : near)
    if (surface.Inside(graph.position[i]))
    {
      nearest = i;
      break;
    }
  if (best >= 0)
    return best;
  if (nearest >= 0)
    return nearest;
  throw Error(file + ": no tetrahedron of the artery lies near the root point");
}

} // namespace medialabc
