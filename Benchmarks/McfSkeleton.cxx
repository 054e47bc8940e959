// SPDX-License-Identifier: AGPL-3.0-or-later
#include "McfSkeleton.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

namespace medialabc {

using Kernel = CGAL::Simple_cartesian<double>;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<CgalMesh>;

struct McfSkeleton::Impl
{
  CgalMesh mesh;
};

McfSkeleton::McfSkeleton(const SurfaceMesh& cleaned, const std::string& file) : impl_(std::make_unique<Impl>())
{
  std::vector<CgalMesh::Vertex_index> vertex;
  vertex.reserve(cleaned.points.size());
  for (const Vec3& p : cleaned.points)
    vertex.push_back(impl_->mesh.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  for (const auto& t : cleaned.triangles)
    if (impl_->mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]) == CgalMesh::null_face())
      throw Error(file + ": not a 2-manifold surface, CGAL's skeletonization cannot take it");
}

McfSkeleton::~McfSkeleton() = default;

McfSkeletonSize McfSkeleton::Extract() const
{
  Skeletonization::Skeleton skeleton;
  CGAL::extract_mean_curvature_flow_skeleton(impl_->mesh, skeleton);
  return {boost::num_vertices(skeleton), boost::num_edges(skeleton)};
}

} // namespace medialabc
