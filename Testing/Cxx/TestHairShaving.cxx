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
  EXPECT_EQ(ShaveHairs(fig.tree, c, 60.0).Size(), 1u); // only the root is left
}
