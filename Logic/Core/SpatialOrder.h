// SPDX-License-Identifier: AGPL-3.0-or-later
// Tets renumbered along a Morton (Z-order) curve of their centroids, so that tets near in space are
// near in memory: the graph, Dijkstra, walks and nearest-node searches then touch few cache lines
// per step, and keep doing so as meshes grow (TetGen's order loses locality with size).
#pragma once

#include "Types.h"

namespace medialabc {

/// Reorders mesh.tets and mesh.neighbors (remapped) by the Morton code of each tet's centroid on a
/// 2^10 grid per axis over the mesh's bounding box, ties kept in the old order. Points keep their
/// ids. O(T) (a radix sort).
void SortTetsSpatially(TetMesh& mesh);

} // namespace medialabc
