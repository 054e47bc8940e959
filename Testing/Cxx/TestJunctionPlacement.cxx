// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `junction`: on a Y whose side branch leaves at a known angle, the branch point lies at the
// true take-off within half a parent radius at every angle from 15 to 90 degrees (at 60-80 degrees the
// parent's axis detours into the side branch's mouth, 1.5-1.9 mm off without the stage).
// The same on Ys with wide side branches (0.65-0.76 of the parent's radius, 35 to 90 degrees).
// On a symmetric Y (20 and 30 degrees between the daughters) both follow their own axes (d/r <= 0.1).
#include "ArteryPipeline.h"
#include "TestMeshes.h"
#include "TreeUtils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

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

/// The pipeline run on a Y rooted at its parent's start.
std::unique_ptr<ArteryPipeline> RunY(const SurfaceMesh& mesh, bool placeJunctions)
{
  auto p = std::make_unique<ArteryPipeline>("Y", "Y", mesh);
  ArteryParameters params;
  params.rootPoints = {Rotate({-kParentRadius, 0.0, 0.0})};
  params.placeJunctions = placeJunctions;
  p->SetParameters(params);
  p->Update();
  return p;
}

YRun BranchPointsOf(const SurfaceMesh& mesh, bool placeJunctions)
{
  const std::unique_ptr<ArteryPipeline> run = RunY(mesh, placeJunctions);
  const ArteryPipeline& p = *run;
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
  EXPECT_LE(error, 0.5 * kParentRadius) << degrees << " degrees";
  if (degrees <= 30.0) // where the lumens part, the branch point was well downstream
  {
    EXPECT_GT(before, 2.0 * kParentRadius);
    EXPECT_TRUE(placed.moved);
  }
}

INSTANTIATE_TEST_SUITE_P(Angles, JunctionOnAY, ::testing::Values(15.0, 25.0, 30.0, 35.0, 45.0, 60.0, 70.0, 75.0, 80.0, 90.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return std::to_string(int(info.param)) + "deg";
                         });

namespace {

/// Distance from p to the axis's links (each node to its parent).
double DistanceToAxis(const ArteryResult& r, const Vec3& p)
{
  double best = std::numeric_limits<double>::infinity();
  for (int n : Members(r.axis))
  {
    const int q = r.axis.parent[n];
    const Vec3 &a = r.axisPosition[n], &b = q >= 0 ? r.axisPosition[q] : r.axisPosition[n];
    const Vec3 ab = b - a;
    const double t = Dot(ab, ab) > 0 ? std::clamp(Dot(p - a, ab) / Dot(ab, ab), 0.0, 1.0) : 0.0;
    best = std::min(best, Distance(p, a + t * ab));
  }
  return best;
}

/// The worst d/r along both daughters of a symmetric Y (from 1.5 radii past the take-off on), and its
/// branch points: each daughter leaves the parent at `degrees` on either side.
std::pair<double, std::vector<Vec3>> SymmetricY(double degrees, bool placeJunctions)
{
  const double a = degrees * M_PI / 180.0, r = 1.0;
  const Vec3 tips[2] = {kTakeOff + 25.0 * Vec3{std::cos(a), std::sin(a), 0.0},
                        kTakeOff + 25.0 * Vec3{std::cos(a), -std::sin(a), 0.0}};
  const SurfaceMesh mesh = CapsuleUnion({{{0, 0, 0}, kTakeOff, kParentRadius}, {kTakeOff, tips[0], r}, {kTakeOff, tips[1], r}});
  const std::unique_ptr<ArteryPipeline> run = RunY(mesh, placeJunctions);
  const ArteryPipeline& p = *run;
  double worst = 0.0;
  for (const Vec3& tip : tips)
    for (double s = 1.5 * r; s < 25.0 - 2.0 * r; s += 0.25)
      worst = std::max(worst, DistanceToAxis(p.Result(), Rotate(kTakeOff + (s / 25.0) * (tip - kTakeOff))) / r);
  return {worst, BranchPoints(p.Result())};
}

} // namespace

