// SPDX-License-Identifier: AGPL-3.0-or-later
// Part of stage `query`: obstructions next to a branch point get the answer with and without its side
// branch, on a hand-made forest whose volumes are known.
#include "Territories.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

using namespace medialabc;

namespace {

/// The index of a hand-made forest of one artery: every node of radius `radius` and holding 1 mm^3.
TerritoryIndex Index(AxisForest f, double radius, std::vector<int> segmentEnd)
{
  const int n = int(f.position.size());
  f.radius.assign(n, radius);
  f.artery.assign(n, 0);
  for (int i = 0; i < n; ++i)
    f.localNode.push_back(i);
  f.segmentEnd = std::move(segmentEnd);
  return TerritoryIndex(f, std::vector<double>(n, 1.0), double(n));
}

// A parent 0-1-...-10 along x (1 mm apart, radius 1 mm) with a side branch 11-...-15 leaving node 5;
// every node holds 1 mm^3 of myocardium. Segments: 0 (nodes 1-5), 1 (6-10), 2 (11-15).
TerritoryIndex Forest()
{
  AxisForest f;
  for (int i = 0; i <= 10; ++i)
  {
    f.position.push_back({double(i), 0, 0});
    f.parent.push_back(i - 1);
    f.segment.push_back(i <= 5 ? 0 : 1);
  }
  for (int k = 1; k <= 5; ++k)
  {
    f.position.push_back({5.0 + 0.7 * k, 0.7 * k, 0});
    f.parent.push_back(k == 1 ? 5 : 10 + k - 1);
    f.segment.push_back(2);
  }
  return Index(f, 1.0, {5, 10, 15});
}

/// A parent along x, node i at x[i] (its parent i - 1), and a straight side branch of `sideNodes` nodes
/// 0.25 mm apart leaving node `from` at `degrees`, numbered after the parent's. Segments: 0 (the parent
/// up to `from`), 1 (the parent's rest), 2 (the side branch).
AxisForest StraightY(const std::vector<double>& x, int from, double degrees, int sideNodes)
{
  AxisForest f;
  for (int i = 0; i < int(x.size()); ++i)
  {
    f.position.push_back({x[i], 0, 0});
    f.parent.push_back(i - 1);
    f.segment.push_back(i <= from ? 0 : 1);
  }
  const double a = degrees * M_PI / 180.0;
  for (int k = 1; k <= sideNodes; ++k)
  {
    f.position.push_back({x[from] + 0.25 * k * std::cos(a), 0.25 * k * std::sin(a), 0});
    f.parent.push_back(k == 1 ? from : int(x.size()) + k - 2);
    f.segment.push_back(2);
  }
  return f;
}

} // namespace

TEST(BifurcationLesion, UpstreamOfABranchPointWithAndWithoutTheSideBranch)
{
  const TerritoryIndex index = Forest();
  const AtRisk a = index.Query({4.0, 0.0, 0.0}); // 1 mm before the branch point, on the parent
  EXPECT_DOUBLE_EQ(a.volumeMm3, 12.0);            // nodes 4-10 and the side branch
  const BifurcationLesion& b = a.bifurcation;
  ASSERT_TRUE(b.lesion);
  EXPECT_EQ(b.downstream.node, 5);
  EXPECT_DOUBLE_EQ(b.downstream.distanceMm, 1.0);
  EXPECT_EQ(b.upstream.node, -1); // node 0 is the root, no branch point above
  EXPECT_EQ(b.sideBranchNodes, std::vector<int>{11});
  EXPECT_DOUBLE_EQ(b.withSideBranchMm3, 12.0);
  EXPECT_DOUBLE_EQ(b.withoutSideBranchMm3, 7.0);
}

TEST(BifurcationLesion, DownstreamOfABranchPointWithAndWithoutTheSideBranch)
{
  const TerritoryIndex index = Forest();
  const AtRisk a = index.Query({7.0, 0.0, 0.0}); // 2 mm past the branch point, on the parent
  EXPECT_DOUBLE_EQ(a.volumeMm3, 4.0);             // nodes 7-10
  const BifurcationLesion& b = a.bifurcation;
  ASSERT_TRUE(b.lesion);
  EXPECT_EQ(b.upstream.node, 5);
  EXPECT_DOUBLE_EQ(b.upstream.distanceMm, 2.0);
  EXPECT_EQ(b.downstream.node, -1);
  EXPECT_EQ(b.sideBranchNodes, std::vector<int>{11});
  EXPECT_DOUBLE_EQ(b.withSideBranchMm3, 9.0);
  EXPECT_DOUBLE_EQ(b.withoutSideBranchMm3, 4.0);
}

