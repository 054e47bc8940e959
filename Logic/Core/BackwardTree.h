// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `backward` (paper Alg. 1, lines 7-14; Def. 4-6): the backward shortest path tree.
#pragma once

#include "AdjacencyGraph.h"
#include "ForwardTree.h"

namespace medialabc {

/// Takes the leaves of the forward tree longest forward path first and joins each, by its shortest
/// path in the graph, to the tree grown so far (initially the roots). Each search stops at the
/// first tree node it settles and resets only the entries it touched, so the pass costs about
/// the total size of the explored neighbourhoods, not |N| per leaf.
Tree BackwardDijkstra(const AdjacencyGraph& graph, const ForwardTree& forward);

/// Leaves of the forward tree ordered by non-increasing forward path length (ties by id): Q^FWD.
std::vector<int> ForwardLeafQueue(const ForwardTree& forward);

} // namespace medialabc
