// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CycleCuts.h"

#include "NodeLocator.h"
#include "TreeUtils.h"

#include <unordered_set>

namespace medialabc {

int CutPartner(const Tree& axis, const std::vector<Vec3>& position, const NodeLocator& locator, int leaf,
               const std::function<double(int)>& radius)
{
  // The leaf's own branch: its ancestors up to a few radii back.
  const double reach = 2.0 * radius(leaf) + 1.0;
  std::unordered_set<int> own{leaf};
  double walked = 0.0;
  for (int v = leaf; axis.parent[v] >= 0 && walked < 4.0 * reach + 10.0; v = axis.parent[v])
  {
    walked += Distance(position[v], position[axis.parent[v]]);
    own.insert(axis.parent[v]);
  }
  for (int other : locator.NearestK(position[leaf], 64))
    if (!own.count(other) && Distance(position[leaf], position[other]) < radius(leaf) + radius(other) + 1.0)
      return other;
  return -1;
}

std::vector<Vec3> FindCycleCuts(const Tree& axis, const std::vector<Vec3>& position, const std::vector<double>& radius)
{
  const Children children = BuildChildren(axis);
  const std::vector<int> nodes = Members(axis);
  const NodeLocator locator(position, nodes);
  std::vector<Vec3> cuts;
  for (int leaf : nodes)
    if (axis.parent[leaf] >= 0 && children.Count(leaf) == 0 &&
        CutPartner(axis, position, locator, leaf, [&](int v) { return radius[v]; }) >= 0)
      cuts.push_back(position[leaf]);
  return cuts;
}

} // namespace medialabc
