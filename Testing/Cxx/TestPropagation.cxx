// SPDX-License-Identifier: AGPL-3.0-or-later
// The paper's assignment heuristic (§5.2): regions grow from their seed cells, then boundary cells
// go to the Euclidean-closer segment until stable.
#include "Propagation.h"
#include "Tetrahedralization.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace medialabc;
using medialabc::testing::TetStrip;

TEST(Propagation, GrowThenHandBoundaryCellsToTheCloserSegment)
{
  const TetMesh strip = TetStrip();
  // Node 0 (segment 0) seeded in tet 0 but lying at tet 15's centre; node 1 (segment 1) in tet 19.
  const std::vector<Vec3> position{TetCentroid(strip, 15), TetCentroid(strip, 19)};
  const std::vector<int> assigned = PropagateAssignment(strip, {{0, 0}, {19, 1}}, position, {0, 1});
  ASSERT_EQ(assigned.size(), 20u);
  // Growth alone splits the strip in the middle; resolution moves the boundary to halfway between
  // the nodes (x = 18.5 mm): tets 0-16 to node 0, 17-19 to node 1.
  for (int k = 0; k < 20; ++k)
    EXPECT_EQ(assigned[k], k <= 16 ? 0 : 1) << "tet " << k;
  // Without resolution passes the growth's split stays.
  const std::vector<int> grown = PropagateAssignment(strip, {{0, 0}, {19, 1}}, position, {0, 1}, 0);
  for (int k = 0; k < 20; ++k)
    EXPECT_EQ(grown[k], k < 10 ? 0 : 1) << "tet " << k;
}
