// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `cdt` (§3.1): on closed surfaces of unit cubes (a cube, an L of three, a ring of eight around
// a hole) the CDT fills the volume exactly, keeps the surface vertices as they are with no Steiner
// point on the surface, makes every surface triangle a tet face, and its neighbour table is mutual.
#include "TestMeshes.h"
#include "Tetrahedralization.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace medialabc;
using medialabc::testing::VoxelSurface;

namespace {

std::array<int, 3> Sorted(std::array<int, 3> f)
{
  std::sort(f.begin(), f.end());
  return f;
}

/// The face of tet t opposite its vertex k.
std::array<int, 3> Face(const TetMesh& mesh, int t, int k)
{
  const auto& v = mesh.tets[t];
  return Sorted({v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4]});
}

void ExpectExactCdt(const SurfaceMesh& surface, double volume)
{
  const TetMesh mesh = ConstrainedDelaunay(surface, "cubes.stl");
  ASSERT_EQ(mesh.tets.size(), mesh.neighbors.size());
  ASSERT_FALSE(mesh.tets.empty());

  // The surface vertices keep their ids and coordinates (switch Y).
  ASSERT_GE(mesh.points.size(), surface.points.size());
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    EXPECT_EQ(mesh.points[i], surface.points[i]) << "point " << i;

  double sum = 0;
  for (int t = 0; t < int(mesh.tets.size()); ++t)
  {
    const double v = TetVolume(mesh, t);
    EXPECT_GT(v, 1e-9) << "tet " << t << " is flat";
    sum += v;
  }
  EXPECT_NEAR(sum, volume, 1e-9);

  // Boundary faces are exactly the surface triangles: same count, each on surface vertices only.
  std::map<std::array<int, 3>, int> boundary;
  for (int t = 0; t < int(mesh.tets.size()); ++t)
    for (int k = 0; k < 4; ++k)
    {
      const int u = mesh.neighbors[t][k];
      if (u < 0)
      {
        const std::array<int, 3> f = Face(mesh, t, k);
        EXPECT_LT(f[2], int(surface.points.size())) << "a Steiner point on the surface, tet " << t;
        ++boundary[f];
        continue;
      }
      ASSERT_LT(u, int(mesh.tets.size()));
      int across = 0;
      for (int j = 0; j < 4; ++j)
        across += mesh.neighbors[u][j] == t && Face(mesh, u, j) == Face(mesh, t, k);
      EXPECT_EQ(across, 1) << "tets " << t << " and " << u << " do not name each other across one face";
    }
  std::size_t boundaryFaces = 0;
  for (const auto& [f, count] : boundary)
    boundaryFaces += count;
  EXPECT_EQ(boundaryFaces, surface.triangles.size());
  for (std::size_t i = 0; i < surface.triangles.size(); ++i)
  {
    const auto found = boundary.find(Sorted(surface.triangles[i]));
    EXPECT_TRUE(found != boundary.end() && found->second == 1) << "surface triangle " << i << " is not one tet face";
  }
}

} // namespace

TEST(Tetrahedralization, CubeIsFilledByTetsOnItsEightCorners)
{
  const SurfaceMesh cube = VoxelSurface({{0, 0, 0}});
  ExpectExactCdt(cube, 1.0);
  // A convex polytope needs no Steiner point at all.
  EXPECT_EQ(ConstrainedDelaunay(cube, "cube.stl").points.size(), 8u);
}

TEST(Tetrahedralization, NonConvexLAndRingAreFilledExactly)
{
  ExpectExactCdt(VoxelSurface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), 3.0);
  ExpectExactCdt(VoxelSurface({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 1, 0}, {0, 2, 0}, {1, 2, 0}, {2, 2, 0}}), 8.0);
}

TEST(Tetrahedralization, VolumeCentroidAndCircumcentreOfOneTet)
{
  // The corner tet with legs 1, 2, 3: volume 1 * 2 * 3 / 6, centre of mass the corners' mean,
  // circumcentre at half the legs.
  TetMesh mesh;
  mesh.points = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  mesh.tets = {{{0, 1, 2, 3}}, {{0, 2, 1, 3}}};
  for (int t = 0; t < 2; ++t) // either orientation
  {
    EXPECT_NEAR(TetVolume(mesh, t), 1.0, 1e-15);
    const Vec3 centroid = TetCentroid(mesh, t), circumcentre = TetCircumcentre(mesh, t);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(centroid[k], 0.25 * (k + 1), 1e-15);
      EXPECT_NEAR(circumcentre[k], 0.5 * (k + 1), 1e-12);
    }
  }
}
