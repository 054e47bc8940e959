// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `straighten` (paper §4.3): remove bumpy degree-2 nodes whose nodal angle exceeds theta_max.
#pragma once

#include "Types.h"

namespace medialabc {

/// Nodal angle (degrees, in [0, 180]) at every degree-2 node: the turn between parent->node and
/// node->child. Returns node ids and angles in the same order.
struct NodalAngles
{
  std::vector<int> node;
  std::vector<double> degrees;
};
NodalAngles ComputeNodalAngles(const Tree& tree, const std::vector<Vec3>& position);

/// Top-down over each chain: a degree-2 node is removed when its angle, measured from the last kept
/// node above it, exceeds thetaMaxDeg; its child then hangs from that kept node. Junctions, roots
/// and leaves are never removed. O(|N|).
Tree Straighten(const Tree& tree, const std::vector<Vec3>& position, double thetaMaxDeg);

} // namespace medialabc
