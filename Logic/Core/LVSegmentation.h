// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `segment-lv` (paper §5.3): assign every LV tet to a medial-axis node of all arteries together.
#pragma once

#include "Types.h"

namespace medialabc {

/// The paper's initial association: in DT(P), P = LV surface vertices and axis nodes (CGAL's
/// Delaunay_triangulation_3), each node walks its rings of Delaunay neighbours to the closest LV
/// vertex (one ring beyond the first that holds one), then takes the tet incident to that vertex
/// whose centre of mass is nearest. Returns (tet, node index) seeds for PropagateAssignment.
/// `lvSurfaceVertices` are ids into lv.points (TetGen keeps the surface vertex ids).
std::vector<std::pair<int, int>> InitialLVAssociation(const TetMesh& lv, const std::vector<int>& lvSurfaceVertices,
                                                      const std::vector<Vec3>& nodes);

} // namespace medialabc
