// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `junction`'s trace of a side branch through the lumen it shares with its parent: on a Y whose
// side branch leaves at 15 degrees (answer known: its axis is a straight line), the lobe's centres lie on
// the side branch's axis (from a start off it), back from where the lumens part to near where the lobe sinks into the parent.
// On a plain tube there is no lobe, and nothing is traced; a step out through the wall ends the trace.
#include "MergedLumenTrace.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace medialabc;
using medialabc::testing::CapsuleUnion;
using medialabc::testing::Rotate;

namespace {

Vec3 Direction(const Vec3& v) { return Rotate(v) - Rotate({0, 0, 0}); }

} // namespace

TEST(MergedLumenTrace, FollowsTheSideBranchsAxisBackFromTheParting)
{
  const double parentRadius = 1.5, sideRadius = 1.0, a = 15.0 * M_PI / 180.0;
  const Vec3 takeOff{15.0, 0.0, 0.0}, along{std::cos(a), std::sin(a), 0.0};
  const SurfaceMesh mesh = CapsuleUnion({{{0, 0, 0}, {40, 0, 0}, parentRadius}, {takeOff, takeOff + 20.0 * along, sideRadius}});
  const SurfaceQuery surface(mesh);
  // The lumens part where the axes are parentRadius + sideRadius apart; the lobe stands out of the parent's
  // lumen while they are more than sqrt(parentRadius^2 - sideRadius^2) = 1.12 mm apart (4.3 mm from the take-off).
  const double parting = (parentRadius + sideRadius) / std::sin(a);
  // Started 0.15 mm off the side branch's axis and 3 degrees off its direction, as a fitted parting may be.
  const double off = 3.0 * M_PI / 180.0;
  const Vec3 back{-std::cos(a + off), -std::sin(a + off), 0.0};
  const std::vector<Vec3> centres = TraceMergedSide(Rotate(takeOff + parting * along + Vec3{0, 0, 0.15}), Direction(back),
                                                    sideRadius, {Rotate({0, 0, 0}), Rotate({40, 0, 0})}, surface);
  ASSERT_FALSE(centres.empty());
  double worst = 0.0, nearest = parting;
  for (const Vec3& c : centres)
  {
    const Vec3 q = c - Rotate(takeOff);
    const double s = Dot(q, Direction(along));
    worst = std::max(worst, Norm(q - s * Direction(along)));
    nearest = std::min(nearest, s);
  }
  std::cout << centres.size() << " centres, from " << parting << " back to " << nearest
            << " mm from the take-off, at most " << worst << " mm off the side branch's axis" << std::endl;
  EXPECT_LE(worst, 0.1 * sideRadius);
  EXPECT_LE(nearest, 0.75 * parting); // traced well into the merged lumen
  EXPECT_GE(nearest, 4.0);            // and no further than the lobe stands out
}

TEST(MergedLumenTrace, NoLobeOnAPlainTube)
{
  const SurfaceMesh mesh = CapsuleUnion({{{0, 0, 0}, {40, 0, 0}, 1.5}});
  const SurfaceQuery surface(mesh);
  // A start 1.2 mm off the axis, as if a 0.5 mm side branch parted there: the climb runs to the tube's
  // axis, no lobe.
  EXPECT_TRUE(TraceMergedSide(Rotate({20, 1.2, 0}), Direction({-1, 0, 0}), 0.5, {Rotate({0, 0, 0}), Rotate({40, 0, 0})}, surface)
                .empty());
}

TEST(MergedLumenTrace, AStepOutOfTheLumenEndsTheTrace)
{
  // Heading through the wall: the first step lands outside, where the wall distance grows without bound
  // (a climb from there ran away; varied seed 2's LCA remeshed at --density 0.5 hung so).
  const SurfaceMesh mesh = CapsuleUnion({{{0, 0, 0}, {40, 0, 0}, 1.5}});
  const SurfaceQuery surface(mesh);
  EXPECT_TRUE(TraceMergedSide(Rotate({20, 1.2, 0}), Direction({0, 1, 0}), 1.0, {Rotate({0, 0, 0}), Rotate({40, 0, 0})}, surface)
                .empty());
}
