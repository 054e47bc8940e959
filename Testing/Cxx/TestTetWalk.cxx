// SPDX-License-Identifier: AGPL-3.0-or-later
// Walks through a CDT against the answers they replace: where a ray leaves a cube (known), and on
// a Y-shaped tube (not convex) the AABB tree's first ray hit, inside test and segment test. Also the
// CDT's boundary faces matched to the surface triangles, and its tets' spatial order.
#include "ArterySegmentation.h"
#include "SpatialOrder.h"
#include "SurfaceQuery.h"
#include "TestMeshes.h"
#include "TetWalk.h"
#include "Tetrahedralization.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace medialabc;
using medialabc::testing::Capsule;
using medialabc::testing::CapsuleUnion;

namespace {

SurfaceMesh Cube()
{
  SurfaceMesh s;
  for (int i = 0; i < 8; ++i)
    s.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  // Two outward triangles per face.
  s.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return s;
}

/// A uniformly random point of tet t.
Vec3 PointIn(const TetMesh& mesh, int t, std::mt19937& rng)
{
  std::exponential_distribution<double> e(1.0);
  double w[4], sum = 0;
  for (double& x : w)
    sum += x = e(rng);
  Vec3 p{0, 0, 0};
  for (int k = 0; k < 4; ++k)
    p = p + (w[k] / sum) * mesh.points[mesh.tets[t][k]];
  return p;
}

Vec3 Direction(std::mt19937& rng)
{
  std::normal_distribution<double> g(0.0, 1.0);
  const Vec3 d{g(rng), g(rng), g(rng)};
  return (1.0 / Norm(d)) * d;
}

/// Whether p lies in tet t, up to a relative tolerance.
bool InTet(const TetMesh& mesh, int t, const Vec3& p)
{
  const auto& v = mesh.tets[t];
  const double volume = TetVolume(mesh, t);
  double sum = 0;
  for (int k = 0; k < 4; ++k)
  {
    std::array<Vec3, 4> q;
    for (int j = 0; j < 4; ++j)
      q[j] = j == k ? p : mesh.points[v[j]];
    sum += TetVolume(q[0], q[1], q[2], q[3]);
  }
  return sum <= volume * (1 + 1e-6) + 1e-12;
}

struct YTube
{
  SurfaceMesh surface = CapsuleUnion({{{0, 0, 0}, {0, 0, 6}, 1.0}, {{0, 0, 6}, {3, 0, 10}, 0.8}, {{0, 0, 6}, {-3, 0, 10}, 0.8}});
  TetMesh tets = ConstrainedDelaunay(surface, "y.stl");
  SurfaceQuery query{surface};
};

} // namespace

TEST(TetWalk, RayFromTheCubeCentreLeavesHalfAnEdgeAway)
{
  const TetMesh mesh = ConstrainedDelaunay(Cube(), "cube.stl");
  const Vec3 centre{0.5, 0.5, 0.5};
  int holder = -1;
  for (int t = 0; t < int(mesh.tets.size()) && holder < 0; ++t)
    holder = LocateTet(mesh, t, centre);
  ASSERT_GE(holder, 0);
  EXPECT_TRUE(InTet(mesh, holder, centre));
  const Vec3 d = (1.0 / std::sqrt(3.0)) * Vec3{1, 1, 1};
  for (const auto& [dir, expected] : std::vector<std::pair<Vec3, double>>{
         {{1, 0, 0}, 0.5}, {{0, -1, 0}, 0.5}, {{0, 0, 1}, 0.5}, {d, 0.5 * std::sqrt(3.0)}, {{0.6, 0.8, 0}, 0.625}})
  {
    const WalkResult w = Walk(mesh, holder, centre, dir, 1e9);
    EXPECT_EQ(w.tet, WalkResult::kLeft);
    EXPECT_NEAR(w.distance, expected, 1e-12);
  }
  // A segment that ends inside ends in the tet holding its end; one that reaches out leaves.
  const int end = WalkSegment(mesh, holder, centre, {0.9, 0.1, 0.2});
  ASSERT_GE(end, 0);
  EXPECT_TRUE(InTet(mesh, end, {0.9, 0.1, 0.2}));
  EXPECT_EQ(WalkSegment(mesh, holder, centre, {1.2, 0.5, 0.5}), WalkResult::kLeft);
}

TEST(TetWalk, RaysLeaveWhereTheAABBTreeHitsFirst)
{
  const YTube y;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> tet(0, int(y.tets.tets.size()) - 1);
  int failed = 0;
  for (int i = 0; i < 3000; ++i)
  {
    const int t = tet(rng);
    const Vec3 p = PointIn(y.tets, t, rng), d = Direction(rng);
    const WalkResult w = Walk(y.tets, t, p, d, 1e9);
    if (w.tet == WalkResult::kFailed)
    {
      ++failed;
      continue;
    }
    ASSERT_EQ(w.tet, WalkResult::kLeft);
    const auto hit = y.query.RayHit(p, d);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(w.distance, *hit, 1e-9) << "ray " << i;
  }
  EXPECT_LE(failed, 3); // rounding may stop a walk; callers then ask the AABB tree
}

