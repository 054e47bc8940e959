// SPDX-License-Identifier: AGPL-3.0-or-later
// Mesh files <-> core meshes. VTP through VTK's reader (after a size check); STL, OBJ, OFF, PLY and legacy
// VTK read here, because VTK's readers for those crash, hang or allocate without bound on malformed files.
#pragma once

#include "Types.h"

#include <string>

class vtkPolyData;

namespace medialabc {

/// Reads a triangle surface in mm. Throws Error with one line naming the file and the problem
/// (missing, a directory, empty, not a mesh, truncated binary STL, non-finite coordinates, ...).
SurfaceMesh ReadSurfaceMesh(const std::string& path);

/// Throws Error naming `path` if a VTK XML file's header claims more points, cells or values than the
/// file can hold (VTK's XML readers allocate them before reading any data).
void RequireXmlCountsFit(const std::string& path);

/// Triangles and points of a vtkPolyData (polygons are triangulated; lines and vertices ignored).
SurfaceMesh FromPolyData(vtkPolyData* polyData, const std::string& name);

} // namespace medialabc
