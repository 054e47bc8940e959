// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SpurPruning.h"

#include "TreeUtils.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace medialabc {

Tree PruneSpurs(const Tree& tree, const std::vector<Vec3>& position, const SurfaceQuery& surface, double factor,
                std::vector<double>* wallCache)
{
  std::vector<double> local;
  std::vector<double>& wall = wallCache ? *wallCache : local;
  wall.resize(position.size(), std::numeric_limits<double>::quiet_NaN());
  auto wallDistance = [&](int v) {
    if (std::isnan(wall[v]))
      wall[v] = surface.WallDistance(position[v]);
    return wall[v];
  };
  Tree out = tree;
  for (bool changed = true; changed;)
  {
    changed = false;
    const Children children = BuildChildren(out);
    // (by its length 1, by the groove rule 0; extent; first node below the junction)
    std::vector<std::tuple<int, double, int>> spurs;
    struct End
    {
      int leaf, junction, below;
      double extent;
    };
    std::vector<End> ends; // the terminal branches that are no spur by their length
    for (std::size_t leaf = 0; leaf < out.parent.size(); ++leaf)
    {
      if (out.parent[leaf] < 0 || children.Count(int(leaf)) != 0)
        continue;
      int below = int(leaf), j = out.parent[leaf];
      while (out.parent[j] >= 0 && children.Count(j) == 1)
      {
        below = j;
        j = out.parent[j];
      }
      if (children.Count(j) < 2)
        continue;
      // The vessel's size here is the largest ball along the branch (a junction can sit off the
      // axis of a wide vessel such as the aortic root, where its own ball is small).
      const double extent = Distance(position[leaf], position[j]);
      double size = wallDistance(j);
      int k = 0;
      for (int v = int(leaf); v != j && extent >= factor * size; v = out.parent[v], ++k)
        if (k % 4 == 0)
          size = std::max(size, wallDistance(v));
      if (extent < factor * size)
        spurs.push_back({1, extent, below});
      else
        ends.push_back({int(leaf), j, below, extent});
    }
    // An end whose leaf lies inside the ball of an axis node near its junction (along the tree, within
    // twice its extent) ends inside that vessel's lumen: it is the groove of a side branch still merged
    // with its parent, followed backwards, not a vessel's end. (A leaf that ends against a part of the
    // axis far along the tree is where a loop was cut open: that stays.)
    std::vector<char> skip(out.parent.size(), 0); // the end's own chain, and what the search has reached
    for (const End& e : ends)
    {
      const int leaf = e.leaf, j = e.junction;
      const double extent = e.extent;
      for (int v = leaf; v != j; v = out.parent[v])
        skip[v] = 1;
      const double near = 3.0 * wallDistance(j); // no ball near the junction is wider: nodes farther are not measured
      bool inside = false;
      std::vector<std::pair<int, double>> stack{{j, 0.0}}; // (node, arc from j)
      std::vector<int> seen{j};
      skip[j] = 1;
      while (!stack.empty() && !inside)
      {
        const int v = stack.back().first;
        const double arc = stack.back().second;
        stack.pop_back();
        if (const double d = Distance(position[leaf], position[v]); v != j && d < near && d < wallDistance(v))
          inside = true;
        auto visit = [&](int u) {
          if (u >= 0 && !skip[u])
            if (const double a = arc + Distance(position[u], position[v]); a <= 2.0 * extent)
              skip[u] = 1, seen.push_back(u), stack.push_back({u, a});
        };
        visit(out.parent[v]);
        for (const int* c = children.begin(v); c != children.end(v); ++c)
          visit(*c);
      }
      for (int v = leaf; v != j; v = out.parent[v])
        skip[v] = 0;
      for (int v : seen)
        skip[v] = 0;
      if (inside)
        spurs.push_back({0, extent, e.below});
    }
    std::sort(spurs.begin(), spurs.end());
    // Drop the grooves first, then the shortest spurs: two spurs of one junction must not both go when
    // the junction has nothing else (that would turn a real end into nothing), and of a groove and a
    // short end there, the short end is the vessel's (a tube's end cap beside the groove that runs back
    // up the tube from it).
    for (const auto& [kind, extent, b] : spurs)
    {
      const int j = out.parent[b];
      int siblings = 0;
      for (const int* c = children.begin(j); c != children.end(j); ++c)
        siblings += out.Contains(*c);
      if (siblings < 2)
        continue;
      std::vector<int> path;
      for (int v = b; v >= 0;)
      {
        path.push_back(v);
        int next = -1;
        for (const int* c = children.begin(v); c != children.end(v); ++c)
          next = *c;
        v = next;
      }
      for (int v : path)
        out.parent[v] = Tree::kAbsent;
      changed = true;
    }
  }
  return out;
}

} // namespace medialabc
