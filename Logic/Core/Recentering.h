// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `recenter` (an addition to the paper, switchable): move each chain node of the medial axis
// to the centre of the artery's cross-section through it. Circumcentres of a CDT scatter around
// the axis by a fraction of the local edge length; the cross-section centre does not.
#pragma once

#include "SurfaceQuery.h"
#include "Types.h"

#include <array>

namespace medialabc {

struct RecenterOptions
{
  int rays = 8;           // rays per cross-section
  int tangentReach = 3;   // tangent from the nodes this many steps up and down the chain
  int smoothing = 2;      // passes of 1-2-1 averaging along each chain after centring
};

/// The ray casting of each node depends only on the node and its two tangent nodes; while those
/// stay the same (a threshold change leaves most chains alone) the cast is reused, so an
/// interactive re-run casts rays only where the tree changed. Per graph node; valid for one graph.
struct RecenterCache
{
  std::vector<std::array<int, 2>> key; // tangent nodes (up, down) the entry was cast with; {-1,-1}: none
  std::vector<Vec3> centre;            // cross-section centre
  std::vector<double> clearance;       // wall distance left after moving there (0: keep the node)
  void Clear() { key.clear(); }
};

/// New positions for the nodes of `axis` (others copied): each chain node moves to the mean of the
/// wall hits of rays cast in its normal plane, then 1-2-1 smoothing passes run along the chains.
/// Tangents and chains are those of `shaved`, the tree `axis` was straightened and pruned from, so
/// the places do not depend on θ_max: a θ_max change only drops nodes. Every move is shorter than
/// the wall distance left, so nodes stay inside the artery. Junctions and roots keep their places.
/// The rays are walked through `tets`, the CDT of the graph (node n is tet n), O(tets crossed)
/// each; the AABB tree casts a ray where a walk fails. O(|N| rays) without a cache, O(changed
/// nodes) with one.
std::vector<Vec3> Recenter(const Tree& shaved, const Tree& axis, const std::vector<Vec3>& position,
                           const SurfaceQuery& surface, const TetMesh& tets, const RecenterOptions& options = {},
                           RecenterCache* cache = nullptr);

} // namespace medialabc
