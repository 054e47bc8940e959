// SPDX-License-Identifier: AGPL-3.0-or-later
// The medial axis on tubes whose answer is known: a straight tube, a Y, a T with two roots.
#include "ArteryPipeline.h"
#include "TestMeshes.h"
#include "TreeUtils.h"

#include <gtest/gtest.h>

using namespace medialabc;
using medialabc::testing::Capsule;
using medialabc::testing::CapsuleUnion;
using medialabc::testing::Rotate;

namespace {

/// Tree invariants every medial axis must satisfy.
void ExpectValidAxis(const ArteryPipeline& p)
{
  const ArteryResult& r = p.Result();
  const int n = int(r.axis.parent.size());
  for (int v = 0; v < n; ++v)
  {
    if (!r.axis.Contains(v))
      continue;
    int steps = 0, u = v;
    while (r.axis.parent[u] >= 0 && steps <= n)
    {
      u = r.axis.parent[u];
      ASSERT_TRUE(r.axis.Contains(u)) << "node " << v << " hangs from an absent node";
      ++steps;
    }
    ASSERT_LE(steps, n) << "cycle through node " << v;
    EXPECT_NE(std::find(r.rootNodes.begin(), r.rootNodes.end(), u), r.rootNodes.end())
      << "node " << v << " is not connected to a root";
    EXPECT_TRUE(p.Surface().Inside(r.axisPosition[v])) << "axis node " << v << " lies outside the artery";
    if (r.axis.parent[v] >= 0)
    {
      EXPECT_FALSE(p.Surface().Crosses(r.axisPosition[r.axis.parent[v]], r.axisPosition[v]))
        << "the link into node " << v << " leaves the artery";
    }
  }
}

int EndPoints(const Tree& axis)
{
  const Children c = BuildChildren(axis);
  int ends = 0;
  for (int v = 0; v < int(axis.parent.size()); ++v)
    ends += axis.Contains(v) && Degree(axis, c, v) == 1;
  return ends;
}

std::unique_ptr<ArteryPipeline> RunPipeline(const std::vector<Capsule>& capsules, const std::vector<Vec3>& roots)
{
  auto p = std::make_unique<ArteryPipeline>("test", "test.stl", CapsuleUnion(capsules));
  ArteryParameters params;
  for (const Vec3& r : roots)
    params.rootPoints.push_back(Rotate(r));
  p->SetParameters(params);
  p->Update();
  return p;
}

/// Largest distance from the axis nodes to the segment a-b (unrotated frame), divided by `radius`.
double MaxOffAxis(const ArteryPipeline& p, const std::vector<int>& nodes, Vec3 a, Vec3 b)
{
  a = Rotate(a);
  b = Rotate(b);
  double worst = 0;
  for (int v : nodes)
  {
    const Vec3& q = p.Result().axisPosition[v];
    const Vec3 ab = b - a;
    const double t = std::clamp(Dot(q - a, ab) / Dot(ab, ab), 0.0, 1.0);
    worst = std::max(worst, Distance(q, a + t * ab));
  }
  return worst;
}

} // namespace

TEST(MedialAxis, StraightTubeIsOneSegment)
{
  const auto p = RunPipeline({{{0, 0, 0}, {40, 0, 0}, 1.5}}, {{-1.5, 0, 0}});
  ExpectValidAxis(*p);
  const ArteryResult& r = p->Result();
  ASSERT_EQ(r.segments.Count(), 1);
  EXPECT_EQ(EndPoints(r.axis), 2);
  // Nodes of the middle of the tube sit on its axis (caps and tips are rounded, so skip them).
  std::vector<int> middle;
  for (int v : r.segments.nodes[0])
  {
    const Vec3 q = r.axisPosition[v] - Rotate({0, 0, 0});
    const double along = Dot(q, Rotate({1, 0, 0}));
    if (along > 3 && along < 37)
      middle.push_back(v);
  }
  ASSERT_GT(middle.size(), 20u);
  EXPECT_LT(MaxOffAxis(*p, middle, {0, 0, 0}, {40, 0, 0}) / 1.5, 0.15);
}

TEST(MedialAxis, YTubeIsThreeSegments)
{
  const auto p = RunPipeline({{{0, 0, 0}, {40, 0, 0}, 1.5}, {{20, 0, 0}, {35, 20, 0}, 1.0}}, {{-1.5, 0, 0}});
  ExpectValidAxis(*p);
  const ArteryResult& r = p->Result();
  ASSERT_EQ(r.segments.Count(), 3);
  EXPECT_EQ(EndPoints(r.axis), 3);
  EXPECT_EQ(r.segments.parent, (std::vector<int>{-1, 0, 0}));
  // The junction of a union's medial axis lies where the branch's wall leaves the parent's, within
  // about the parent's diameter of the capsules' meeting point.
  const Vec3 junction = r.axisPosition[r.segments.nodes[0].back()];
  EXPECT_LT(Distance(junction, Rotate({20, 0, 0})), 3.0);
}

