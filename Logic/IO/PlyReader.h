// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once

#include "Types.h"

#include <string>

namespace medialabc::io {

/// PLY (ASCII or binary of either byte order): vertex x, y, z and face vertex_indices lists; other
/// elements and properties are skipped. Read here so that every count and index is checked.
/// Expects the checks of ReadSurfaceMesh done (`path` an existing, non-empty regular file); throws
/// Error with one line naming `path` and the problem.
SurfaceMesh ReadPly(const std::string& path);

} // namespace medialabc::io
