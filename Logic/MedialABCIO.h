// SPDX-License-Identifier: AGPL-3.0-or-later
// Mesh files <-> core meshes. STL, OBJ, PLY, VTK and VTP through VTK's readers; OFF read here.
#pragma once

#include "Types.h"

#include <string>

class vtkPolyData;

namespace medialabc {

/// Reads a triangle surface in mm. Throws Error with one line naming the file and the problem
/// (missing, a directory, empty, not a mesh, truncated binary STL, non-finite coordinates, ...).
SurfaceMesh ReadSurfaceMesh(const std::string& path);

/// Triangles and points of a vtkPolyData (polygons are triangulated; lines and vertices ignored).
SurfaceMesh FromPolyData(vtkPolyData* polyData, const std::string& name);

} // namespace medialabc
