// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `forward` (paper Alg. 1, lines 1-6): the shortest-path forest of the adjacency graph
// from the root node(s), and the root node nearest a picked point.
#pragma once

#include "AdjacencyGraph.h"
#include "SurfaceQuery.h"
#include "Types.h"

namespace medialabc {

struct ForwardTree
{
  Tree tree;                  // every node reachable from a root is in it
  std::vector<double> dist;   // path length from the nearest root, mm (inf when unreachable)
};

/// Multi-source Dijkstra, O(|L| + |N| log |N|). Several roots give a forest, one tree per root.
ForwardTree ForwardDijkstra(const AdjacencyGraph& graph, const std::vector<int>& roots);

/// The root node for a point the user picked on the wall near the ostium or inside the lumen:
/// among the nodes inside the surface whose ball (centre = node, radius = its tet's circumradius,
/// which for a Delaunay tet of surface vertices approximates the inscribed ball) reaches within
/// `tolerance` mm of the point, the one with the largest ball, i.e. the axis of the vessel at the
/// picked spot; if no ball reaches it, the nearest inside node.
/// Throws Error when the point is more than `maxDistance` mm from the surface.
int FindRootNode(const AdjacencyGraph& graph, const TetMesh& tets, const SurfaceQuery& surface, const Vec3& picked,
                 const std::string& file, double maxDistance = 5.0, double tolerance = 0.5);

} // namespace medialabc
