// SPDX-License-Identifier: AGPL-3.0-or-later
#include "OutrageousRemoval.h"

#include "TreeUtils.h"

namespace medialabc {

Tree RemoveOutrageous(const Tree& tree, const std::vector<Vec3>& position, const SurfaceQuery& surface)
{
  Tree out = tree;
  std::vector<int> anchor(tree.parent.size(), -1); // nearest kept ancestor-or-self
  for (int n : TopDownOrder(tree, BuildChildren(tree)))
  {
    const int p = tree.parent[n];
    if (p < 0)
    {
      anchor[n] = n;
      continue;
    }
    const int a = anchor[p];
    if (surface.Inside(position[n]) && !surface.Crosses(position[a], position[n]))
    {
      out.parent[n] = a;
      anchor[n] = n;
    }
    else
    {
      out.parent[n] = Tree::kAbsent;
      anchor[n] = a;
    }
  }
  return out;
}

} // namespace medialabc
