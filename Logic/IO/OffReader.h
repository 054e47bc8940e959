// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once

#include "Types.h"

#include <string>

namespace medialabc::io {

/// OFF: "OFF", then "V F E", V vertices and F polygons "n i1 .. in" ('#' starts a comment).
/// Read here rather than through a half-edge library so non-manifold input reaches `check` intact.
/// Expects the checks of ReadSurfaceMesh done (`path` an existing, non-empty regular file); throws
/// Error with one line naming `path` and the problem.
SurfaceMesh ReadOff(const std::string& path);

} // namespace medialabc::io
