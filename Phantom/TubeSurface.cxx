// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TubeSurface.h"

#include "ImplicitSurface.h"
#include "PhantomGeometry.h"

#include <algorithm>
#include <cmath>

namespace medialabc::phantom {

namespace {

// Polynomial smooth minimum (width k mm): blends two distance fields into a filleted union.
float SmoothMin(float a, float b, float k) {
  const float h = std::max(k - std::fabs(a - b), 0.0f) / k;
  return std::min(a, b) - h * h * k * 0.25f;
}

// Distance (mm) from p to the cone-capsule from a (radius ra) to b (radius rb), negative inside.
double CapsuleDistance(const Point& p, const Point& a, const Point& b, double ra, double rb) {
  const Point ab = Sub(b, a);
  const double len2 = Dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(Dot(Sub(p, a), ab) / len2, 0.0, 1.0) : 0.0;
  return Dist(p, Add(a, Scale(ab, t))) - (ra + t * (rb - ra));
}

// Smooth-unions one tube (hard union of its capsules) into the field `g`, touching only its narrow band.
void RasteriseTube(const Branch& tube, const GridGeometry& geo, float* g) {
  const double band = kBlendK + 3.0 * geo.h;
  Point lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (std::size_t i = 0; i < tube.points.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], tube.points[i][k] - tube.radii[i] - band);
      hi[k] = std::max(hi[k], tube.points[i][k] + tube.radii[i] + band);
    }
  const VoxelBox tb = BoxAround(lo, hi, geo);
  const int nx = tb.hi[0] - tb.lo[0] + 1, ny = tb.hi[1] - tb.lo[1] + 1, nz = tb.hi[2] - tb.lo[2] + 1;
  std::vector<float> local(static_cast<std::size_t>(nx) * ny * nz, static_cast<float>(kFar));
  for (std::size_t i = 0; i + 1 < tube.points.size(); ++i) {
    const Point &a = tube.points[i], &b = tube.points[i + 1];
    const double reach = std::max(tube.radii[i], tube.radii[i + 1]) + band;
    VoxelBox sb = BoxAround({std::min(a[0], b[0]) - reach, std::min(a[1], b[1]) - reach, std::min(a[2], b[2]) - reach},
                            {std::max(a[0], b[0]) + reach, std::max(a[1], b[1]) + reach, std::max(a[2], b[2]) + reach},
                            geo);
    for (int k = 0; k < 3; ++k) sb.lo[k] = std::max(sb.lo[k], tb.lo[k]), sb.hi[k] = std::min(sb.hi[k], tb.hi[k]);
    for (int z = sb.lo[2]; z <= sb.hi[2]; ++z)
      for (int y = sb.lo[1]; y <= sb.hi[1]; ++y)
        for (int x = sb.lo[0]; x <= sb.hi[0]; ++x) {
          const Point p{geo.origin[0] + x * geo.h, geo.origin[1] + y * geo.h, geo.origin[2] + z * geo.h};
          float& v = local[(static_cast<std::size_t>(z - tb.lo[2]) * ny + (y - tb.lo[1])) * nx + (x - tb.lo[0])];
          v = std::min(v, static_cast<float>(CapsuleDistance(p, a, b, tube.radii[i], tube.radii[i + 1])));
        }
  }
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const float v = local[(static_cast<std::size_t>(z) * ny + y) * nx + x];
        if (v >= kFar) continue;
        float& out = g[(static_cast<std::size_t>(z + tb.lo[2]) * geo.dims[1] + (y + tb.lo[1])) * geo.dims[0] + (x + tb.lo[0])];
        out = SmoothMin(out, v, static_cast<float>(kBlendK));
      }
}

} // namespace

// Narrow-band distance field of the smooth union of the tubes on a grid of their bounds + 3 mm;
// voxel 0.15 mm unless that exceeds 60 M voxels (memory < 1 GB).
vtkSmartPointer<vtkImageData> TubeField(const std::vector<const Branch*>& tubes, double* voxel) {
  Point lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const Branch* b : tubes)
    for (std::size_t i = 0; i < b->points.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], b->points[i][k] - b->radii[i] - 3.0);
        hi[k] = std::max(hi[k], b->points[i][k] + b->radii[i] + 3.0);
      }
  const Point ext = Sub(hi, lo);
  GridGeometry geo{lo, std::max(0.15, std::cbrt(ext[0] * ext[1] * ext[2] / 6.0e7)), {}};
  for (int k = 0; k < 3; ++k) geo.dims[k] = static_cast<int>(std::ceil(ext[k] / geo.h)) + 1;
  float* g = nullptr;
  vtkSmartPointer<vtkImageData> image = MakeImage(geo, &g);
  for (const Branch* b : tubes) RasteriseTube(*b, geo, g);
  *voxel = geo.h;
  return image;
}

} // namespace medialabc::phantom