TEST(BifurcationLesion, FarFromEveryBranchPointIsNoBifurcationLesion)
{
  const TerritoryIndex index = Forest();
  const AtRisk a = index.Query({2.0, 0.0, 0.0}); // 3 mm before the branch point: beyond max(2 mm, 1 mm)
  EXPECT_FALSE(a.bifurcation.lesion);
  EXPECT_EQ(a.bifurcation.downstream.node, 5);
  EXPECT_DOUBLE_EQ(a.bifurcation.downstream.distanceMm, 3.0);
  EXPECT_DOUBLE_EQ(a.bifurcation.withSideBranchMm3, a.volumeMm3);
  EXPECT_DOUBLE_EQ(a.bifurcation.withoutSideBranchMm3, a.volumeMm3);
  // On the side branch, 3 mm from its branch point: no lesion either; the branch point is upstream.
  const AtRisk s = index.Query(index.Forest().position[14]);
  EXPECT_FALSE(s.bifurcation.lesion);
  EXPECT_EQ(s.bifurcation.upstream.node, 5);
  EXPECT_NEAR(s.bifurcation.upstream.distanceMm, 4 * 0.7 * std::sqrt(2.0), 1e-9);
}

TEST(BifurcationLesion, APointOnTheParentPastAnAcuteSideBranchStaysOnTheParent)
{
  // A parent 0-40 along x, 0.25 mm apart and zig-zagging 0.15 mm about the axis as CDT nodes do (radius
  // 1.5 mm), and a straight side branch leaving node 20 (x = 5) at 8 degrees, its nodes 41-45 1 mm
  // apart: by path length they lie nearer the root than the parent's nodes beside them.
  AxisForest f;
  for (int i = 0; i <= 40; ++i)
  {
    f.position.push_back({0.25 * i, i % 2 ? 0.15 : -0.15, 0});
    f.parent.push_back(i - 1);
    f.segment.push_back(i <= 20 ? 0 : 1);
  }
  const double a = 8.0 * M_PI / 180.0;
  for (int k = 1; k <= 5; ++k)
  {
    f.position.push_back({5.0 + k * std::cos(a), -0.15 + k * std::sin(a), 0});
    f.parent.push_back(k == 1 ? 20 : 40 + k - 1);
    f.segment.push_back(2);
  }
  const TerritoryIndex index = Index(f, 1.5, {20, 40, 45});
  // 1.5 mm past the branch point, on the parent's axis: the nearest node is the parent's node 26
  // (0.15 mm); node 41 (0.51 mm) is within the tie of half a radius and has the shorter path from
  // the root (8.8 mm against 9.0 for the parent's most proximal node within the tie, 23), but it
  // is on the side branch: the answer stays on the parent.
  ASSERT_LT(index.Depth(41), index.Depth(23));
  const AtRisk q = index.Query({6.5, 0.0, 0.0});
  EXPECT_EQ(q.nodes, std::vector<int>{23});
  EXPECT_DOUBLE_EQ(q.volumeMm3, 18.0); // the parent's nodes 23-40, not the side branch
  for (int k = 41; k <= 45; ++k)
    EXPECT_FALSE(index.Below(q.nodes[0], k)) << "side branch node " << k;
}

TEST(BifurcationLesion, APointOnASparseLinkOfTheParentStaysOnTheParent)
{
  // As on a continuation re-routed through the lumen it shares with a side branch, where the CDT's tets
  // along it were taken: a parent 0-10 along x, radius 1 mm, with one 3 mm link (nodes 2 at x = 2 and
  // 3 at x = 5) and nodes 0.25 mm apart elsewhere, and a side branch leaving node 2 at 20 degrees, its
  // nodes 0.25 mm apart. The point (3.6, 0, 0) on the parent's long link is 1.6 mm from node 2, 1.4 mm
  // from node 3, and 0.55 mm from the side branch's node nearest it: the answer is the link's
  // downstream end, node 3, not the side branch.
  AxisForest f;
  const std::vector<double> x{0.0, 1.0, 2.0, 5.0, 5.25, 5.5, 5.75, 6.0, 6.25, 6.5, 6.75, 7.0};
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    f.position.push_back({x[i], 0, 0});
    f.parent.push_back(int(i) - 1);
    f.segment.push_back(0);
  }
  const int first = int(f.position.size());
  const double a = 20.0 * M_PI / 180.0;
  for (int k = 1; k <= 20; ++k)
  {
    f.position.push_back({2.0 + 0.25 * k * std::cos(a), 0.25 * k * std::sin(a), 0});
    f.parent.push_back(k == 1 ? 2 : first + k - 2);
    f.segment.push_back(1);
  }
  const TerritoryIndex index = Index(f, 1.0, {int(x.size()) - 1, first + 19});
  const AtRisk q = index.Query({3.6, 0.0, 0.0});
  ASSERT_EQ(q.nodes.size(), 1u);
  EXPECT_EQ(q.nodes[0], 3);
  for (int k = first; k < first + 20; ++k)
    EXPECT_FALSE(index.Below(q.nodes[0], k)) << "side branch node " << k;
}

