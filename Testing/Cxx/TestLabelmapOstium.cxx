// SPDX-License-Identifier: AGPL-3.0-or-later
// FindOstium (Logic/LabelmapOstium) on small labelmaps whose answer is known: a block of aorta and tubes
// leaving it, on an oblique, anisotropic grid.
#include "LabelmapOstium.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialabc;

namespace {

/// 30 x 20 x 20 voxels, the aorta (label 4) at i < 10; voxel (i, j, k) at LPS origin + M (i, j, k) with
/// M = a rotation about z by 30 degrees times diag(0.4, 0.5, 0.6).
Labelmap AortaBlock(int layers = 1)
{
  Labelmap map;
  map.dims = {30, 20, 20};
  map.layers = layers;
  map.labels.assign(std::size_t(30 * 20 * 20) * std::size_t(layers), 0);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  map.indexToLPS = {c * 0.4, -s * 0.5, 0, 10, s * 0.4, c * 0.5, 0, -20, 0, 0, 0.6, 5, 0, 0, 0, 1};
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 10; ++i)
        map.labels[((std::size_t(k) * 20 + j) * 30 + i) * std::size_t(layers)] = 4;
  return map;
}

/// A tube of label `label` in `layer` along +i from i = `from` to 28, around (j, k), radius 2 voxels.
void Tube(Labelmap& map, int from, int j0, int k0, int label, int layer = 0)
{
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = from; i < 29; ++i)
        if ((j - j0) * (j - j0) + (k - k0) * (k - k0) <= 4)
          map.labels[((std::size_t(k) * 20 + j) * 30 + i) * std::size_t(map.layers) + std::size_t(layer)] = label;
}

Vec3 ToLPS(const Labelmap& map, double i, double j, double k)
{
  const auto& m = map.indexToLPS;
  return {m[0] * i + m[1] * j + m[2] * k + m[3], m[4] * i + m[5] * j + m[6] * k + m[7], m[8] * i + m[9] * j + m[10] * k + m[11]};
}

void ExpectNear(const Vec3& a, const Vec3& b, double tolerance)
{
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(a[c], b[c], tolerance) << "coordinate " << c;
}

TEST(LabelmapOstium, CentreOfTheVoxelsTouchingTheAortaInLPS)
{
  Labelmap map = AortaBlock();
  Tube(map, 10, 8, 12, 1);
  const Ostium o = FindOstium(map, {1, 0}, {4, 0}, "1", "4");
  EXPECT_EQ(o.pieces, 1);
  EXPECT_EQ(o.contactVoxels, 13); // the tube's first slice: 13 voxels within 2 of its axis
  ExpectNear(o.point, ToLPS(map, 10, 8, 12), 1e-9);
  EXPECT_TRUE(o.warnings.empty());
}

TEST(LabelmapOstium, SeveralPlacesTakeTheLargestWithAWarning)
{
  Labelmap map = AortaBlock();
  Tube(map, 10, 5, 5, 1);
  Tube(map, 10, 14, 14, 1);
  for (int k = 13; k <= 15; ++k) // a third, thinner contact: a single column
    map.labels[(std::size_t(k) * 20 + 2) * 30 + 10] = 1;
  map.labels[(std::size_t(14) * 20 + 14) * 30 + 10] = 0; // the second tube's contact one voxel smaller
  const Ostium o = FindOstium(map, {1, 0}, {4, 0}, "LCA", "Aorta");
  EXPECT_EQ(o.pieces, 3);
  EXPECT_EQ(o.contactVoxels, 13);
  ExpectNear(o.point, ToLPS(map, 10, 5, 5), 1e-9);
  ASSERT_EQ(o.warnings.size(), 1u);
  EXPECT_NE(o.warnings[0].find("touches the aorta in 3 places"), std::string::npos) << o.warnings[0];
}

TEST(LabelmapOstium, OverlappingLayersTouchInTheSameVoxel)
{
  Labelmap map = AortaBlock(2); // the aorta in layer 0, the artery in layer 1 overlapping it by 2 voxels
  for (std::size_t v = 0; v < map.labels.size(); v += 2)
    if (map.labels[v] == 4)
      map.labels[v] = 0;
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 12; ++i)
        map.labels[((std::size_t(k) * 20 + j) * 30 + i) * 2] = 4;
  Tube(map, 10, 10, 10, 7, 1);
  const Ostium o = FindOstium(map, {7, 1}, {4, 0}, "Artery", "Aorta");
  EXPECT_EQ(o.contactVoxels, 3 * 13); // i = 10, 11 inside the aorta, 12 beside it
  ExpectNear(o.point, ToLPS(map, 11, 10, 10), 1e-9);
}

TEST(LabelmapOstium, RefusesAnArteryApartFromTheAortaAndTheAortaAsArtery)
{
  Labelmap map = AortaBlock();
  Tube(map, 12, 10, 10, 1); // a gap of two voxels
  try
  {
    FindOstium(map, {1, 0}, {4, 0}, "1", "4");
    FAIL() << "no contact accepted";
  }
  catch (const Error& e)
  {
    EXPECT_STREQ(e.what(), "label 1 does not touch the aorta's label 4: give this artery's root point instead");
  }
  EXPECT_THROW(FindOstium(map, {4, 0}, {4, 0}, "4", "Aorta"), Error);
}

} // namespace
