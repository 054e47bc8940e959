// SPDX-License-Identifier: AGPL-3.0-or-later
// The optional repair of stage `check` (`--repair`): what CT-derived meshes need before a CDT.
// Every change is reported in words; nothing is repaired silently.
#pragma once

#include "Types.h"

#include <string>
#include <vector>

namespace medialabc {

struct RepairOptions
{
  int maxHoleEdges = 400;    // holes with more boundary edges stay open (then the mesh is refused)
};

/// Orients the triangle soup consistently (splitting non-manifold vertices and edges apart, CGAL's
/// polygon-soup repair), keeps the largest connected component, fills every hole up to
/// `maxHoleEdges` edges (CGAL's triangulate_refine_and_fair_hole) and removes the self-intersections
/// (CGAL's experimental remove_self_intersections). `report` receives one line per change.
SurfaceMesh RepairMesh(const SurfaceMesh& mesh, const RepairOptions& options, std::vector<std::string>& report);

} // namespace medialabc
