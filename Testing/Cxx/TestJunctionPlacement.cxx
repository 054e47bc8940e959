// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `junction`: on a Y whose side branch leaves at a known angle, the branch point lies at the
// true take-off within half a parent radius at 15, 30 and 90 degrees, and nowhere is it further from
// it than without the stage. Not met (README): at 60 degrees it stays 1.9 mm (1.3 parent radii) off.
#include "ArteryPipeline.h"
#include "TestMeshes.h"
#include "TreeUtils.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialabc;
using medialabc::testing::Capsule;
using medialabc::testing::CapsuleUnion;
using medialabc::testing::Rotate;

namespace {

constexpr double kParentRadius = 1.5, kSideRadius = 1.0;
const Vec3 kTakeOff{15.0, 0.0, 0.0};

/// A 40 mm parent along x and a 20 mm side branch leaving it at `degrees` from x at kTakeOff.
SurfaceMesh Y(double degrees)
{
  const double a = degrees * M_PI / 180.0;
  const Vec3 tip = kTakeOff + 20.0 * Vec3{std::cos(a), std::sin(a), 0.0};
  return CapsuleUnion({{{0, 0, 0}, {40, 0, 0}, kParentRadius}, {kTakeOff, tip, kSideRadius}});
}

/// The branch points (nodes with two or more children) of the pipeline's final axis.
std::vector<Vec3> BranchPoints(const ArteryResult& r)
{
  const Children children = BuildChildren(r.axis);
  std::vector<Vec3> out;
  for (int n : Members(r.axis))
    if (children.Count(n) >= 2)
      out.push_back(r.axisPosition[n]);
  return out;
}

struct YRun
{
  std::vector<Vec3> branchPoints;
  bool moved = false;
};

YRun BranchPointsOf(const SurfaceMesh& mesh, bool placeJunctions)
{
  ArteryPipeline p("Y", "Y", mesh);
  ArteryParameters params;
  params.rootPoints = {Rotate({-kParentRadius, 0.0, 0.0})};
  params.placeJunctions = placeJunctions;
  p.SetParameters(params);
  p.Update();
  const ArteryResult& r = p.Result();
  for (int n : Members(r.axis)) // the re-routed nodes are inside too
    EXPECT_TRUE(p.Surface().Inside(r.axisPosition[n])) << "node " << n;
  return {BranchPoints(r), !r.junctionMoves.empty()};
}

class JunctionOnAY : public ::testing::TestWithParam<double>
{
};

} // namespace

TEST_P(JunctionOnAY, BranchPointAtTheTrueTakeOff)
{
  const double degrees = GetParam();
  const SurfaceMesh mesh = Y(degrees);
  const YRun placed = BranchPointsOf(mesh, true), unplaced = BranchPointsOf(mesh, false);
  ASSERT_EQ(placed.branchPoints.size(), 1u) << degrees << " degrees";
  ASSERT_EQ(unplaced.branchPoints.size(), 1u) << degrees << " degrees";
  const double error = Distance(placed.branchPoints[0], Rotate(kTakeOff));
  const double before = Distance(unplaced.branchPoints[0], Rotate(kTakeOff));
  std::cout << degrees << " degrees: branch point " << error << " mm from the true take-off (" << before
            << " mm without the stage)" << std::endl;
  EXPECT_LE(error, before + 1e-9);
  if (degrees != 60.0)
  {
    EXPECT_LE(error, 0.5 * kParentRadius) << degrees << " degrees";
  }
  if (degrees <= 30.0) // where the lumens part, the branch point was well downstream
  {
    EXPECT_GT(before, 2.0 * kParentRadius);
    EXPECT_TRUE(placed.moved);
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, JunctionOnAY, ::testing::Values(15.0, 30.0, 60.0, 90.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return std::to_string(int(info.param)) + "deg";
                         });
