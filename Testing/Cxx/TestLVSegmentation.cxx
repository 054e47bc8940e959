// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `segment-lv` (§5.3), the paper's initial LV association: each axis node finds its closest LV
// surface vertex through the rings of the Delaunay triangulation of both, then the tet at that vertex
// whose centre of mass is nearest: the seeds that `segment-lv` grows from (growth: TestPropagation).
#include "LVSegmentation.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace medialabc;
using medialabc::testing::TetStrip;

TEST(LVSegmentation, EachNodeSeedsTheNearestTetAtItsClosestSurfaceVertex)
{
  const TetMesh strip = TetStrip();
  std::vector<int> surface(strip.points.size());
  for (std::size_t i = 0; i < surface.size(); ++i)
    surface[i] = int(i);
  const std::vector<Vec3> nodes{
      {10.3, -0.2, 1.2},  // 0.41 mm from point 10 (10, 0, 1); of its tets 7-10 tet 9's centre (10.5, 0.5, 0.5) is nearest (1.01 mm)
      {19.6, -0.3, -0.3}, // 0.58 mm from point 20 (20, 0, 0); of its tets 17-19, tet 18 (19.5, 0.5, 0.5), 1.14 mm
      {0.0, -5.0, 0.0},   // 5 mm off the strip's end: point 0 (point 2 is 5.48 mm away), whose only tet is 0
  };
  std::vector<std::pair<int, int>> seeds = InitialLVAssociation(strip, surface, nodes);
  std::sort(seeds.begin(), seeds.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  ASSERT_EQ(seeds.size(), 3u);
  EXPECT_EQ(seeds[0], std::make_pair(9, 0));
  EXPECT_EQ(seeds[1], std::make_pair(18, 1));
  EXPECT_EQ(seeds[2], std::make_pair(0, 2));
  // Only surface vertices count: without points 7-13 the first node's closest is point 14 (14, 0, 1),
  // 3.71 mm (point 6 is 4.31 mm away), and of its tets 11-14 tet 11's centre (12.5, 0.5, 0.5) is nearest.
  std::vector<int> without;
  for (int v : surface)
    if (v < 7 || v > 13)
      without.push_back(v);
  const std::vector<std::pair<int, int>> moved = InitialLVAssociation(strip, without, {nodes[0]});
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0], std::make_pair(11, 0));
}

TEST(LVSegmentation, TheClosestVertexMayLieOneRingBeyondTheFirstThatHoldsOne)
{
  // Node 0 at the origin. LV vertex 0 at (-4, 0, 0) is its Delaunay neighbour (nothing lies in the
  // ball on that diameter); LV vertex 1 at (3, 0, 0) is nearer but hidden behind a wall of nodes on
  // the plane x = 1.5 (1 mm apart over y, z in [-3, 3]): every point of the plane halfway between is
  // nearer a wall node, so vertex 1 is only a neighbour of the wall, one ring further out. The one
  // extra ring finds it. Each vertex has a tet of its own: tet 0 at vertex 0, tet 1 at vertex 1.
  TetMesh lv;
  lv.points = {{-4, 0, 0}, {3, 0, 0}, {-5, 0, 0}, {-4, 1, 0}, {-4, 0, 1}, {4, 0, 0}, {3, 1, 0}, {3, 0, 1}};
  lv.tets = {{{0, 2, 3, 4}}, {{1, 5, 6, 7}}};
  lv.neighbors = {{{-1, -1, -1, -1}}, {{-1, -1, -1, -1}}};
  std::vector<Vec3> nodes{{0, 0, 0}};
  for (int y = -3; y <= 3; ++y)
    for (int z = -3; z <= 3; ++z)
      nodes.push_back({1.5, double(y), double(z)});
  const std::vector<std::pair<int, int>> seeds = InitialLVAssociation(lv, {0, 1}, nodes);
  const auto origin = std::find_if(seeds.begin(), seeds.end(), [](const auto& s) { return s.second == 0; });
  ASSERT_NE(origin, seeds.end());
  EXPECT_EQ(origin->first, 1);
}