TEST(BifurcationLesion, TheTieStopsAtABranchPointThePointLiesPast)
{
  // A parent 0-40 along x, 0.25 mm apart (radius 1.5 mm: a tie of 0.75 mm), and a side branch leaving
  // node 20 (x = 5) at 30 degrees, its nodes 41-52 0.25 mm apart; every node holds 1 mm^3, so the
  // parent's daughter (21-40) supplies more than the side branch.
  std::vector<double> x;
  for (int i = 0; i <= 40; ++i)
    x.push_back(0.25 * i);
  const AxisForest f = StraightY(x, 20, 30.0, 12);
  const TerritoryIndex index = Index(f, 1.5, {20, 40, 52});
  // 0.5 mm past the branch point on the parent (at node 22): nodes 19-21 lie within the tie, but the point
  // lies past node 20 on the larger daughter, so the side branch is not at risk: the parent's nodes 22-40 are.
  const AtRisk past = index.Query({5.5, 0.0, 0.0});
  EXPECT_EQ(past.nodes, std::vector<int>{22});
  EXPECT_DOUBLE_EQ(past.volumeMm3, 19.0);
  EXPECT_TRUE(past.bifurcation.lesion);
  EXPECT_DOUBLE_EQ(past.bifurcation.withSideBranchMm3, 31.0);
  // 0.5 mm along the side branch (at node 42), the smaller daughter: the tie climbs through the branch
  // point as before (to node 19), and both daughters are at risk.
  const AtRisk side = index.Query(index.Forest().position[42]);
  EXPECT_EQ(side.nodes, std::vector<int>{19});
  EXPECT_DOUBLE_EQ(side.volumeMm3, 34.0);
  // 0.25 mm before the branch point the tie goes up as before (to x = 4.0, 0.75 mm up): both daughters.
  const AtRisk before = index.Query({4.75, 0.0, 0.0});
  EXPECT_EQ(before.nodes, std::vector<int>{16});
  EXPECT_DOUBLE_EQ(before.volumeMm3, 37.0);
  // At the branch point itself, both.
  const AtRisk at = index.Query({5.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(at.volumeMm3, 36.0);
}

TEST(BifurcationLesion, APointPastABranchPointGoesToTheDaughterItLiesOn)
{
  // As at varied seed 15's OM1 (34 degrees) and 180's AM1b: the parent 0-20 along x, 0.25 mm apart,
  // then re-routed past the branch point (node 20, x = 5) with 1 mm links (nodes 21-45, x = 6-30;
  // radius 1.5 mm), and a side branch leaving node 20 at 30 degrees, its nodes 46-65 0.25 mm apart. The
  // point (5.5, 0.05, 0), on the parent 0.5 mm past the branch point, is nearest the side branch's node
  // 47 (0.21 mm): the climb from there stops at the branch point, and the parent's link that passes
  // 0.05 mm from the point takes it. Before, the tie took it up through the branch point and the side
  // branch was at risk too.
  std::vector<double> x;
  for (int i = 0; i <= 45; ++i)
    x.push_back(i <= 20 ? 0.25 * i : 5.0 + (i - 20));
  const AxisForest f = StraightY(x, 20, 30.0, 20);
  const TerritoryIndex index = Index(f, 1.5, {20, 45, 65});
  const AtRisk q = index.Query({5.5, 0.05, 0.0});
  EXPECT_EQ(q.nodes, std::vector<int>{21});
  EXPECT_DOUBLE_EQ(q.volumeMm3, 25.0); // the parent's nodes 21-45
  for (int k = 46; k <= 65; ++k)
    EXPECT_FALSE(index.Below(q.nodes[0], k)) << "side branch node " << k;
}