// A near-symmetric acute Y (issue 13): both daughters' axes ran through the merged lumen between them;
// `junction` re-routes the continuing daughter too, so both leave from the true take-off.
TEST(JunctionOnASymmetricY, BothDaughtersFollowTheirOwnAxes)
{
  for (double degrees : {10.0, 15.0})
  {
    const auto [placed, points] = SymmetricY(degrees, true);
    const auto [unplaced, before] = SymmetricY(degrees, false);
    std::cout << 2 * degrees << " degrees between the daughters: worst d/r " << placed << " (" << unplaced
              << " without the stage)" << std::endl;
    EXPECT_LT(placed, 0.5 * unplaced) << degrees;
    EXPECT_LE(placed, 0.1) << degrees; // 0.26-0.28 when only the side daughter is re-routed
    ASSERT_FALSE(points.empty());
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& b : points)
      nearest = std::min(nearest, Distance(b, Rotate(kTakeOff)));
    EXPECT_LE(nearest, 0.5 * kParentRadius) << degrees;
  }
}

// A side branch's direction (`tangentFromRadii`..`tangentToRadii`): the tangent at the parting of a quadratic fitted
// over 0.5-6 radii past it (a radius of 1 mm here), on a chain along a circle of radius 20 mm (answer
// known), where a line fitted over the first 3 mm would be 4.3 degrees off.
TEST(JunctionTangentAtParting, OnACircleArc)
{
  const double bend = 20.0;
  std::vector<Vec3> position;
  std::vector<int> chain;
  for (int k = 0; k <= 80; ++k) // 8 mm of arc, 0.1 mm apart, from the parting at (0, 0, 0) heading +x
  {
    const double a = 0.1 * k / bend;
    position.push_back(Rotate({bend * std::sin(a), bend * (1.0 - std::cos(a)), 0.0}));
    chain.push_back(k);
  }
  Vec3 point, back;
  ASSERT_TRUE(TangentAtParting(chain, 0, 0.5, 6.0, position, point, back));
  EXPECT_LT(Distance(point, Rotate({0, 0, 0})), 0.02);
  const Vec3 truth = Rotate({-1.0, 0.0, 0.0}) - Rotate({0, 0, 0}); // back up the chain
  EXPECT_LT(std::acos(std::min(1.0, Dot(back, truth))) * 180.0 / M_PI, 0.5);
  std::cout << "tangent at the parting: " << Distance(point, Rotate({0, 0, 0})) << " mm, " << std::acos(std::min(1.0, Dot(back, truth))) * 180.0 / M_PI << " degrees off" << std::endl;
  // Fewer than six nodes in the window: no fit.
  EXPECT_FALSE(TangentAtParting(chain, 76, 0.5, 6.0, position, point, back));
}

// A take-off met on a parent's axis that bends toward the side branch's mouth downstream (`RayToPath`,
// answer known): the parent along x, bending 1.35 mm toward the side branch and 0.285 mm up around x = 5;
// the side branch's axis at 18 degrees, traced back from x = 7, passing 0.285 mm above the true take-off at
// the origin and about 0.26 mm from the bend. The closest approach alone is the bend, 5 mm downstream;
// within a slack of 0.1 mm (a tenth of a 1 mm side radius) the approach farthest back is the take-off.
// Past the slack (the take-off 0.6 mm off) the closest stands.
TEST(JunctionRayToPath, TheApproachFarthestBackWithinTheSlack)
{
  const double a = 18.0 * M_PI / 180.0;
  std::vector<Vec3> position;
  std::vector<int> path;
  for (int k = 0; k <= 300; ++k) // x from -10 to 20 mm, 0.1 mm apart
  {
    const double x = -10.0 + 0.1 * k, bend = std::exp(-(x - 5.0) * (x - 5.0) / 0.36);
    position.push_back({x, 1.35 * bend, 0.285 * bend});
    path.push_back(k);
  }
  const Vec3 back{-std::cos(a), -std::sin(a), 0.0};
  const auto from = [&](double above) { return Vec3{7.0, 7.0 * std::tan(a), above}; };
  const Approach closest = RayToPath(from(0.285), back, path, position);
  EXPECT_GT(closest.point[0], 4.0);
  EXPECT_LT(closest.distance, 0.27);
  const Approach farthest = RayToPath(from(0.285), back, path, position, nullptr, 0.1);
  EXPECT_LT(Norm(farthest.point), 0.1);
  EXPECT_NEAR(farthest.distance, 0.285, 0.005);
  EXPECT_EQ(farthest.index, 100); // the node at the origin
  const Approach offTheAxis = RayToPath(from(0.6), back, path, position, nullptr, 0.1);
  EXPECT_GT(offTheAxis.point[0], 4.0);
  std::cout << "closest " << closest.distance << " mm at x = " << closest.point[0] << "; farthest back within 0.1 mm "
            << farthest.distance << " mm at x = " << farthest.point[0] << std::endl;
}

