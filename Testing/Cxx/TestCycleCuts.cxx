// SPDX-License-Identifier: AGPL-3.0-or-later
// Where the medial axis of a surface with a handle was cut open: the two leaves that face each other.
#include "CycleCuts.h"

#include <gtest/gtest.h>

using namespace medialabc;

namespace {

// 0-1-2-3-4 along x (1 mm apart) and a branch 5-6-7 from node 2 that comes back to end at `end`.
struct Axis
{
  Tree tree;
  std::vector<Vec3> position;
  std::vector<double> radius;
  explicit Axis(const Vec3& end)
  {
    tree.parent = {Tree::kRoot, 0, 1, 2, 3, 2, 5, 6};
    position = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {2, 3, 0}, {3, 4, 0}, end};
    radius.assign(position.size(), 0.5);
  }
};

} // namespace

TEST(CycleCuts, LeavesFacingEachOtherAreACut)
{
  const Axis a({4, 1.5, 0}); // 1.5 mm from leaf 4: closer than both radii + 1 mm
  const std::vector<Vec3> cuts = FindCycleCuts(a.tree, a.position, a.radius);
  ASSERT_EQ(cuts.size(), 2u);
  EXPECT_EQ(cuts[0], a.position[4]);
  EXPECT_EQ(cuts[1], a.position[7]);
}

TEST(CycleCuts, ATreeHasNoCut)
{
  const Axis a({4, 4, 0}); // 4 mm from every node of the other branch
  EXPECT_TRUE(FindCycleCuts(a.tree, a.position, a.radius).empty());
}
