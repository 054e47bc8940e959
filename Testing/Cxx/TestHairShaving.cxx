// SPDX-License-Identifier: AGPL-3.0-or-later
// Appendix A, Fig. A2: the paper's worked example of hairy node shaving, exactly.
#include "HairShaving.h"

#include <gtest/gtest.h>

using namespace medialabc;

namespace {

// root(0) -5- A(1) -5- B(2) -6- C(3) -2- leaf1(4)
//                              C(3) -1- leaf2(5)
//                   B(2) -4- D(6) -2- leaf3(7)
//                            D(6) -1- leaf4(8)
//         A(1) -9- leaf5(9)
struct FigA2
{
  Tree tree;
  std::vector<double> length;
  FigA2()
  {
    tree.parent = {Tree::kRoot, 0, 1, 2, 3, 3, 2, 6, 6, 1};
    length = {0, 5, 5, 6, 2, 1, 4, 2, 1, 9};
  }
};

} // namespace

TEST(HairShaving, FigA2DistancesAndContributions)
{
  FigA2 fig;
  const HairContributions c = ComputeHairContributions(fig.tree, fig.length);
  EXPECT_EQ(c.leaf, (std::vector<int>{4, 5, 7, 8, 9})); // pi_1..pi_5 by non-increasing length 18,17,16,15,14
  EXPECT_EQ(c.dist, (std::vector<double>{80, 21, 20, 10, 9, 0}));
  EXPECT_EQ(c.delta, (std::vector<double>{59, 1, 10, 1, 9}));
  EXPECT_DOUBLE_EQ(c.MeanDelta(), 16.0);
}

TEST(HairShaving, FigA2ShavedTreeKeepsPaths135)
{
  FigA2 fig;
  const Tree shaved = ShaveHairs(fig.tree, ComputeHairContributions(fig.tree, fig.length), 5.0);
  const std::vector<bool> expected = {true, true, true, true, true, false, true, true, false, true};
  for (int n = 0; n < 10; ++n)
  {
    EXPECT_EQ(shaved.Contains(n), expected[n]) << "node " << n;
  }
  for (int n = 0; n < 10; ++n)
  {
    if (shaved.Contains(n))
    {
      EXPECT_EQ(shaved.parent[n], fig.tree.parent[n]);
    }
  }
}

TEST(HairShaving, LargerThresholdNeverKeepsMore)
{
  FigA2 fig;
  const HairContributions c = ComputeHairContributions(fig.tree, fig.length);
  std::size_t previous = fig.tree.Size() + 1;
  for (double t : {0.0, 1.0, 5.0, 9.5, 10.0, 59.0, 60.0})
  {
    const std::size_t size = ShaveHairs(fig.tree, c, t).Size();
    EXPECT_LE(size, previous) << "delta_min " << t;
    previous = size;
  }
  // Above every delta_i (59) the trunk is left: the root path of the deepest leaf, pi_1 = 0-1-2-3-4.
  for (double t : {60.0, 1e6, 1e308})
  {
    const Tree trunk = ShaveHairs(fig.tree, c, t);
    EXPECT_EQ(trunk.Size(), 5u) << "delta_min " << t;
    for (int n : {0, 1, 2, 3, 4})
      EXPECT_TRUE(trunk.Contains(n)) << "node " << n << ", delta_min " << t;
  }
}

TEST(HairShaving, EveryRootOfAForestKeepsItsTrunk)
{
  // Fig. A2's tree (nodes 0-9) beside a second tree: root(10) -3- a(11) -1- leaf(12), a(11) -2- leaf(13).
  FigA2 fig;
  Tree forest = fig.tree;
  std::vector<double> length = fig.length;
  for (int p : {Tree::kRoot, 10, 11, 11})
    forest.parent.push_back(p);
  for (double l : {0.0, 3.0, 1.0, 2.0})
    length.push_back(l);
  const HairContributions c = ComputeHairContributions(forest, length);
  const Tree t = ShaveHairs(forest, c, 1e308);
  EXPECT_EQ(t.Size(), 5u + 3u);
  for (int n : {0, 1, 2, 3, 4, 10, 11, 13}) // 13 is the deeper leaf of the second tree (5 mm against 4)
    EXPECT_TRUE(t.Contains(n)) << "node " << n;
  // delta_min 9: Fig. A2's tree keeps pi_1, pi_3, pi_5 by their delta (59, 10, 9) and gets nothing more;
  // the second tree's deltas (8 for leaf 13, 1 for leaf 12) are both below, so it keeps its trunk.
  const Tree some = ShaveHairs(forest, c, 9.0);
  const std::vector<bool> expected = {true, true, true, true, true, false, true, true, false, true, true, true, false, true};
  for (int n = 0; n < 14; ++n)
    EXPECT_EQ(some.Contains(n), expected[n]) << "node " << n;
}
