// SPDX-License-Identifier: AGPL-3.0-or-later
// The paper's assignment heuristic (§5.2, reused for the LV in §5.3): grow every node's region over
// the tet adjacency from its seed cell, then hand boundary cells to the Euclidean-closer segment.
#pragma once

#include "Types.h"

namespace medialabc {

/// `seeds[k]` = (tet, node): node k's initial cell. `position[node]` and `segment[node]` describe the
/// nodes. Propagation is breadth first from all seeds at once (one new cell per node per round, as
/// the paper's parallel growth); a cell the growth cannot reach (another component) stays -1.
/// Resolution: a cell next to a cell of another segment moves to that cell's node when that node is
/// closer to its centre of mass; repeated until stable (at most `maxPasses`). O(|C|) per pass.
std::vector<int> PropagateAssignment(const TetMesh& mesh, const std::vector<std::pair<int, int>>& seeds,
                                     const std::vector<Vec3>& position, const std::vector<int>& segment,
                                     int maxPasses = 50);

} // namespace medialabc
