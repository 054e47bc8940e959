// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `recenter`: on a straight tube the chain nodes end on its axis, nearer than the
// circumcentres they start from, and inside the tube.
#include "ArteryPipeline.h"
#include "TestMeshes.h"
#include "TreeUtils.h"

#include <gtest/gtest.h>

#include <iostream>

using namespace medialabc;
using medialabc::testing::CapsuleUnion;
using medialabc::testing::Rotate;

namespace {

struct OffAxis
{
  double mean = 0.0, max = 0.0;
  bool inside = true;
};

/// How far from the tube's axis the nodes 3..37 mm along it lie, after `recenter` or not.
OffAxis Measure(bool recenter)
{
  // Coarse and decimated, as CT meshes are: circumcentres scatter by a fraction of the edge length.
  ArteryPipeline p("tube", "tube", CapsuleUnion({{{0, 0, 0}, {40, 0, 0}, 1.5}}, 0.3, 0.9));
  ArteryParameters params;
  params.rootPoints = {Rotate({-1.5, 0, 0})};
  params.recenter = recenter;
  p.SetParameters(params);
  p.Update();
  const ArteryResult& r = p.Result();
  const Vec3 o = Rotate({0, 0, 0}), x = Rotate({1, 0, 0});
  OffAxis out;
  int count = 0;
  for (int n : Members(r.pruned))
  {
    const Vec3 q = r.centred[n] - o;
    const double along = Dot(q, x);
    out.inside = out.inside && p.Surface().Inside(r.centred[n]);
    if (along > 3 && along < 37)
    {
      const double d = Norm(q - along * x);
      out.mean += d, out.max = std::max(out.max, d), ++count;
    }
  }
  out.mean /= double(std::max(count, 1));
  return out;
}

} // namespace

TEST(Recentering, ChainNodesEndOnTheTubesAxis)
{
  const OffAxis before = Measure(false), after = Measure(true);
  std::cout << "off the axis: mean " << before.mean << ", max " << before.max << " mm as circumcentres; mean "
            << after.mean << ", max " << after.max << " mm recentred" << std::endl;
  EXPECT_TRUE(after.inside);
  EXPECT_LT(after.max, 0.05 * 1.5);
  EXPECT_LT(after.mean, 0.75 * before.mean); // measured: 0.56 of it
}
