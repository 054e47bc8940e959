// SPDX-License-Identifier: AGPL-3.0-or-later
// What the hand-written mesh readers share: reading a file's bytes, adding checked faces, the final check.
#pragma once

#include "Types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace medialabc::io {

/// The first `bytes` bytes of `path` (fewer if the file is shorter).
std::string ReadPrefix(const std::string& path, std::uintmax_t bytes);

/// `mesh` if its coordinates are finite and it has triangles; throws Error naming `path` otherwise.
SurfaceMesh Checked(SurfaceMesh mesh, const std::string& path);

/// Adds a polygon of `ids` (fan-triangulated) after checking that there are at least 3 and that each
/// is an integer naming an existing vertex of `out`; throws Error naming `path` otherwise.
void AddPolygon(const std::vector<double>& ids, SurfaceMesh& out, const std::string& path);

/// Adds the triangles of a triangle strip of `ids` (every other one flipped) after checking the ids.
void AddStrip(const std::vector<double>& ids, SurfaceMesh& out, const std::string& path);

} // namespace medialabc::io