TEST(MedialAxis, TwoRootsOnOneSurfaceGiveAForest)
{
  // One surface, roots at both ends of a straight tube: two trees meeting nowhere.
  const auto p = RunPipeline({{{0, 0, 0}, {40, 0, 0}, 1.5}}, {{-1.5, 0, 0}, {41.5, 0, 0}});
  ExpectValidAxis(*p);
  const ArteryResult& r = p->Result();
  EXPECT_EQ(r.rootNodes.size(), 2u);
  int rootSegments = 0;
  for (int s = 0; s < r.segments.Count(); ++s)
    rootSegments += r.segments.parent[s] < 0;
  EXPECT_EQ(rootSegments, 2);
}

TEST(MedialAxis, ThresholdChangesRerunOnlyLaterStages)
{
  auto p = RunPipeline({{{0, 0, 0}, {40, 0, 0}, 1.5}, {{20, 0, 0}, {35, 20, 0}, 1.0}}, {{-1.5, 0, 0}});
  ArteryParameters params = p->Parameters();
  const double autoDelta = p->Result().deltaMin;
  params.deltaMin = autoDelta * 2;
  p->SetParameters(params);
  p->Update();
  EXPECT_FALSE(p->Record(Stage::Cdt).ran);
  EXPECT_FALSE(p->Record(Stage::Graph).ran);
  EXPECT_FALSE(p->Record(Stage::Backward).ran);
  EXPECT_TRUE(p->Record(Stage::Shave).ran);
  EXPECT_TRUE(p->Record(Stage::SegmentAxis).ran);
  EXPECT_DOUBLE_EQ(p->Result().deltaMin, autoDelta * 2);

  params.thetaMaxDegrees = 30.0;
  p->SetParameters(params);
  p->Update();
  EXPECT_FALSE(p->Record(Stage::Shave).ran);
  EXPECT_TRUE(p->Record(Stage::Straighten).ran);
  EXPECT_DOUBLE_EQ(p->Result().thetaMax, 30.0);
  ExpectValidAxis(*p);

  // The incremental re-run (recenter reuses the ray casts of unchanged chains) gives exactly what a
  // fresh run with the same thresholds gives.
  auto fresh = std::make_unique<ArteryPipeline>("test", "test.stl",
                                                CapsuleUnion({{{0, 0, 0}, {40, 0, 0}, 1.5}, {{20, 0, 0}, {35, 20, 0}, 1.0}}));
  fresh->SetParameters(params);
  fresh->Update();
  ASSERT_EQ(fresh->Result().axis.parent, p->Result().axis.parent);
  for (std::size_t n = 0; n < p->Result().axis.parent.size(); ++n)
  {
    if (p->Result().axis.Contains(int(n)))
    {
      EXPECT_EQ(fresh->Result().axisPosition[n], p->Result().axisPosition[n]) << n;
      EXPECT_EQ(fresh->Result().radius[n], p->Result().radius[n]) << n;
    }
  }
}

TEST(MedialAxis, SmallerThetaMaxNeverKeepsMoreNodes)
{
  auto p = RunPipeline({{{0, 0, 0}, {40, 0, 0}, 1.5}, {{20, 0, 0}, {35, 20, 0}, 1.0}}, {{-1.5, 0, 0}});
  ArteryParameters params = p->Parameters();
  params.prune = false;
  std::size_t previous = std::numeric_limits<std::size_t>::max();
  for (double theta : {180.0, 90.0, 45.0, 20.0, 5.0})
  {
    params.thetaMaxDegrees = theta;
    p->SetParameters(params);
    p->Update();
    EXPECT_LE(p->Result().straightened.Size(), previous) << theta;
    previous = p->Result().straightened.Size();
  }
}

TEST(MedialAxis, RootFarFromTheArteryIsRefused)
{
  ArteryPipeline p("test", "tube.stl", CapsuleUnion({{{0, 0, 0}, {40, 0, 0}, 1.5}}));
  ArteryParameters params;
  params.rootPoints = {Rotate({20, 30, 0})};
  p.SetParameters(params);
  try
  {
    p.Update();
    FAIL() << "a root 28.5 mm from the wall was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("tube.stl: root point"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mm from the artery"), std::string::npos) << e.what();
  }
}
