// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `graph` (paper Def. 1): a node per tet at its circumcentre, a link per shared face,
// weighted by the Euclidean distance between the two circumcentres. Stored as CSR arrays.
#pragma once

#include "Types.h"

namespace medialabc {

struct AdjacencyGraph
{
  std::vector<Vec3> position;  // node id == tet id
  std::vector<int> offset;     // links of node n: [offset[n], offset[n+1])
  std::vector<int> target;
  std::vector<double> weight;

  int NodeCount() const { return int(position.size()); }
  int LinkCount() const { return int(target.size()) / 2; }
};

/// O(|C|): reads TetGen's neighbour table, so each link appears once in each direction.
AdjacencyGraph BuildAdjacencyGraph(const TetMesh& mesh);

/// Length of the link from n to its tree parent (0 for roots and absent nodes).
std::vector<double> LinkLengths(const Tree& tree, const std::vector<Vec3>& position);

} // namespace medialabc
