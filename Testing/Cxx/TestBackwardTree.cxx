// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `backward` (Alg. 1, lines 7-14; Def. 4-6): leaves longest forward path first, each joined by
// its shortest path to the tree grown so far.
#include "BackwardTree.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace medialabc;
using medialabc::testing::GraphFromEdges;

TEST(BackwardTree, LeavesJoinTheTreeGrownSoFar)
{
  // 0 -1- 1 -1- 2 -2- 4,  0 -1.5- 3 -1- 2,  1 -3- 5.
  const AdjacencyGraph g = GraphFromEdges(std::vector<Vec3>(6, Vec3{0, 0, 0}),
                                          {{0, 1, 1.0}, {1, 2, 1.0}, {0, 3, 1.5}, {3, 2, 1.0}, {2, 4, 2.0}, {1, 5, 3.0}});
  const ForwardTree f = ForwardDijkstra(g, {0});
  // Forward leaves 3, 4, 5 (paths 1.5, 4, 4) in Q^FWD order: 4, 5 (ties by id), then 3.
  EXPECT_EQ(ForwardLeafQueue(f), (std::vector<int>{4, 5, 3}));
  const Tree b = BackwardDijkstra(g, f);
  // 4 joins the root by 4-2-1-0; 5 reaches node 1 of that path; 3 reaches node 2 (1 mm) before the
  // root (1.5 mm), so unlike in the forward tree it hangs from 2.
  EXPECT_EQ(b.parent, (std::vector<int>{Tree::kRoot, 0, 1, 2, 2, 1}));
}
