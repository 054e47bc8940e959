// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TreeUtils.h"

namespace medialabc {

std::vector<int> Members(const Tree& tree)
{
  std::vector<int> nodes;
  for (int n = 0; n < int(tree.parent.size()); ++n)
    if (tree.Contains(n))
      nodes.push_back(n);
  return nodes;
}

Children BuildChildren(const Tree& tree)
{
  const int n = int(tree.parent.size());
  Children c;
  c.offset.assign(n + 1, 0);
  for (int p : tree.parent)
    if (p >= 0)
      ++c.offset[p + 1];
  for (int i = 0; i < n; ++i)
    c.offset[i + 1] += c.offset[i];
  c.child.resize(c.offset[n]);
  std::vector<int> fill(c.offset.begin(), c.offset.end() - 1);
  for (int i = 0; i < n; ++i)
    if (tree.parent[i] >= 0)
      c.child[fill[tree.parent[i]]++] = i;
  return c;
}

std::vector<int> TopDownOrder(const Tree& tree, const Children& children)
{
  std::vector<int> order;
  for (int i = 0; i < int(tree.parent.size()); ++i)
    if (tree.parent[i] == Tree::kRoot)
      order.push_back(i);
  for (std::size_t k = 0; k < order.size(); ++k)
    for (const int* c = children.begin(order[k]); c != children.end(order[k]); ++c)
      order.push_back(*c);
  return order;
}

std::vector<double> Depths(const Tree& tree, const std::vector<double>& linkLength)
{
  std::vector<double> depth(tree.parent.size(), 0.0);
  for (int n : TopDownOrder(tree, BuildChildren(tree)))
    if (tree.parent[n] >= 0)
      depth[n] = depth[tree.parent[n]] + linkLength[n];
  return depth;
}

int Degree(const Tree& tree, const Children& children, int n)
{
  return (tree.parent[n] >= 0 ? 1 : 0) + children.Count(n);
}

} // namespace medialabc
