// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `outrageous` (paper §4.1, Def. 7): drop tree nodes whose circumcentre lies outside the artery,
// found as the paper does by a link that crosses the wall.
#pragma once

#include "SurfaceQuery.h"
#include "Types.h"

namespace medialabc {

/// Removes every non-root node outside the surface or whose link to its (kept) parent crosses the
/// wall (a sliver's circumcentre can land inside another branch); the children of a removed node
/// hang from its nearest kept ancestor, tested again, so the result stays one tree per root and no
/// link leaves the artery. A child inside the artery whose link to that ancestor crosses the wall (past
/// an acute branch's crotch, where every later node of the branch would go the same way) hangs from
/// the nearest kept node within 3 mm whose link to it stays inside, if there is one. `tets` is the CDT of the graph (node n is tet n): each link is walked
/// through it, O(tets crossed); where a walk fails, the AABB tree's inside and segment tests decide.
Tree RemoveOutrageous(const Tree& tree, const std::vector<Vec3>& position, const SurfaceQuery& surface,
                      const TetMesh& tets);

} // namespace medialabc
