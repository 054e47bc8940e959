// SPDX-License-Identifier: AGPL-3.0-or-later
// Part of stage `query`: an obstruction next to a branch point (a bifurcation lesion), where the
// answer depends on whether the lesion also blocks the side branch. Reported beside the primary
// answer, which is the one by position.
#pragma once

#include "Types.h"

#include <vector>

namespace medialabc {

class TerritoryIndex;

/// A branch point (a node with two or more children) on an obstruction's vessel.
struct NearBranchPoint
{
  int node = -1;           // global forest node; -1: none within the search reach
  double distanceMm = 0.0; // along the axis from the obstruction's node
};

struct BifurcationLesion
{
  NearBranchPoint upstream, downstream; // the nearest branch point each way
  /// A branch point lies within max(2 mm, the vessel's radius at it) along the axis.
  bool lesion = false;
  int branchPoint = -1;              // the nearer such branch point
  std::vector<int> sideBranchNodes;  // its side branches' first nodes: their subtrees are what differs
  double withSideBranchMm3 = 0.0;    // at risk if the lesion also blocks them
  double withoutSideBranchMm3 = 0.0; // at risk if it does not
};

/// The report for an obstruction at forest node `node`, whose subtree holds `volumeMm3` (the primary
/// answer). Upstream of a branch point that lies below the obstruction's node, the side branches are
/// the children other than the widest one (its first nodes' radii), and "without" takes their
/// subtrees away; downstream of a branch point, the side branches are its children whose subtrees do
/// not hold the node, and "with" adds their subtrees. O(nodes within `reachMm` along the axis).
BifurcationLesion ReportBifurcationLesion(const TerritoryIndex& index, int node, double volumeMm3,
                                          double reachMm = 50.0);

} // namespace medialabc
