// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `prune`: a terminal branch that stays within kSpurFactor (5) wall distances of its junction, or
// whose leaf lies inside the lumen of the axis near its junction, is a spur and goes; a real side branch,
// and the parent, stay.
#include "MeshCheck.h"
#include "SpurPruning.h"
#include "TestMeshes.h"
#include "TreeUtils.h"

#include <gtest/gtest.h>

using namespace medialabc;
using medialabc::testing::Capsule;
using medialabc::testing::CapsuleUnion;
using medialabc::testing::Rotate;

namespace {

/// A hand-made axis tree in the union of `capsules`, its nodes and the surface turned by Rotate (no test
/// runs along a coordinate axis).
struct HandTree
{
  explicit HandTree(const std::vector<Capsule>& capsules) : surface(Clean(capsules)), query(surface) {}
  static SurfaceMesh Clean(const std::vector<Capsule>& capsules)
  {
    MeshDiagnostics d;
    return CleanMesh(CapsuleUnion(capsules), d);
  }

  SurfaceMesh surface;
  SurfaceQuery query; // of `surface`
  Tree tree;
  std::vector<Vec3> position;
  int Add(const Vec3& p, int parent)
  {
    position.push_back(Rotate(p));
    tree.parent.push_back(parent);
    return int(position.size()) - 1;
  }
};

} // namespace

TEST(SpurPruning, ASpurGoesASideBranchStays)
{
  // A parent along x (radius 1.5, 0..30 mm) with a side branch (radius 1) along y from x = 20.
  HandTree h({{{0, 0, 0}, {30, 0, 0}, 1.5}, {{20, 0, 0}, {20, 12, 0}, 1.0}});
  Tree& tree = h.tree;
  std::vector<Vec3>& position = h.position;
  int v = h.Add({0, 0, 0}, Tree::kRoot), at8 = -1, at20 = -1;
  for (int k = 1; k <= 60; ++k) // the parent every 0.5 mm
  {
    v = h.Add({0.5 * k, 0, 0}, v);
    at8 = k == 16 ? v : at8;
    at20 = k == 40 ? v : at20;
  }
  const int parentEnd = v;
  int s = at20; // the side branch every 0.5 mm up to 11.5 mm
  for (int k = 1; k <= 23; ++k)
    s = h.Add({20, 0.5 * k, 0}, s);
  const int sideEnd = s;
  int spur = at8; // a spur: 1 mm toward the wall of the 1.5 mm parent at x = 8
  for (int k = 1; k <= 2; ++k)
    spur = h.Add({8, 0, 0.5 * k}, spur);
  const Tree pruned = PruneSpurs(tree, position, h.query, 3.0);
  EXPECT_FALSE(pruned.Contains(spur));
  EXPECT_FALSE(pruned.Contains(spur - 1));
  EXPECT_TRUE(pruned.Contains(sideEnd));
  EXPECT_TRUE(pruned.Contains(parentEnd));
  EXPECT_EQ(pruned.Size(), tree.Size() - 2);
  // With a factor too small to call anything a spur by its length, the spur still goes: its leaf lies
  // inside the parent's lumen (the ball of the parent's node next to its junction).
  EXPECT_EQ(PruneSpurs(tree, position, h.query, 0.1).Size(), tree.Size() - 2);
}

TEST(SpurPruning, AnEndInsideItsParentsLumenGoes)
{
  // A wide parent along x (radius 3, 0..30 mm); from x = 20 an end runs back up the parent, 1.5 mm off
  // its axis, to x = 9: 11 mm from its junction (more than 3 wall distances), but its leaf lies in the
  // ball of the parent's node at x = 9 — the groove of a merged side branch followed backwards.
  HandTree h({{{0, 0, 0}, {30, 0, 0}, 3.0}});
  Tree& tree = h.tree;
  std::vector<Vec3>& position = h.position;
  int v = h.Add({0, 0, 0}, Tree::kRoot), at20 = -1;
  for (int k = 1; k <= 60; ++k)
  {
    v = h.Add({0.5 * k, 0, 0}, v);
    at20 = k == 40 ? v : at20;
  }
  const int parentEnd = v;
  const int firstBack = int(position.size());
  int back = at20;
  for (int k = 1; k <= 22; ++k)
    back = h.Add({20 - 0.5 * k, std::min(1.5, 0.1 * k), 0}, back);
  const Tree pruned = PruneSpurs(tree, position, h.query, 3.0);
  EXPECT_FALSE(pruned.Contains(back));
  EXPECT_TRUE(pruned.Contains(parentEnd));
  EXPECT_EQ(pruned.Size(), tree.Size() - 22);
  // A side branch (radius 1) that runs back to end 3.5 mm off the axis, outside the parent's lumen, is a
  // vessel's end and stays.
  for (int k = 0; k < 22; ++k)
    position[firstBack + k] = Rotate({20 - 0.5 * (k + 1), 3.5 * (k + 1) / 22.0, 0});
  MeshDiagnostics d2;
  const SurfaceMesh wider = CleanMesh(CapsuleUnion({{{0, 0, 0}, {30, 0, 0}, 3.0}, {{20, 0, 0}, {9, 3.5, 0}, 1.0}}), d2);
  EXPECT_EQ(PruneSpurs(tree, position, SurfaceQuery(wider), 3.0).Size(), tree.Size());
}