// A ray that runs nearly along the parent's axis (3 degrees off) over a path that wiggles 0.15 mm: the crests
// 2 mm apart are local closest approaches, each with a rise above the slack between, the one at x = 3 within
// the slack of the closest (x = 5). The ray does not cross the path there: the closest stands.
TEST(JunctionRayToPath, TheClosestWhereTheRayRunsAlongThePath)
{
  const double a = 3.0 * M_PI / 180.0;
  std::vector<Vec3> position;
  std::vector<int> path;
  for (int k = 0; k <= 300; ++k)
  {
    const double x = -10.0 + 0.1 * k;
    position.push_back({x, 0.0, 0.15 * std::cos(M_PI * (x - 5.0))});
    path.push_back(k);
  }
  const Vec3 from{9.0, 4.0 * std::tan(a), 0.2}, back{-std::cos(a), -std::sin(a), 0.0};
  const Approach closest = RayToPath(from, back, path, position, nullptr, 0.1);
  EXPECT_NEAR(closest.point[0], 5.0, 0.05);
  EXPECT_NEAR(closest.distance, 0.05, 0.005);
}

namespace {

/// A Y whose side branch is wide (0.65-0.76 of the parent's radius), as a diagonal or a marginal off a
/// 1.84 mm LAD or LCX: (degrees, side radius).
class JunctionOnAWideY : public ::testing::TestWithParam<std::pair<double, double>>
{
};

} // namespace

TEST_P(JunctionOnAWideY, BranchPointAtTheTrueTakeOff)
{
  const auto [degrees, side] = GetParam();
  const double parentRadius = 1.84, a = degrees * M_PI / 180.0;
  const Vec3 tip = kTakeOff + 20.0 * Vec3{std::cos(a), std::sin(a), 0.0};
  const SurfaceMesh mesh = CapsuleUnion({{{0, 0, 0}, {40, 0, 0}, parentRadius}, {kTakeOff, tip, side}});
  const YRun placed = BranchPointsOf(mesh, true);
  ASSERT_EQ(placed.branchPoints.size(), 1u);
  const double error = Distance(placed.branchPoints[0], Rotate(kTakeOff));
  std::cout << degrees << " degrees, side radius " << side << ": branch point " << error << " mm from the true take-off"
            << std::endl;
  EXPECT_LE(error, 0.5 * parentRadius);
}

// 43 degrees at 1.2 mm: the parent's axis detoured 2 mm into the side branch's mouth on balls too wide to dip
// (1.52 mm off before the chord rule); 55 degrees at 1.2 and 1.4 mm: the continuation's line, along the
// parent's axis, met it anywhere (1.22 and 1.32 mm off before it went to the side branch's take-off).
INSTANTIATE_TEST_SUITE_P(AnglesAndRadii, JunctionOnAWideY,
                         ::testing::Values(std::pair{35.0, 1.4}, std::pair{43.0, 1.2}, std::pair{45.0, 1.4},
                                           std::pair{55.0, 1.2}, std::pair{55.0, 1.4}, std::pair{65.0, 1.2},
                                           std::pair{75.0, 1.4}, std::pair{90.0, 1.2}),
                         [](const ::testing::TestParamInfo<std::pair<double, double>>& info) {
                           return std::to_string(int(info.param.first)) + "deg_side" +
                                  std::to_string(int(std::lround(10.0 * info.param.second)));
                         });
