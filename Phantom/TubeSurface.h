// SPDX-License-Identifier: AGPL-3.0-or-later
// The artery surface field: narrow-band distance to the union of cone-capsules along each centerline
// (hard union within a branch, polynomial smooth union between branches). Internal to MedialABCPhantom.
#ifndef MEDIALABC_PHANTOM_TUBE_SURFACE_H
#define MEDIALABC_PHANTOM_TUBE_SURFACE_H

#include "PhantomTruth.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace medialabc::phantom {

// Narrow-band distance field of the smooth union of the tubes on a grid of their bounds + 3 mm;
// voxel 0.15 mm unless that exceeds 60 M voxels (memory < 1 GB).
vtkSmartPointer<vtkImageData> TubeField(const std::vector<const Branch*>& tubes, double* voxel);

} // namespace medialabc::phantom

#endif
