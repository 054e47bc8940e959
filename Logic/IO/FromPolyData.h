// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once

#include "Types.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace medialabc {

/// Triangles and points of a vtkPolyData (polygons are triangulated; lines and vertices ignored).
/// Throws Error naming `name` when it has no polygons, a face names a missing vertex, a coordinate
/// is not finite or no triangle is left.
SurfaceMesh FromPolyData(vtkPolyData* polyData, const std::string& name);

/// The other way: the mesh as a vtkPolyData of triangles, its points in double precision (so that the
/// numbers of the file are read back as they were).
vtkSmartPointer<vtkPolyData> PolyDataFromSurface(const SurfaceMesh& mesh);

} // namespace medialabc
