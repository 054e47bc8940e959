// SPDX-License-Identifier: AGPL-3.0-or-later
#include "AxisSegmentation.h"

#include "TreeUtils.h"

#include <algorithm>

namespace medialabc {

AxisSegments SegmentAxis(const Tree& tree, const std::vector<int>& splitNodes)
{
  const Children children = BuildChildren(tree);
  std::vector<char> split(tree.parent.size(), 0);
  for (int s : splitNodes)
    split[s] = 1;

  AxisSegments out;
  out.segmentOfNode.assign(tree.parent.size(), -1);
  struct Start
  {
    int node, firstChild, parentSegment, root;
  };
  std::vector<Start> stack;
  for (int r = int(tree.parent.size()) - 1; r >= 0; --r)
    if (tree.parent[r] == Tree::kRoot)
    {
      out.segmentOfNode[r] = -1;
      for (auto c = children.end(r); c != children.begin(r);)
        stack.push_back({r, *--c, -1, r});
    }
  while (!stack.empty())
  {
    const Start s = stack.back();
    stack.pop_back();
    const int id = out.Count();
    std::vector<int> nodes{s.node};
    int n = s.firstChild;
    nodes.push_back(n);
    while (children.Count(n) == 1 && !split[n])
    {
      n = *children.begin(n);
      nodes.push_back(n);
    }
    for (std::size_t k = 1; k < nodes.size(); ++k)
      out.segmentOfNode[nodes[k]] = id;
    if (out.segmentOfNode[s.node] < 0)
      out.segmentOfNode[s.node] = id; // a root belongs to its first segment
    out.nodes.push_back(std::move(nodes));
    out.parent.push_back(s.parentSegment);
    out.root.push_back(s.root);
    for (auto c = children.end(n); c != children.begin(n);)
      stack.push_back({n, *--c, id, s.root});
  }
  return out;
}

} // namespace medialabc
