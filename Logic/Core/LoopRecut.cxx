// SPDX-License-Identifier: AGPL-3.0-or-later
#include "LoopRecut.h"

#include "CycleCuts.h"
#include "NodeLocator.h"
#include "TreeUtils.h"

#include <limits>
#include <unordered_map>

namespace medialabc {

namespace {
constexpr double kCrotchWalls = 3.0; // the crotch: within this many of the branch point's wall distances
} // namespace

Tree RecutLoops(const Tree& tree, const std::vector<Vec3>& position, const std::function<double(int)>& wall,
                const SurfaceQuery& surface, std::vector<Vec3>* cuts)
{
  Tree out = tree;
  // One pass over the leaves as they were: a re-cut changes only the links of its loop's chain, and the
  // nodes whose leafhood it changes (the leaf, the node it ends against, the two ends of the new cut) are
  // not visited again.
  const Children children = BuildChildren(out);
  const std::vector<int> nodes = Members(out);
  const NodeLocator locator(position, nodes);
  std::vector<char> done(tree.parent.size(), 0);
  for (int leaf : nodes)
  {
    if (done[leaf] || out.parent[leaf] < 0 || children.Count(leaf) != 0)
      continue;
    done[leaf] = 1;
    const int against = CutPartner(out, position, locator, leaf, wall);
    if (against < 0 || surface.Crosses(position[leaf], position[against]))
      continue;
    // The loop: the leaf's path up and the other node's path up to where they meet.
    std::vector<int> up;
    std::unordered_map<int, std::size_t> depth;
    for (int v = leaf; v >= 0; v = out.parent[v])
      depth[v] = up.size(), up.push_back(v);
    std::vector<int> down;
    int common = against;
    for (; common >= 0 && !depth.count(common); common = out.parent[common])
      down.push_back(common);
    if (common < 0)
      continue; // another root's tree
    // Its narrowest node, but those near the common ancestor: the loop leaves that branch point by two of
    // its daughters, whose first nodes stand in the crotch, near the wall.
    const double crotch = kCrotchWalls * wall(common);
    double least = std::numeric_limits<double>::infinity();
    const std::vector<int>* chain = nullptr;
    std::size_t at = 0;
    for (const std::vector<int>* path : {&up, &down})
      for (std::size_t i = 0; i < (path == &up ? depth[common] : down.size()); ++i)
        if (const double w = wall((*path)[i]);
            w < least && Distance(position[(*path)[i]], position[common]) > crotch)
          least = w, chain = path, at = i;
    if (!chain || at == 0)
      continue; // the loop is open at its narrowest already
    // Open it there: the chain from the loop's end to the narrowest node turns round and hangs from the
    // node at the other end.
    const std::vector<int>& c = *chain;
    const int formerParent = out.parent[c[at]];
    out.parent[c[0]] = chain == &up ? against : leaf;
    for (std::size_t i = 1; i <= at; ++i)
      out.parent[c[i]] = c[i - 1];
    done[against] = done[formerParent] = done[c[at]] = 1; // the new cut's ends may be leaves now: they stay
    if (cuts)
      cuts->push_back(position[c[at]]);
  }
  return out;
}

} // namespace medialabc
