// SPDX-License-Identifier: AGPL-3.0-or-later
// Part of stage `prune` (an addition to the paper): where the surface has handles (genus > 0), the loops
// of the medial axis opened again at their narrowest instead of where the backward pass happened to meet.
#pragma once

#include "SurfaceQuery.h"
#include "Types.h"

#include <functional>
#include <vector>

namespace medialabc {

/// The backward pass cuts a loop of vessels where its two fronts meet: a leaf that ends against a part
/// of the axis not on its own branch (`FindCycleCuts`' test: within both wall distances + 1 mm of a node
/// that is not among its ancestors within 4 x (2 wall distances + 1 mm) + 10 mm). That is anywhere on the
/// loop, often mid-vessel (two branches that touch make a handle, and the cut lands on their parent, whose
/// far part then hangs from the touching branch). For each such leaf whose link to that node stays inside
/// the surface and that shares a root with it, the loop (the two paths up to their common ancestor, closed
/// by that link) is opened instead at its narrowest node (the least wall distance on it, leaving out the
/// nodes within 3 of the common ancestor's wall distances of it: its crotch, where its daughters' first
/// nodes lie near the wall): the link from that node towards the common ancestor goes, the link from the leaf
/// to the node it ends against comes, and the chain between turns round. Where the leaf or the node it
/// ends against is the narrowest, the tree stays. One pass over the tree's leaves (a leaf whose loop an
/// earlier one opened ends against its own branch then); O(|N| log |N|) plus the loops' lengths. `wall`
/// gives a node's wall distance. Returns the re-cut tree; `cuts` (when given) receives,
/// per loop re-opened, the position of the node where it was opened.
Tree RecutLoops(const Tree& tree, const std::vector<Vec3>& position, const std::function<double(int)>& wall,
                const SurfaceQuery& surface, std::vector<Vec3>* cuts = nullptr);

} // namespace medialabc
