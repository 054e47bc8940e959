// SPDX-License-Identifier: AGPL-3.0-or-later
// Straight-line walks through a tetrahedral mesh from tet to neighbouring tet: where a ray leaves
// the mesh, and whether a segment stays inside it. A CDT fills exactly the inside of its closed
// surface, so the first boundary face a walk reaches is the first surface hit; the walk visits
// only the tets the line crosses (a few dozen across an artery) where a search of the surface's
// AABB tree costs a hundred times more per ray. Used by `outrageous` and `recenter`.
#pragma once

#include "Types.h"

namespace medialabc {

struct WalkResult
{
  static constexpr int kLeft = -1;   // the line reached a boundary face: it leaves the mesh at `distance`
  static constexpr int kFailed = -2; // the walk could not be completed (degenerate tets, rounding)
  int tet = kFailed;                 // the tet the walk ended in, or kLeft / kFailed
  double distance = 0.0;             // how far along the line the walk got
};

/// Walks from `p`, which must lie in tet `start`, along the unit direction `d` for at most
/// `length` mm. Ends in the tet holding p + length d, or at the boundary face where the line
/// leaves the mesh first, or fails after `maxSteps` tets (callers then ask the AABB tree).
/// O(tets crossed); const, safe to call from several threads.
WalkResult Walk(const TetMesh& mesh, int start, const Vec3& p, const Vec3& d, double length, int maxSteps = 4096);

/// The tet holding `p`, found by walking from the centroid of tet `hint` to p; kLeft when that
/// straight line leaves the mesh first (p may still be inside a non-convex mesh), kFailed when
/// the walk fails.
int LocateTet(const TetMesh& mesh, int hint, const Vec3& p);

/// Walks the segment a-b starting in tet `start`, which holds a: the tet holding b when the
/// segment stays inside the mesh, kLeft when it crosses the boundary, kFailed when the walk fails.
int WalkSegment(const TetMesh& mesh, int start, const Vec3& a, const Vec3& b);

} // namespace medialabc
