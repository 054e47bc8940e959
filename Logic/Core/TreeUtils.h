// SPDX-License-Identifier: AGPL-3.0-or-later
// Traversal helpers shared by the tree stages: children lists and parent-before-child order.
#pragma once

#include "Types.h"

namespace medialabc {

/// Children of every node in CSR form: children of n are child[offset[n] .. offset[n+1]).
struct Children
{
  std::vector<int> offset;
  std::vector<int> child;
  int Count(int n) const { return offset[n + 1] - offset[n]; }
  const int* begin(int n) const { return child.data() + offset[n]; }
  const int* end(int n) const { return child.data() + offset[n + 1]; }
};

Children BuildChildren(const Tree& tree);

/// The nodes the tree contains, in increasing id order.
std::vector<int> Members(const Tree& tree);

/// Nodes of the tree, every parent before its children (breadth first from the roots, roots in id order).
std::vector<int> TopDownOrder(const Tree& tree, const Children& children);

/// Path length from the root to every node along the tree (0 for absent nodes).
std::vector<double> Depths(const Tree& tree, const std::vector<double>& linkLength);

/// Tree degree: the parent link plus the child links.
int Degree(const Tree& tree, const Children& children, int n);

} // namespace medialabc
