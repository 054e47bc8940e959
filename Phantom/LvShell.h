// SPDX-License-Identifier: AGPL-3.0-or-later
// The left-ventricle shell: epicardium ellipsoid minus endocardium ellipsoid, cut by the base plane.
// Internal to MedialABCPhantom.
#ifndef MEDIALABC_PHANTOM_LV_SHELL_H
#define MEDIALABC_PHANTOM_LV_SHELL_H

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace medialabc::phantom {

// Signed distance field (mm) of the LV: epicardium minus endocardium, cut at the base plane (0.4 mm voxels).
vtkSmartPointer<vtkImageData> LvField();

} // namespace medialabc::phantom

#endif
