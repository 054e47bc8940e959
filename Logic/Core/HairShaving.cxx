// SPDX-License-Identifier: AGPL-3.0-or-later
#include "HairShaving.h"

#include "TreeUtils.h"

#include <algorithm>
#include <numeric>

namespace medialabc {

double HairContributions::MeanDelta() const
{
  return delta.empty() ? 0.0 : std::accumulate(delta.begin(), delta.end(), 0.0) / double(delta.size());
}

HairContributions ComputeHairContributions(const Tree& tree, const std::vector<double>& linkLength)
{
  const Children children = BuildChildren(tree);
  const std::vector<int> order = TopDownOrder(tree, children);
  const std::vector<double> depth = Depths(tree, linkLength);

  std::vector<int> leavesBelow(tree.parent.size(), 0);
  for (auto it = order.rbegin(); it != order.rend(); ++it)
  {
    const int n = *it;
    if (children.Count(n) == 0 && tree.parent[n] >= 0)
      leavesBelow[n] = 1;
    if (tree.parent[n] >= 0)
      leavesBelow[tree.parent[n]] += leavesBelow[n];
  }

  HairContributions c;
  for (int n : order)
    if (children.Count(n) == 0 && tree.parent[n] >= 0)
      c.leaf.push_back(n);
  std::sort(c.leaf.begin(), c.leaf.end(),
            [&](int a, int b) { return depth[a] != depth[b] ? depth[a] > depth[b] : a < b; });

  double dist = 0.0;
  for (int leaf : c.leaf)
    dist += depth[leaf];
  c.dist.push_back(dist);
  std::vector<char> inTree(tree.parent.size(), 0);
  for (int n : order)
    inTree[n] = tree.parent[n] == Tree::kRoot;
  for (int leaf : c.leaf)
  {
    double delta = 0.0;
    for (int v = leaf; !inTree[v]; v = tree.parent[v])
    {
      delta += linkLength[v] * leavesBelow[v];
      inTree[v] = 1;
    }
    dist -= delta;
    c.delta.push_back(delta);
    c.dist.push_back(dist);
  }
  return c;
}

Tree ShaveHairs(const Tree& tree, const HairContributions& contributions, double deltaMin)
{
  Tree out;
  out.parent.assign(tree.parent.size(), Tree::kAbsent);
  for (std::size_t n = 0; n < tree.parent.size(); ++n)
    if (tree.parent[n] == Tree::kRoot)
      out.parent[n] = Tree::kRoot;
  auto keep = [&](int leaf) {
    for (int v = leaf; !out.Contains(v); v = tree.parent[v])
      out.parent[v] = tree.parent[v];
  };
  for (std::size_t i = 0; i < contributions.leaf.size(); ++i)
    if (contributions.delta[i] >= deltaMin)
      keep(contributions.leaf[i]);
  // 0: a root without children, 1: every child shaved, 2: keeps one
  std::vector<char> rootState(tree.parent.size(), 0);
  bool bare = false;
  for (std::size_t n = 0; n < tree.parent.size(); ++n)
    if (const int p = tree.parent[n]; p >= 0 && tree.parent[p] == Tree::kRoot)
      rootState[p] = std::max<char>(rootState[p], out.parent[n] == p ? 2 : 1);
  for (char state : rootState)
    bare = bare || state == 1;
  for (std::size_t k = 0; bare && k < contributions.leaf.size(); ++k) // deepest first
  {
    int root = contributions.leaf[k];
    while (tree.parent[root] >= 0)
      root = tree.parent[root];
    if (rootState[root] == 1)
      keep(contributions.leaf[k]), rootState[root] = 2;
  }
  return out;
}

} // namespace medialabc
