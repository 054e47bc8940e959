// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `prune`: a terminal branch that stays within 3 wall distances of its junction is a spur and
// goes; a real side branch, and the parent, stay.
#include "MeshCheck.h"
#include "SpurPruning.h"
#include "TestMeshes.h"
#include "TreeUtils.h"

#include <gtest/gtest.h>

using namespace medialabc;
using medialabc::testing::CapsuleUnion;
using medialabc::testing::Rotate;

TEST(PruneSpurs, ASpurGoesASideBranchStays)
{
  // A parent along x (radius 1.5, 0..30 mm) with a side branch (radius 1) along y from x = 20.
  MeshDiagnostics d;
  const SurfaceMesh surface = CleanMesh(CapsuleUnion({{{0, 0, 0}, {30, 0, 0}, 1.5}, {{20, 0, 0}, {20, 12, 0}, 1.0}}), d);
  const SurfaceQuery query(surface);
  Tree tree;
  std::vector<Vec3> position;
  auto add = [&](const Vec3& p, int parent) {
    position.push_back(Rotate(p));
    tree.parent.push_back(parent);
    return int(position.size()) - 1;
  };
  int v = add({0, 0, 0}, Tree::kRoot), at8 = -1, at20 = -1;
  for (int k = 1; k <= 60; ++k) // the parent every 0.5 mm
  {
    v = add({0.5 * k, 0, 0}, v);
    at8 = k == 16 ? v : at8;
    at20 = k == 40 ? v : at20;
  }
  const int parentEnd = v;
  int s = at20; // the side branch every 0.5 mm up to 11.5 mm
  for (int k = 1; k <= 23; ++k)
    s = add({20, 0.5 * k, 0}, s);
  const int sideEnd = s;
  int spur = at8; // a spur: 1 mm toward the wall of the 1.5 mm parent at x = 8
  for (int k = 1; k <= 2; ++k)
    spur = add({8, 0, 0.5 * k}, spur);
  const Tree pruned = PruneSpurs(tree, position, query, 3.0);
  EXPECT_FALSE(pruned.Contains(spur));
  EXPECT_FALSE(pruned.Contains(spur - 1));
  EXPECT_TRUE(pruned.Contains(sideEnd));
  EXPECT_TRUE(pruned.Contains(parentEnd));
  EXPECT_EQ(pruned.Size(), tree.Size() - 2);
  // With a factor too small to call anything a spur, nothing goes.
  EXPECT_EQ(PruneSpurs(tree, position, query, 0.1).Size(), tree.Size());
}
