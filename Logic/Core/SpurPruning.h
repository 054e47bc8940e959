// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `prune` (an addition to the paper, switchable): remove spurs that survive shaving.
// A spur is a terminal branch that never leaves the bulge around its junction: shaving keeps it
// when many hairs hang from it (its delta_i adds up their lengths), yet it is no vessel.
#pragma once

#include "SurfaceQuery.h"
#include "Types.h"

namespace medialabc {

/// A terminal branch whose leaf lies closer to its junction than this many times the largest ball along
/// it is a spur. 5, not 3: at acute take-offs (16-19°) the merged lumen leaves wall-bound spurs 4-4.5
/// balls long (varied phantom seeds 11 and 18, and one in the aortic root of the real `narco119`);
/// every true branch of the phantoms is 15 balls long or more.
constexpr double kSpurFactor = 5.0;

/// Removes, repeatedly until none is left, every terminal branch (junction or root -> leaf) whose
/// leaf lies closer to the junction than `factor` x the largest wall distance along the branch
/// (sampled every 4th node), and every terminal branch whose leaf lies inside the ball (wall distance)
/// of an axis node near its junction — within twice the branch's extent along the tree and 3 wall
/// distances of the junction: the groove of a side branch still merged with its parent, reached from
/// downstream (a leaf that ends against the axis far along the tree, a loop's cut, stays). A branch whose
/// removal would leave its root with nothing is kept; grooves go before short ends, the shortest first.
/// O(|N|) per round, few rounds. `wallCache`, when given, holds per node the wall distance at
/// `position` (NaN: not measured yet); it stays valid while the positions do, so threshold changes
/// reuse it.
Tree PruneSpurs(const Tree& tree, const std::vector<Vec3>& position, const SurfaceQuery& surface,
                double factor = kSpurFactor, std::vector<double>* wallCache = nullptr);

} // namespace medialabc
