// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `segment-axis` (paper §5.1): split the medial axis at nodes of degree >= 3 and at user split points.
#pragma once

#include "Types.h"

namespace medialabc {

struct AxisSegments
{
  std::vector<std::vector<int>> nodes; // per segment, proximal to distal; a junction ends its parent and starts each child
  std::vector<int> parent;             // parent segment, -1 at a root
  std::vector<int> root;               // the root node each segment descends from
  std::vector<int> segmentOfNode;      // per node id: the segment it belongs to (a junction: the one it ends), -1 if absent
  int Count() const { return int(nodes.size()); }
};

/// Depth-first from the roots (in id order), so a parent segment always precedes its children.
/// `splitNodes` are extra nodes (degree 2) where a segment ends and its continuation starts. O(|N|).
AxisSegments SegmentAxis(const Tree& tree, const std::vector<int>& splitNodes = {});

} // namespace medialabc
