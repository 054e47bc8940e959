// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once

#include "Types.h"

#include <cstdint>
#include <string>

namespace medialabc::io {

/// STL, ASCII when it starts with "solid" and has "facet" soon after (some binary headers also
/// start with "solid"), binary otherwise. Corners are not merged: `check` merges and counts them.
/// `size`: the file's length in bytes.
/// Expects the checks of ReadSurfaceMesh done (`path` an existing, non-empty regular file); throws
/// Error with one line naming `path` and the problem.
SurfaceMesh ReadStl(const std::string& path, std::uintmax_t size);

} // namespace medialabc::io
