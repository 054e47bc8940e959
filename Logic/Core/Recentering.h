// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `recenter` (an addition to the paper, switchable): move each chain node of the medial axis
// to the centre of the artery's cross-section through it. Circumcentres of a CDT scatter around
// the axis by a fraction of the local edge length; the cross-section centre does not.
#pragma once

#include "SurfaceQuery.h"
#include "Types.h"

namespace medialabc {

struct RecenterOptions
{
  int rays = 8;           // rays per cross-section
  int iterations = 1;     // re-estimate tangents after each move
  int tangentReach = 3;   // tangent from the nodes this many steps up and down the chain
  int smoothing = 2;      // passes of 1-2-1 averaging along each chain after centring
};

/// New positions for the nodes of `tree` (others copied). A node moves by less than its wall
/// distance, so it stays inside the artery. Junctions and roots keep their places. O(|N| rays log F).
std::vector<Vec3> Recenter(const Tree& tree, const std::vector<Vec3>& position, const SurfaceQuery& surface,
                           const RecenterOptions& options = {});

} // namespace medialabc
