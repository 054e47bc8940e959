// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `straighten` (§4.3): on a chain with three bumps of known nodal angles, the nodes whose angle
// exceeds theta_max go, each angle measured from the last node kept above it; junctions, roots and
// leaves always stay. theta_max's default, the log-normal percentile of Appendix B, is TestLogNormalFit's.
#include "Straightening.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialabc;

namespace {

double Tan(double degrees) { return std::tan(degrees * M_PI / 180.0); }

/// Nodes 0..14 along x, 1 mm apart, each the child of the one before; nodes 3, 7 and 11 lifted off
/// the line by tan 10, tan 25 and tan 40 degrees. A lifted node turns by twice its lift angle and its
/// two neighbours by the lift angle: nodal angles 10, 20, 10 at nodes 2-4, 25, 50, 25 at 6-8,
/// 40, 80, 40 at 10-12, 0 elsewhere.
struct Bumps
{
  Tree tree;
  std::vector<Vec3> position;
  Bumps()
  {
    for (int k = 0; k <= 14; ++k)
    {
      tree.parent.push_back(k == 0 ? Tree::kRoot : k - 1);
      position.push_back({double(k), 0, 0});
    }
    position[3][1] = Tan(10);
    position[7][1] = Tan(25);
    position[11][1] = Tan(40);
  }
};

/// The chain's parents with `dropped` removed and each child of a dropped node hanging from `above`.
std::vector<int> Without(std::vector<int> parent, const std::vector<std::pair<int, int>>& droppedAndAbove)
{
  for (const auto& [n, above] : droppedAndAbove)
  {
    parent[n] = Tree::kAbsent;
    if (n + 1 < int(parent.size()) && parent[n + 1] == n)
      parent[n + 1] = above;
  }
  return parent;
}

} // namespace

TEST(Straightening, NodalAnglesOfTheBumps)
{
  const Bumps b;
  const NodalAngles a = ComputeNodalAngles(b.tree, b.position);
  ASSERT_EQ(a.node, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}));
  const std::vector<double> expected{0, 10, 20, 10, 0, 25, 50, 25, 0, 40, 80, 40, 0};
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_NEAR(a.degrees[k], expected[k], 1e-9) << "node " << a.node[k];
}

TEST(Straightening, ExactlyTheNodesAboveThetaMaxGo)
{
  const Bumps b;
  // Above 80 degrees nothing goes.
  EXPECT_EQ(Straighten(b.tree, b.position, 85).parent, b.tree.parent);
  // Above 45: the tips of the two higher bumps (50, 80); their neighbours (25, 40) stay, and each
  // tip's child, now hanging from the tip's parent on the line, is straight.
  EXPECT_EQ(Straighten(b.tree, b.position, 45).parent, Without(b.tree.parent, {{7, 6}, {11, 10}}));
  // Above 60: the highest tip alone.
  EXPECT_EQ(Straighten(b.tree, b.position, 60).parent, Without(b.tree.parent, {{11, 10}}));
}

TEST(Straightening, EachAngleIsMeasuredFromTheLastKeptNode)
{
  const Bumps b;
  // Above 15 degrees, top-down: node 3 (20) goes, then node 4 seen from node 2 is straight and stays.
  // Node 6 (25) goes; node 7 seen from node 5 turns by atan(tan 25 / 2) + 25 = 38.1 and goes; node 8
  // seen from node 5 is straight and stays although its own angle was 25. Likewise node 10 (40) goes,
  // node 11 from node 9 turns by 62.8 and goes, node 12 stays.
  const Tree s = Straighten(b.tree, b.position, 15);
  std::vector<int> expected = b.tree.parent;
  for (int n : {3, 6, 7, 10, 11})
    expected[n] = Tree::kAbsent;
  expected[4] = 2;
  expected[8] = 5;
  expected[12] = 9;
  EXPECT_EQ(s.parent, expected);
}

TEST(Straightening, JunctionsRootsAndLeavesStay)
{
  // In the xy plane: root 0 -> 1 -> junction 2 at (2, 0), whose children 3 at (3, 1) and 5 at (1, 1)
  // bend to the leaves 4 at (4, 3) and 6 at (1, 2).
  Tree t;
  t.parent = {Tree::kRoot, 0, 1, 2, 3, 2, 5};
  const std::vector<Vec3> position{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 1, 0}, {4, 3, 0}, {1, 1, 0}, {1, 2, 0}};
  const NodalAngles a = ComputeNodalAngles(t, position);
  ASSERT_EQ(a.node, (std::vector<int>{1, 3, 5})); // not the root, the junction or the leaves
  EXPECT_NEAR(a.degrees[0], 0.0, 1e-9);
  EXPECT_NEAR(a.degrees[1], std::atan(2.0) * 180.0 / M_PI - 45.0, 1e-9); // from (1, 1) to (1, 2)
  EXPECT_NEAR(a.degrees[2], 45.0, 1e-9);                                  // from (-1, 1) to (0, 1)
  // Above 1 degree both bent nodes go, their leaves hang from the junction; 0, 1, 2, 4, 6 stay.
  const Tree s = Straighten(t, position, 1.0);
  EXPECT_EQ(s.parent, (std::vector<int>{Tree::kRoot, 0, 1, Tree::kAbsent, 2, Tree::kAbsent, 2}));
}
