// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `prune`, on a surface with a handle: a loop the backward pass cut where its fronts met (mid-trunk)
// is opened at its narrowest vessel instead; one cut there already stays there.
#include "LoopRecut.h"
#include "MeshCheck.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace medialabc;
using medialabc::testing::CapsuleUnion;
using medialabc::testing::Rotate;

namespace {

/// A trunk along x (radius 1.5, 0..30 mm), branches up from x = 10 (A) and x = 20 (B) (radius 1.2) to
/// y = 12, where a connecting vessel (radius 0.5) joins them: one loop, trunk 10..20 -> B -> connector
/// -> A. Axis trees are built on it by hand, nodes every 0.5 mm (turned by Rotate, as the surface).
struct Loop
{
  Loop() : surface(Clean()), query(surface) {}
  static SurfaceMesh Clean()
  {
    MeshDiagnostics d;
    return CleanMesh(CapsuleUnion({{{0, 0, 0}, {30, 0, 0}, 1.5},
                                   {{10, 0, 0}, {10, 12, 0}, 1.2},
                                   {{20, 0, 0}, {20, 12, 0}, 1.2},
                                   {{10, 12, 0}, {20, 12, 0}, 0.5}}),
                     d);
  }
  /// Nodes from `from` (excluded) to `to` every 0.5 mm, hanging one from the other from `parent`: the last.
  int Chain(const Vec3& from, const Vec3& to, int parent, std::vector<int>* ids = nullptr)
  {
    const int n = int(std::lround(Distance(from, to) / 0.5));
    for (int k = 1; k <= n; ++k)
    {
      position.push_back(Rotate(from + (double(k) / n) * (to - from)));
      tree.parent.push_back(parent);
      parent = int(position.size()) - 1;
      if (ids)
        ids->push_back(parent);
    }
    return parent;
  }
  int Root(const Vec3& p)
  {
    position.push_back(Rotate(p));
    tree.parent.push_back(Tree::kRoot);
    trunk.push_back(0);
    return 0;
  }
  int At(const Vec3& p) const
  {
    for (int v = 0; v < int(position.size()); ++v)
      if (Distance(position[v], Rotate(p)) < 1e-9)
        return v;
    return -1;
  }
  /// The tree RecutLoops makes of `tree`, and its cuts.
  Tree Recut(std::vector<Vec3>& cuts) const
  {
    return RecutLoops(tree, position, [&](int v) { return query.WallDistance(position[v]); }, query, &cuts);
  }
  /// Whether the trunk's end reaches the root along the trunk alone.
  bool TrunkWhole(const Tree& t) const
  {
    int v = At({30, 0, 0});
    for (std::size_t steps = 0; t.parent[v] >= 0 && steps < t.parent.size(); v = t.parent[v], ++steps)
      if (std::find(trunk.begin(), trunk.end(), t.parent[v]) == trunk.end())
        return false;
    return t.parent[v] == Tree::kRoot && v == 0;
  }
  bool OnConnector(const Vec3& p) const
  {
    return std::any_of(connector.begin(), connector.end(), [&](int c) { return position[c] == p; });
  }

  SurfaceMesh surface;
  SurfaceQuery query;
  Tree tree;
  std::vector<Vec3> position;
  std::vector<int> trunk, connector;
};

} // namespace

TEST(LoopRecut, ACutMidTrunkMovesToTheConnectingVessel)
{
  // As the backward pass may leave it: the whole loop reached round from A, the trunk cut between 14.5
  // and 15 (the leaf at 14.5 ends against the node at 15).
  Loop l;
  l.Root({0, 0, 0});
  l.Chain({0, 0, 0}, {10, 0, 0}, 0, &l.trunk);
  const int at10 = l.At({10, 0, 0});
  l.Chain({10, 0, 0}, {14.5, 0, 0}, at10, &l.trunk);
  const int a = l.Chain({10, 0, 0}, {10, 12, 0}, at10);
  const int c = l.Chain({10, 12, 0}, {20, 12, 0}, a, &l.connector);
  const int b = l.Chain({20, 12, 0}, {20, 0.5, 0}, c);
  const int at20 = l.Chain({20, 0.5, 0}, {20, 0, 0}, b, &l.trunk);
  l.Chain({20, 0, 0}, {30, 0, 0}, at20, &l.trunk);
  l.Chain({20, 0, 0}, {15, 0, 0}, at20, &l.trunk);
  ASSERT_FALSE(l.TrunkWhole(l.tree));
  std::vector<Vec3> cuts;
  const Tree out = l.Recut(cuts);
  EXPECT_TRUE(l.TrunkWhole(out));
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_TRUE(l.OnConnector(cuts[0]));
  int roots = 0;
  for (int p : out.parent)
  {
    EXPECT_NE(p, Tree::kAbsent);
    roots += p == Tree::kRoot;
  }
  EXPECT_EQ(roots, 1);
}

TEST(LoopRecut, ACutOnTheConnectingVesselStaysThere)
{
  // The trunk whole, A and B up from it, the connector cut between 15 and 15.5.
  Loop l;
  l.Root({0, 0, 0});
  l.Chain({0, 0, 0}, {30, 0, 0}, 0, &l.trunk);
  l.Chain({10, 12, 0}, {15, 12, 0}, l.Chain({10, 0, 0}, {10, 12, 0}, l.At({10, 0, 0})), &l.connector);
  l.Chain({20, 12, 0}, {15.5, 12, 0}, l.Chain({20, 0, 0}, {20, 12, 0}, l.At({20, 0, 0})), &l.connector);
  ASSERT_TRUE(l.TrunkWhole(l.tree));
  std::vector<Vec3> cuts;
  const Tree out = l.Recut(cuts);
  EXPECT_TRUE(l.TrunkWhole(out));
  for (const Vec3& cut : cuts) // it may move along the connector, whose wall distances differ a little
    EXPECT_TRUE(l.OnConnector(cut));
}

TEST(LoopRecut, ATreeStaysAsItIs)
{
  // The connector not on the axis: A and B end at its two ends, 10 mm apart, no leaf against another part.
  Loop l;
  l.Root({0, 0, 0});
  l.Chain({0, 0, 0}, {30, 0, 0}, 0, &l.trunk);
  l.Chain({10, 0, 0}, {10, 12, 0}, l.At({10, 0, 0}));
  l.Chain({20, 0, 0}, {20, 12, 0}, l.At({20, 0, 0}));
  std::vector<Vec3> cuts;
  EXPECT_EQ(l.Recut(cuts).parent, l.tree.parent);
  EXPECT_TRUE(cuts.empty());
}
