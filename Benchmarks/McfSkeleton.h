// SPDX-License-Identifier: AGPL-3.0-or-later
// CGAL's mean curvature flow skeleton (Tagliasacchi et al. 2012) of one of our surfaces: the
// published alternative to a medial axis, timed next to ours on the same mesh.
#pragma once

#include "Types.h"

#include <cstddef>
#include <memory>
#include <string>

namespace medialabc {

struct McfSkeletonSize
{
  std::size_t vertices = 0;
  std::size_t edges = 0;
};

class McfSkeleton
{
public:
  /// Copies a cleaned (vertex-merged), closed, consistently oriented surface into a
  /// CGAL::Surface_mesh, so that Extract() times the skeletonization alone. Throws Error naming
  /// `file` when a triangle cannot be added (non-manifold input).
  McfSkeleton(const SurfaceMesh& cleaned, const std::string& file);
  ~McfSkeleton();
  McfSkeleton(const McfSkeleton&) = delete;
  McfSkeleton& operator=(const McfSkeleton&) = delete;

  /// CGAL::extract_mean_curvature_flow_skeleton with CGAL's default parameters and Eigen solver.
  McfSkeletonSize Extract() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace medialabc
