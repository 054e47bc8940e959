// SPDX-License-Identifier: AGPL-3.0-or-later
// The `--repair` of stage `check`: a hole is filled, a stray piece dropped, each change said in words.
#include "MeshCheck.h"
#include "MeshRepair.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialabc;
using medialabc::testing::CapsuleUnion;

TEST(MeshRepair, FillsAHoleAndDropsAStrayComponent)
{
  const SurfaceMesh tube = CapsuleUnion({{{0, 0, 0}, {10, 0, 0}, 1.5}});
  MeshDiagnostics whole;
  const SurfaceMesh clean = CleanMesh(tube, whole);
  whole = Diagnose(clean, whole);
  ASSERT_TRUE(whole.IsClosedManifold());
  // Three neighbouring faces cut out (a hole), and a far-away triangle added (a second component).
  SurfaceMesh broken = clean;
  broken.triangles.erase(broken.triangles.begin() + 100, broken.triangles.begin() + 103);
  const int base = int(broken.points.size());
  broken.points.insert(broken.points.end(), {{50, 50, 50}, {51, 50, 50}, {50, 51, 50}});
  broken.triangles.push_back({base, base + 1, base + 2});
  MeshDiagnostics before;
  before = Diagnose(CleanMesh(broken, before), before);
  EXPECT_GT(before.boundaryEdges, 0);
  EXPECT_EQ(before.components, 2);

  std::vector<std::string> report;
  const SurfaceMesh repaired = RepairMesh(broken, RepairOptions{}, report);
  MeshDiagnostics after;
  after = Diagnose(CleanMesh(repaired, after), after);
  EXPECT_TRUE(after.IsClosedManifold());
  EXPECT_EQ(after.components, 1);
  EXPECT_NEAR(std::abs(after.volume / whole.volume), 1.0, 0.01); // the patch restores the volume (orientation: `check`)
  bool saidHole = false, saidComponent = false;
  for (const std::string& line : report)
  {
    saidHole = saidHole || line.find("hole") != std::string::npos;
    saidComponent = saidComponent || line.find("component") != std::string::npos;
  }
  EXPECT_TRUE(saidHole && saidComponent) << ::testing::PrintToString(report);
}
