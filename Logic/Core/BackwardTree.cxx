// SPDX-License-Identifier: AGPL-3.0-or-later
#include "BackwardTree.h"

#include "TreeUtils.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace medialabc {

std::vector<int> ForwardLeafQueue(const ForwardTree& forward)
{
  const Children children = BuildChildren(forward.tree);
  std::vector<int> leaves;
  for (int i = 0; i < int(forward.tree.parent.size()); ++i)
    if (forward.tree.parent[i] >= 0 && children.Count(i) == 0)
      leaves.push_back(i);
  std::sort(leaves.begin(), leaves.end(), [&](int a, int b) {
    return forward.dist[a] != forward.dist[b] ? forward.dist[a] > forward.dist[b] : a < b;
  });
  return leaves;
}

Tree BackwardDijkstra(const AdjacencyGraph& graph, const ForwardTree& forward)
{
  const int n = graph.NodeCount();
  Tree tree;
  tree.parent.assign(n, Tree::kAbsent);
  for (int i = 0; i < n; ++i)
    if (forward.tree.parent[i] == Tree::kRoot)
      tree.parent[i] = Tree::kRoot;

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, inf);
  std::vector<int> previous(n, -1);
  std::vector<char> settled(n, 0);
  std::vector<int> touched;
  using Item = std::pair<double, int>;
  std::vector<Item> heap; // a binary min-heap whose capacity every search reuses
  const auto push = [&heap](double d, int v) {
    heap.push_back({d, v});
    std::push_heap(heap.begin(), heap.end(), std::greater<Item>());
  };
  for (int leaf : ForwardLeafQueue(forward))
  {
    if (tree.Contains(leaf))
      continue; // already an interior node of an earlier backward path: |pi^BWD| = 0
    dist[leaf] = 0.0;
    touched.push_back(leaf);
    push(0.0, leaf);
    int reached = -1;
    while (!heap.empty())
    {
      std::pop_heap(heap.begin(), heap.end(), std::greater<Item>());
      const auto [d, u] = heap.back();
      heap.pop_back();
      if (settled[u])
        continue;
      settled[u] = 1;
      if (tree.Contains(u))
      {
        reached = u;
        break;
      }
      for (int k = graph.offset[u]; k < graph.offset[u + 1]; ++k)
      {
        const int v = graph.target[k];
        const double nd = d + graph.weight[k];
        if (nd < dist[v])
        {
          if (dist[v] == inf)
            touched.push_back(v);
          dist[v] = nd;
          previous[v] = u;
          push(nd, v);
        }
      }
    }
    // Concatenate: walk from the tree node back to the leaf, each node hanging from the one nearer the tree.
    if (reached >= 0)
      for (int v = reached, child = previous[reached]; child >= 0; v = child, child = previous[child])
        tree.parent[child] = v;
    for (int v : touched)
    {
      dist[v] = inf;
      previous[v] = -1;
      settled[v] = 0;
    }
    touched.clear();
    heap.clear();
  }
  return tree;
}

} // namespace medialabc
