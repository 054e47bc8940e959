// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `segment-artery` (paper §5.2): assign each artery tet to a medial-axis node.
#pragma once

#include "AxisSegmentation.h"
#include "NearestUpdate.h"
#include "Types.h"

namespace medialabc {

/// Exact CA-SEG-OPT: each tet goes to the axis node nearest its centre of mass (k-d tree,
/// O(|C| log |N|)). Returns the node id per tet. With `update`, the answer follows its last one for
/// the same tets, comparing only with nodes that moved or are new (see NearestAssignment::Assign).
std::vector<int> AssignTetsToNearestNode(const TetMesh& mesh, const std::vector<int>& axisNodes,
                                         const std::vector<Vec3>& position, NearestAssignment* update = nullptr);

/// Nearest axis node of each query point (same k-d tree), used for surface faces and obstruction points.
std::vector<int> NearestNodes(const std::vector<Vec3>& queries, const std::vector<int>& axisNodes,
                              const std::vector<Vec3>& position);

/// Per surface triangle: the tet that owns it as a boundary face (TetGen keeps the input vertex ids
/// with switch Y), -1 if none.
std::vector<int> BoundaryFaceTets(const TetMesh& mesh, const SurfaceMesh& surface);

} // namespace medialabc
