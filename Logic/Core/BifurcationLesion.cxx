// SPDX-License-Identifier: AGPL-3.0-or-later
#include "BifurcationLesion.h"

#include "Territories.h"

#include <algorithm>

namespace medialabc {
namespace {

/// The mean radius of the first nodes of the chain starting at `first`: how wide its branch is.
double Width(const TerritoryIndex& index, int first)
{
  const AxisForest& f = index.Forest();
  double sum = f.radius[first];
  int n = 1;
  for (int v = first; n < 6 && index.ChildCount(v) == 1; ++n)
    v = index.Child(v, 0), sum += f.radius[v];
  return sum / double(n);
}

} // namespace

BifurcationLesion ReportBifurcationLesion(const TerritoryIndex& index, int node, double volumeMm3, double reachMm)
{
  BifurcationLesion r;
  r.withSideBranchMm3 = r.withoutSideBranchMm3 = volumeMm3;
  const AxisForest& f = index.Forest();
  if (index.ChildCount(node) >= 2)
    r.downstream = {node, 0.0};
  else
    for (int v = node; index.ChildCount(v) == 1 && index.Depth(v) - index.Depth(node) <= reachMm;)
      if (v = index.Child(v, 0); index.ChildCount(v) >= 2)
      {
        r.downstream = {v, index.Depth(v) - index.Depth(node)};
        break;
      }
  for (int v = f.parent[node]; v >= 0 && index.Depth(node) - index.Depth(v) <= reachMm; v = f.parent[v])
    if (index.ChildCount(v) >= 2)
    {
      r.upstream = {v, index.Depth(node) - index.Depth(v)};
      break;
    }
  auto near = [&](const NearBranchPoint& b) { return b.node >= 0 && b.distanceMm <= std::max(2.0, f.radius[b.node]); };
  const bool down = near(r.downstream), up = near(r.upstream);
  if (!down && !up)
    return r;
  r.lesion = true;
  if (down && (!up || r.downstream.distanceMm <= r.upstream.distanceMm))
  {
    // Upstream of the branch point: the primary answer holds its side branches; without them it does not.
    const int b = r.branchPoint = r.downstream.node;
    int widest = index.Child(b, 0);
    for (int k = 1; k < index.ChildCount(b); ++k)
      if (Width(index, index.Child(b, k)) > Width(index, widest))
        widest = index.Child(b, k);
    for (int k = 0; k < index.ChildCount(b); ++k)
      if (const int c = index.Child(b, k); c != widest)
        r.sideBranchNodes.push_back(c), r.withoutSideBranchMm3 -= index.SubtreeVolume(c);
  }
  else
  {
    // Downstream of the branch point: the side branches are its other children; with them, more is at risk.
    const int b = r.branchPoint = r.upstream.node;
    for (int k = 0; k < index.ChildCount(b); ++k)
      if (const int c = index.Child(b, k); !index.Below(c, node))
        r.sideBranchNodes.push_back(c), r.withSideBranchMm3 += index.SubtreeVolume(c);
  }
  return r;
}

} // namespace medialabc
