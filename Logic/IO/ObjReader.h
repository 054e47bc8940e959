// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once

#include "Types.h"

#include <string>

namespace medialabc::io {

/// OBJ: "v x y z" vertices and "f" polygons (fan-triangulated); texture coordinates, normals,
/// groups and materials are ignored. Read here so that every index is checked.
/// Expects the checks of ReadSurfaceMesh done (`path` an existing, non-empty regular file); throws
/// Error with one line naming `path` and the problem.
SurfaceMesh ReadObj(const std::string& path);

} // namespace medialabc::io
