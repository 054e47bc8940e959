// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `segment-artery` (§5.2), the exact assignment: every tet goes to the axis node nearest its
// centre of mass (not its circumcentre), among the axis nodes only; obstruction points likewise; and
// each surface triangle finds the tet whose boundary face it is. The paper's heuristic is
// TestPropagation's, the walks through the tets TestTetWalk's.
#include "ArterySegmentation.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace medialabc;
using medialabc::testing::TetStrip;

TEST(ArterySegmentation, EachTetGoesToTheAxisNodeNearestItsCentreOfMass)
{
  const TetMesh strip = TetStrip();
  // Node 0 lies on the strip but is no axis node. Node 1 at x = 2 and node 2 at x = 12 part at
  // x = 7; node 2 and node 3, 2.5 mm off the strip at x = 16.5, part where
  // (x - 12)^2 = (x - 16.5)^2 + 2.5^2, x = 14.94.
  const std::vector<Vec3> position{{5, 0.5, 0.5}, {2, 0.5, 0.5}, {12, 0.5, 0.5}, {16.5, 3.0, 0.5}};
  const std::vector<int> axis{1, 2, 3};
  const std::vector<int> assigned = AssignTetsToNearestNode(strip, axis, position);
  ASSERT_EQ(assigned.size(), 20u);
  for (int k = 0; k < 20; ++k)
  {
    const double x = k + 1.5;
    EXPECT_EQ(assigned[k], x < 7 ? 1 : x < 14.94 ? 2 : 3) << "tet " << k;
  }
  // With the update of NearestAssignment, the same answer.
  NearestAssignment update;
  EXPECT_EQ(AssignTetsToNearestNode(strip, axis, position, &update), assigned);
  // Obstruction points: the nearest axis node's id.
  EXPECT_EQ(NearestNodes({{6.9, 0.5, 0.5}, {7.1, 0.5, 0.5}, {16, 2, 0}, {0, 0, 0}}, axis, position),
            (std::vector<int>{1, 2, 3, 1}));
}

TEST(ArterySegmentation, CentreOfMassNotCircumcentre)
{
  // The flat corner tet with legs 4, 4, 0.1: centre of mass (1, 1, 0.025), circumcentre (2, 2, 0.05).
  // Node 0 at (1, 1, 0) is 0.025 mm from the centre of mass, node 1 at (2.2, 2.2, 0) 1.70 mm; from the
  // circumcentre they are 1.41 and 0.29 mm.
  TetMesh flat;
  flat.points = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 0.1}};
  flat.tets = {{{0, 1, 2, 3}}};
  flat.neighbors = {{{-1, -1, -1, -1}}};
  EXPECT_EQ(AssignTetsToNearestNode(flat, {0, 1}, {{1, 1, 0}, {2.2, 2.2, 0}}), (std::vector<int>{0}));
}

TEST(ArterySegmentation, EverySurfaceTriangleFindsTheTetWhoseBoundaryFaceItIs)
{
  // Two tets on the triangle (0, 1, 2), apexes 3 above and 4 below: tet 0's boundary faces hold
  // vertex 3, tet 1's vertex 4; the shared triangle is no boundary face.
  TetMesh mesh;
  mesh.points = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {0, 0, -2}};
  mesh.tets = {{{0, 1, 2, 3}}, {{0, 2, 1, 4}}};
  mesh.neighbors = {{{-1, -1, -1, 1}}, {{-1, -1, -1, 0}}};
  SurfaceMesh surface;
  surface.points = mesh.points;
  surface.triangles = {{1, 4, 0}, {3, 2, 1}, {0, 1, 2}, {0, 3, 1}, {2, 4, 1}, {0, 2, 3}, {4, 2, 0}};
  EXPECT_EQ(BoundaryFaceTets(mesh, surface), (std::vector<int>{1, 0, -1, 0, 1, 0, 1}));
}
