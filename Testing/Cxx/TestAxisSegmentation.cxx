// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `segment-axis` (§5.1): a Y with a tail splits at its junction into the known three segments,
// a manual split point adds exactly one, and a forest with a root inside its artery and absent nodes
// gives each root its own segments.
#include "AxisSegmentation.h"

#include <gtest/gtest.h>

using namespace medialabc;

namespace {

using Nodes = std::vector<std::vector<int>>;

/// The tail 0-1-2 from the root 0 to the junction 2, the arms 2-3-4 and 2-5-6.
Tree YWithATail()
{
  Tree t;
  t.parent = {Tree::kRoot, 0, 1, 2, 3, 2, 5};
  return t;
}

} // namespace

TEST(AxisSegmentation, AYWithATailIsThreeSegments)
{
  const AxisSegments s = SegmentAxis(YWithATail());
  ASSERT_EQ(s.Count(), 3);
  // The junction ends the tail and starts both arms; the arm with the smaller first node comes first.
  EXPECT_EQ(s.nodes, (Nodes{{0, 1, 2}, {2, 3, 4}, {2, 5, 6}}));
  EXPECT_EQ(s.parent, (std::vector<int>{-1, 0, 0}));
  EXPECT_EQ(s.root, (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(s.segmentOfNode, (std::vector<int>{0, 0, 0, 1, 1, 2, 2}));
}

TEST(AxisSegmentation, ASplitPointAddsExactlyOneSegment)
{
  // Node 3 ends the first arm's first part; its continuation 3-4 is the first part's child.
  const AxisSegments s = SegmentAxis(YWithATail(), {3});
  ASSERT_EQ(s.Count(), 4);
  EXPECT_EQ(s.nodes, (Nodes{{0, 1, 2}, {2, 3}, {3, 4}, {2, 5, 6}}));
  EXPECT_EQ(s.parent, (std::vector<int>{-1, 0, 1, 0}));
  EXPECT_EQ(s.segmentOfNode, (std::vector<int>{0, 0, 0, 1, 2, 3, 3}));
  // On the tail the same.
  const AxisSegments tail = SegmentAxis(YWithATail(), {1});
  ASSERT_EQ(tail.Count(), 4);
  EXPECT_EQ(tail.nodes, (Nodes{{0, 1}, {1, 2}, {2, 3, 4}, {2, 5, 6}}));
  EXPECT_EQ(tail.parent, (std::vector<int>{-1, 0, 1, 1}));
}

TEST(AxisSegmentation, EveryRootOfAForestHasItsOwnSegments)
{
  // Root 4 inside its artery with two children (1-0 and 5-6); root 2 with a chain 3-7 and a node of
  // degree four (7: children 8, 9, 10); node 11 is absent.
  Tree t;
  t.parent = {1, 4, Tree::kRoot, 2, Tree::kRoot, 4, 5, 3, 7, 7, 7, Tree::kAbsent};
  const AxisSegments s = SegmentAxis(t);
  EXPECT_EQ(s.nodes, (Nodes{{2, 3, 7}, {7, 8}, {7, 9}, {7, 10}, {4, 1, 0}, {4, 5, 6}}));
  EXPECT_EQ(s.parent, (std::vector<int>{-1, 0, 0, 0, -1, -1}));
  EXPECT_EQ(s.root, (std::vector<int>{2, 2, 2, 2, 4, 4}));
  // A root belongs to its first segment; the absent node to none.
  EXPECT_EQ(s.segmentOfNode, (std::vector<int>{4, 4, 0, 0, 4, 5, 5, 0, 1, 2, 3, -1}));
}
