// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `outrageous` (paper §4.1, Def. 7): drop tree nodes whose circumcentre lies outside the artery.
#pragma once

#include "SurfaceQuery.h"
#include "Types.h"

namespace medialabc {

/// Removes every non-root node outside the surface; the children of a removed node hang from its
/// nearest inside ancestor, so the result stays one tree per root. O(|N|) inside tests.
Tree RemoveOutrageous(const Tree& tree, const std::vector<Vec3>& position, const SurfaceQuery& surface);

} // namespace medialabc
