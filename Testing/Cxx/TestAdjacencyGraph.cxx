// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `graph` (Def. 1): a node per tet at its circumcentre, a link per shared face, weighted by length.
#include "AdjacencyGraph.h"

#include <gtest/gtest.h>

using namespace medialabc;

TEST(AdjacencyGraph, TwoTetsSharingAFace)
{
  // Two tets on the triangle (0, 1, 2) of the unit right corner, apexes above and below it.
  TetMesh mesh;
  mesh.points = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {0, 0, -2}};
  mesh.tets = {{{0, 1, 2, 3}}, {{0, 2, 1, 4}}};
  mesh.neighbors = {{{-1, -1, -1, 1}}, {{-1, -1, -1, 0}}};
  const AdjacencyGraph g = BuildAdjacencyGraph(mesh);
  ASSERT_EQ(g.NodeCount(), 2);
  EXPECT_EQ(g.LinkCount(), 1);
  // The circumcentre of the corner tet with legs 2 is (1, 1, 1); of its mirror image (1, 1, -1).
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(g.position[0][k], 1.0, 1e-12);
    EXPECT_NEAR(g.position[1][k], k < 2 ? 1.0 : -1.0, 1e-12);
  }
  ASSERT_EQ(g.offset, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(g.target, (std::vector<int>{1, 0}));
  EXPECT_NEAR(g.weight[0], 2.0, 1e-12);
  EXPECT_NEAR(g.weight[1], 2.0, 1e-12);
}
