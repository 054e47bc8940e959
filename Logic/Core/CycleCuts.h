// SPDX-License-Identifier: AGPL-3.0-or-later
// Where the medial axis of a surface with handles (genus > 0) was cut open into a tree.
#pragma once

#include "NodeLocator.h"
#include "Types.h"

#include <functional>

namespace medialabc {

/// A handle closes a loop of vessels; the backward pass reaches around it from one side and stops
/// just short of the other, so a cut shows as a leaf that ends against an unrelated part of the
/// axis (within both radii + 1 mm of a node that is not on the leaf's own branch). Returns those
/// leaves' positions. Meant for genus > 0: on a tree-like surface no leaf ends against the axis.
std::vector<Vec3> FindCycleCuts(const Tree& axis, const std::vector<Vec3>& position, const std::vector<double>& radius);

/// The node leaf `leaf` ends against, as FindCycleCuts tests it (`radius` per node; `locator` over the
/// tree's nodes), or -1 when it ends against none.
int CutPartner(const Tree& axis, const std::vector<Vec3>& position, const NodeLocator& locator, int leaf,
               const std::function<double(int)>& radius);

} // namespace medialabc
