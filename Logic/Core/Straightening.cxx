// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Straightening.h"

#include "TreeUtils.h"

#include <algorithm>

namespace medialabc {
namespace {

double TurnDegrees(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 u = b - a, v = c - b;
  const double nu = Norm(u), nv = Norm(v);
  if (nu == 0.0 || nv == 0.0)
    return 0.0;
  return std::acos(std::clamp(Dot(u, v) / (nu * nv), -1.0, 1.0)) * 180.0 / M_PI;
}

} // namespace

NodalAngles ComputeNodalAngles(const Tree& tree, const std::vector<Vec3>& position)
{
  const Children children = BuildChildren(tree);
  NodalAngles a;
  for (int n : TopDownOrder(tree, children))
    if (tree.parent[n] >= 0 && children.Count(n) == 1)
    {
      a.node.push_back(n);
      a.degrees.push_back(TurnDegrees(position[tree.parent[n]], position[n], position[*children.begin(n)]));
    }
  return a;
}

Tree Straighten(const Tree& tree, const std::vector<Vec3>& position, double thetaMaxDeg)
{
  const Children children = BuildChildren(tree);
  Tree out = tree;
  for (int n : TopDownOrder(tree, children))
  {
    const int p = out.parent[n]; // already redirected past removed nodes above
    if (p < 0 || children.Count(n) != 1)
      continue;
    const int c = *children.begin(n);
    if (TurnDegrees(position[p], position[n], position[c]) > thetaMaxDeg)
    {
      out.parent[c] = p;
      out.parent[n] = Tree::kAbsent;
    }
  }
  return out;
}

} // namespace medialabc
