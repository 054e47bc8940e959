// SPDX-License-Identifier: AGPL-3.0-or-later
// Small closed test surfaces with a known medial axis: unions of capsules, marching-cubed and
// decimated like a CT-derived mesh, in a rotated frame so no edge lies on a grid axis.
#pragma once

#include "AdjacencyGraph.h"
#include "Types.h"

#include <vector>

namespace medialabc::testing {

struct Capsule
{
  Vec3 a, b;
  double radius;
};

/// A rotation that puts no axis of the capsules on a coordinate axis (fixed, so tests repeat).
Vec3 Rotate(const Vec3& p);

/// Surface of the union of `capsules` (given in the unrotated frame; the mesh is rotated by Rotate),
/// voxel `h` mm, decimated by `reduction` (0..1).
SurfaceMesh CapsuleUnion(const std::vector<Capsule>& capsules, double h = 0.15, double reduction = 0.8);

/// A hand-made graph: nodes at `position`, an undirected link per (a, b, weight) edge.
struct Edge
{
  int a, b;
  double weight;
};
AdjacencyGraph GraphFromEdges(std::vector<Vec3> position, const std::vector<Edge>& edges);

/// The outward surface of a union of axis-aligned cubes of side `size` mm, cube (i, j, k) spanning
/// [i, i + 1] x [j, j + 1] x [k, k + 1] times `size`: two triangles per cube face not shared by two
/// cubes, one vertex per grid corner (so cubes meeting only along an edge make a non-manifold edge).
SurfaceMesh VoxelSurface(const std::vector<std::array<int, 3>>& cubes, double size = 1.0);

/// A strip of 20 tets along x, tet k on points k..k+3 (point i at (i, i mod 2, (i / 2) mod 2)), each
/// sharing a face with the next (neighbour opposite vertex 0 / vertex 3); the centre of mass of tet k
/// is (k + 1.5, 0.5, 0.5).
TetMesh TetStrip();

} // namespace medialabc::testing
