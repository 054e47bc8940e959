// SPDX-License-Identifier: AGPL-3.0-or-later
// Mesh files <-> core meshes: the entry that picks a reader by the file's extension. One reader per
// format lives in IO/: VTP through VTK's reader (after a size check); STL, OBJ, OFF, PLY and legacy
// VTK read there by hand, because VTK's readers for those crash, hang or allocate without bound on
// malformed files. This header also brings the shared IO pieces (frames, XML guards, FromPolyData).
#pragma once

#include "IO/Frame.h"
#include "IO/FromPolyData.h"
#include "IO/QuietVtkWarnings.h"
#include "IO/XmlGuard.h"
#include "Types.h"

#include <optional>
#include <string>

namespace medialabc {

/// Reads a triangle surface in mm. Throws Error with one line naming the file and the problem
/// (missing, a directory, empty, not a mesh, truncated binary STL, non-finite coordinates, ...).
/// When `tag` is given it receives the coordinate system the file declares, as 3D Slicer writes it:
/// `SPACE=RAS` or `SPACE=LPS` in the header of an STL, OBJ, PLY or legacy VTK file, the `SPACE`
/// field-data string of a VTP; empty when the file declares none (OFF never does).
SurfaceMesh ReadSurfaceMesh(const std::string& path, std::optional<Frame>* tag = nullptr);

/// The mesh in LPS, the frame the core and every output use: a tagged file by its tag, an untagged one
/// as `untagged` (3D Slicer 5 reads untagged model files as LPS). `frame` receives the frame assumed.
SurfaceMesh ReadSurfaceMeshLPS(const std::string& path, Frame untagged, Frame* frame = nullptr);

} // namespace medialabc