TEST(TetWalk, SegmentsStayInsideExactlyWhereTheAABBTreeSaysSo)
{
  const YTube y;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> tet(0, int(y.tets.tets.size()) - 1);
  std::uniform_real_distribution<double> box(-4.0, 11.0);
  int inside = 0, left = 0, failed = 0;
  for (int i = 0; i < 3000; ++i)
  {
    const int t = tet(rng);
    const Vec3 a = PointIn(y.tets, t, rng);
    // Half the ends near a (mostly inside), half anywhere in the box (mostly outside or across a fork).
    const Vec3 b = i % 2 ? a + 0.7 * Direction(rng) : Vec3{box(rng) * 0.4, box(rng) * 0.3, box(rng)};
    const int end = WalkSegment(y.tets, t, a, b);
    if (end == WalkResult::kFailed)
    {
      ++failed;
      continue;
    }
    const bool stays = y.query.Inside(b) && !y.query.Crosses(a, b);
    ASSERT_EQ(end >= 0, stays) << "segment " << i;
    if (end >= 0)
    {
      EXPECT_TRUE(InTet(y.tets, end, b)) << "segment " << i;
      ++inside;
    }
    else
      ++left;
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(left, 500);
  EXPECT_LE(failed, 3);
}

TEST(TetWalk, LocateFindsTheHolderOrSaysTheLineLeft)
{
  const YTube y;
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> tet(0, int(y.tets.tets.size()) - 1);
  int located = 0;
  for (int i = 0; i < 2000; ++i)
  {
    const int hint = tet(rng), holder = tet(rng);
    const Vec3 p = PointIn(y.tets, holder, rng);
    const int found = LocateTet(y.tets, hint, p);
    if (found >= 0)
    {
      EXPECT_TRUE(InTet(y.tets, found, p)) << "point " << i;
      ++located;
    }
    else if (found == WalkResult::kLeft) // only where the straight line from the hint crosses the wall
    {
      EXPECT_TRUE(y.query.Crosses(TetCentroid(y.tets, hint), p)) << "point " << i;
    }
  }
  EXPECT_GT(located, 1000);
}

TEST(TetWalk, EverySurfaceTriangleGetsTheTetWhoseBoundaryFaceItIs)
{
  const YTube y;
  const std::vector<int> owner = BoundaryFaceTets(y.tets, y.surface);
  ASSERT_EQ(owner.size(), y.surface.triangles.size());
  int boundaryFaces = 0;
  for (const auto& n : y.tets.neighbors)
    for (int nb : n)
      boundaryFaces += nb < 0;
  EXPECT_EQ(boundaryFaces, int(y.surface.triangles.size())); // switch Y: the surface is kept as it is
  std::vector<char> taken(y.tets.tets.size() * 4, 0);
  for (std::size_t i = 0; i < owner.size(); ++i)
  {
    ASSERT_GE(owner[i], 0) << "triangle " << i;
    std::array<int, 3> f = y.surface.triangles[i];
    std::sort(f.begin(), f.end());
    int matches = 0;
    for (int k = 0; k < 4; ++k)
    {
      const auto& v = y.tets.tets[owner[i]];
      std::array<int, 3> g{v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4]};
      std::sort(g.begin(), g.end());
      if (g == f && y.tets.neighbors[owner[i]][k] < 0)
      {
        ++matches;
        EXPECT_FALSE(taken[4 * owner[i] + k]) << "two triangles on one tet face";
        taken[4 * owner[i] + k] = 1;
      }
    }
    EXPECT_EQ(matches, 1) << "triangle " << i;
  }
}

TEST(SpatialOrder, ReorderingKeepsEveryTetAndItsNeighboursAndPutsNearTetsNear)
{
  const YTube y;
  TetMesh shuffled = y.tets;
  // Undo any order: a fixed random permutation, neighbours remapped.
  std::vector<int> perm(shuffled.tets.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(5));
  for (std::size_t t = 0; t < perm.size(); ++t)
  {
    shuffled.tets[perm[t]] = y.tets.tets[t];
    for (int k = 0; k < 4; ++k)
      shuffled.neighbors[perm[t]][k] = y.tets.neighbors[t][k] < 0 ? -1 : perm[y.tets.neighbors[t][k]];
  }
  TetMesh sorted = shuffled;
  SortTetsSpatially(sorted);

  auto key = [](std::array<int, 4> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  std::vector<std::array<int, 4>> before, after;
  for (const auto& v : y.tets.tets)
    before.push_back(key(v));
  for (const auto& v : sorted.tets)
    after.push_back(key(v));
  std::sort(before.begin(), before.end());
  std::sort(after.begin(), after.end());
  EXPECT_EQ(before, after);
  // Neighbours still share the face opposite the vertex they are listed at.
  for (std::size_t t = 0; t < sorted.tets.size(); ++t)
    for (int k = 0; k < 4; ++k)
    {
      const int nb = sorted.neighbors[t][k];
      if (nb < 0)
        continue;
      int shared = 0;
      for (int j = 0; j < 4; ++j)
        if (j != k)
          shared += std::count(sorted.tets[nb].begin(), sorted.tets[nb].end(), sorted.tets[t][j]) > 0;
      EXPECT_EQ(shared, 3) << "tet " << t << " face " << k;
      EXPECT_NE(std::find(sorted.neighbors[nb].begin(), sorted.neighbors[nb].end(), int(t)), sorted.neighbors[nb].end());
    }
  // Consecutive tets are near: far nearer on average than in the shuffled order.
  auto meanStep = [](const TetMesh& m) {
    double sum = 0;
    for (std::size_t t = 1; t < m.tets.size(); ++t)
      sum += Distance(TetCentroid(m, int(t) - 1), TetCentroid(m, int(t)));
    return sum / double(m.tets.size() - 1);
  };
  EXPECT_LT(meanStep(sorted), 0.2 * meanStep(shuffled));
}
