// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `outrageous` (§4.1): no kept node outside, no kept link through the wall, one tree per root,
// and a side branch leaving at an acute angle survives its crotch (its nodes past the crotch are not
// all dropped with the first one there).
#include "ArteryPipeline.h"
#include "TestMeshes.h"
#include "TreeUtils.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialabc;
using medialabc::testing::CapsuleUnion;
using medialabc::testing::Rotate;

TEST(OutrageousRemoval, AnAcuteSideBranchSurvivesItsCrotch)
{
  // A 40 mm parent (radius 1.5) and a 20 mm side branch (radius 1) leaving it at 15 degrees.
  const double a = 15.0 * M_PI / 180.0;
  const Vec3 takeOff{15, 0, 0}, tip = takeOff + 20.0 * Vec3{std::cos(a), std::sin(a), 0.0};
  ArteryPipeline p("Y15", "Y15", CapsuleUnion({{{0, 0, 0}, {40, 0, 0}, 1.5}, {takeOff, tip, 1.0}}));
  ArteryParameters params;
  params.rootPoints = {Rotate({-1.5, 0, 0})};
  p.SetParameters(params);
  p.Update();
  const ArteryResult& r = p.Result();
  const Tree& t = r.outrageous;
  ASSERT_GT(t.Size(), 0u);
  double nearestToTip = 1e9;
  for (int n : Members(t))
  {
    nearestToTip = std::min(nearestToTip, Distance(r.graph.position[n], Rotate(tip - 1.0 * Vec3{std::cos(a), std::sin(a), 0.0})));
    ASSERT_TRUE(p.Surface().Inside(r.graph.position[n])) << "node " << n << " outside";
    if (t.parent[n] >= 0)
    {
      ASSERT_TRUE(t.Contains(t.parent[n])) << "node " << n << " hangs from a dropped node";
      ASSERT_FALSE(p.Surface().Crosses(r.graph.position[t.parent[n]], r.graph.position[n])) << "link into " << n;
    }
  }
  // The side branch's last millimetre is still there (it used to be dropped from the crotch on).
  EXPECT_LT(nearestToTip, 0.5);
  // ...and so the finished axis has both ends.
  int ends = 0;
  const Children children = BuildChildren(r.axis);
  for (int n : Members(r.axis))
    ends += r.axis.parent[n] >= 0 && children.Count(n) == 0;
  EXPECT_EQ(ends, 2);
}
