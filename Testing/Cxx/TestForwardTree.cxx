// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `forward` (Alg. 1, lines 1-6): shortest paths from the roots on a graph whose answer is known.
#include "ForwardTree.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <limits>

using namespace medialabc;
using medialabc::testing::GraphFromEdges;

namespace {

// 0 -1- 1 -1- 2 -2- 4,  0 -1.5- 3 -1- 2,  1 -3- 5, and 6 on its own.
AdjacencyGraph Graph()
{
  return GraphFromEdges(std::vector<Vec3>(7, Vec3{0, 0, 0}),
                        {{0, 1, 1.0}, {1, 2, 1.0}, {0, 3, 1.5}, {3, 2, 1.0}, {2, 4, 2.0}, {1, 5, 3.0}});
}

} // namespace

TEST(ForwardTree, ShortestPathsFromOneRoot)
{
  const ForwardTree f = ForwardDijkstra(Graph(), {0});
  EXPECT_EQ(f.tree.parent, (std::vector<int>{Tree::kRoot, 0, 1, 0, 2, 1, Tree::kAbsent}));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(f.dist, (std::vector<double>{0.0, 1.0, 2.0, 1.5, 4.0, 4.0, inf}));
}

TEST(ForwardTree, TwoRootsGiveAForest)
{
  // Roots 0 and 5: node 1 is 1 mm from root 0 and 3 mm from root 5, so it and everything beyond hang from 0.
  const ForwardTree f = ForwardDijkstra(Graph(), {0, 5});
  EXPECT_EQ(f.tree.parent, (std::vector<int>{Tree::kRoot, 0, 1, 0, 2, Tree::kRoot, Tree::kAbsent}));
  EXPECT_EQ(f.dist[5], 0.0);
  EXPECT_EQ(f.dist[4], 4.0);
  // Roots 4 and 5: node 2 is 2 mm from root 4 (5 mm via 1 from root 5); node 1 is 3 mm from either.
  const ForwardTree g = ForwardDijkstra(Graph(), {4, 5});
  EXPECT_EQ(g.tree.parent[2], 4);
  EXPECT_EQ(g.dist[1], 3.0);
  EXPECT_EQ(g.dist[0], 4.0);
}
