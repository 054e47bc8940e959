// SPDX-License-Identifier: AGPL-3.0-or-later
// Regular grids of distance values and their zero level set as a closed triangle mesh (flying edges,
// largest component, windowed-sinc smoothing, quadric decimation). Internal to MedialABCPhantom.
#ifndef MEDIALABC_PHANTOM_IMPLICIT_SURFACE_H
#define MEDIALABC_PHANTOM_IMPLICIT_SURFACE_H

#include "PhantomMesh.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>

namespace medialabc::phantom {

// Regular grid: voxel (i, j, k) sits at origin + h * (i, j, k) mm.
struct GridGeometry {
  Point origin;
  double h; // voxel size (mm)
  std::array<int, 3> dims;
};

// Inclusive voxel index range covering [lo, hi] (mm), clamped to the grid.
struct VoxelBox {
  std::array<int, 3> lo, hi;
};

VoxelBox BoxAround(const Point& lo, const Point& hi, const GridGeometry& g);

// Image of the given geometry with a float scalar array initialised to kFar.
vtkSmartPointer<vtkImageData> MakeImage(const GridGeometry& geo, float** values);

// Zero level set of the field as a closed, positively oriented triangle mesh of about `targetFaces`
// faces: marching cubes, largest component, light windowed-sinc smoothing, quadric decimation.
Mesh IsoSurface(vtkImageData* field, int targetFaces);

} // namespace medialabc::phantom

#endif
