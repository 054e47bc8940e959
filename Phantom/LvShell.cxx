// SPDX-License-Identifier: AGPL-3.0-or-later
#include "LvShell.h"

#include "ImplicitSurface.h"
#include "PhantomGeometry.h"

#include <algorithm>
#include <cmath>

namespace medialabc::phantom {

// Signed distance field (mm) of the LV: epicardium minus endocardium, cut at the base plane (0.4 mm voxels).
vtkSmartPointer<vtkImageData> LvField() {
  const double h = 0.4;
  const Point lo{-kOuter[0] - 2.0, -kOuter[1] - 2.0, -kOuter[2] - 2.0};
  GridGeometry geo{lo, h, {}};
  const Point hi{kOuter[0] + 2.0, kOuter[1] + 2.0, kBaseZ + 2.0};
  for (int k = 0; k < 3; ++k) geo.dims[k] = static_cast<int>(std::ceil((hi[k] - lo[k]) / h)) + 1;
  float* g = nullptr;
  vtkSmartPointer<vtkImageData> image = MakeImage(geo, &g);
  std::size_t i = 0;
  for (int z = 0; z < geo.dims[2]; ++z)
    for (int y = 0; y < geo.dims[1]; ++y)
      for (int x = 0; x < geo.dims[0]; ++x, ++i) {
        const Point p{lo[0] + x * h, lo[1] + y * h, lo[2] + z * h};
        g[i] = static_cast<float>(std::max({EllipsoidDistance(p, kOuter), -EllipsoidDistance(p, kInner), p[2] - kBaseZ}));
      }
  return image;
}

} // namespace medialabc::phantom
