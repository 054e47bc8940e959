// SPDX-License-Identifier: AGPL-3.0-or-later
#include "OutrageousRemoval.h"

#include "TetWalk.h"
#include "TreeUtils.h"

namespace medialabc {

Tree RemoveOutrageous(const Tree& tree, const std::vector<Vec3>& position, const SurfaceQuery& surface,
                      const TetMesh& tets)
{
  Tree out = tree;
  std::vector<int> anchor(tree.parent.size(), -1); // nearest kept ancestor-or-self
  std::vector<int> holder(tree.parent.size(), WalkResult::kFailed); // the tet holding a kept node; negative: not known
  for (int n : TopDownOrder(tree, BuildChildren(tree)))
  {
    const int p = tree.parent[n];
    if (p < 0)
    {
      anchor[n] = n;
      holder[n] = LocateTet(tets, n, position[n]);
      continue;
    }
    const int a = anchor[p];
    // The walk from the anchor ends in a tet exactly when the link stays inside the artery.
    int in = holder[a] >= 0 ? WalkSegment(tets, holder[a], position[a], position[n]) : WalkResult::kFailed;
    bool kept = in >= 0;
    if (in == WalkResult::kFailed && surface.Inside(position[n]) && !surface.Crosses(position[a], position[n]))
    {
      kept = true;
      in = LocateTet(tets, n, position[n]);
    }
    if (kept)
    {
      out.parent[n] = a;
      anchor[n] = n;
      holder[n] = in;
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
