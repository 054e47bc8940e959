// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once

#include "Types.h"

#include <string>

namespace medialabc::io {

/// Legacy VTK POLYDATA (ASCII or big-endian binary, classic or 5.x cell layout): POINTS, POLYGONS and
/// TRIANGLE_STRIPS; point and cell data are not read. Read here so that every count and id is checked.
/// Expects the checks of ReadSurfaceMesh done (`path` an existing, non-empty regular file); throws
/// Error with one line naming `path` and the problem.
SurfaceMesh ReadLegacyVtk(const std::string& path);

} // namespace medialabc::io