TEST(SpurPruning, AWallBoundSpurFourBallsLongGoesWithTheDefaultFactor)
{
  // A parent along x (radius 1, 0..20 mm) with a bulge on its side (a capsule of radius 1 from x = 9 to
  // 11, 1.2 mm up): from the parent's axis at x = 8 a spur runs into the bulge to end against its far
  // wall at (11.6, 0, 1.8), outside every ball of the parent's axis and 4 mm from its junction — more than
  // 3 of the largest balls along it, fewer than 5: the spur an acute take-off's merged lumen leaves.
  HandTree h({{{0, 0, 0}, {20, 0, 0}, 1.0}, {{9, 0, 1.2}, {11, 0, 1.2}, 1.0}});
  Tree& tree = h.tree;
  std::vector<Vec3>& position = h.position;
  int v = h.Add({0, 0, 0}, Tree::kRoot), at8 = -1;
  for (int k = 1; k <= 40; ++k)
  {
    v = h.Add({0.5 * k, 0, 0}, v);
    at8 = k == 16 ? v : at8;
  }
  const int parentEnd = v;
  int spur = at8;
  for (int k = 1; k <= 10; ++k)
    spur = h.Add({8 + 0.36 * k, 0, 0.18 * k}, spur);
  ASSERT_LT(h.query.WallDistance(position[spur]), 0.3);
  const Tree pruned = PruneSpurs(tree, position, h.query);
  EXPECT_FALSE(pruned.Contains(spur));
  EXPECT_TRUE(pruned.Contains(parentEnd));
  EXPECT_EQ(pruned.Size(), tree.Size() - 10);
  // With the factor of 3 it stays: neither rule calls it a spur.
  EXPECT_EQ(PruneSpurs(tree, position, h.query, 3.0).Size(), tree.Size());
}

TEST(SpurPruning, OfAGrooveAndAShortEndAtOneJunctionTheGrooveGoes)
{
  // A tube along x (radius 2, 0..30 mm) whose axis, rooted at x = 1, reaches x = 26 and forks there: a
  // short end on to the cap (x = 28.5, within 5 balls of the fork: a spur by its length) and a groove
  // running back up the tube 0.66 mm off its axis to x = 6, where its leaf lies in the ball of the axis
  // (the groove rule). Both are spurs, and the fork has nothing else: the groove goes, the tube's end stays.
  HandTree h({{{0, 0, 0}, {30, 0, 0}, 2.0}});
  Tree& tree = h.tree;
  std::vector<Vec3>& position = h.position;
  int v = h.Add({1, 0, 0}, Tree::kRoot);
  for (int k = 1; k <= 50; ++k)
    v = h.Add({1 + 0.5 * k, 0, 0}, v);
  const int fork = v; // x = 26
  int cap = fork;
  for (int k = 1; k <= 5; ++k)
    cap = h.Add({26 + 0.5 * k, 0, 0}, cap);
  int groove = fork;
  for (int k = 1; k <= 40; ++k)
    groove = h.Add({26 - 0.5 * k, std::min(0.66, 0.1 * k), 0}, groove);
  const Tree pruned = PruneSpurs(tree, position, h.query);
  EXPECT_TRUE(pruned.Contains(cap));
  EXPECT_FALSE(pruned.Contains(groove));
  EXPECT_EQ(pruned.Size(), tree.Size() - 40);
}
