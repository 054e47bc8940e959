// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once

#include "IO/Frame.h"
#include "Types.h"

#include <optional>
#include <string>

namespace medialabc::io {

/// VTK XML PolyData through VTK's reader, after the checks of ReadXmlFile. When `tag` is given and the
/// file has a `SPACE` field-data string, `tag` receives the frame it names; otherwise `tag` is left as it is.
/// Expects the checks of ReadSurfaceMesh done (`path` an existing, non-empty regular file); throws
/// Error with one line naming `path` and the problem.
SurfaceMesh ReadVtp(const std::string& path, std::optional<Frame>* tag);

} // namespace medialabc::io
