// SPDX-License-Identifier: AGPL-3.0-or-later
// Nearest medial-axis node of a point: CGAL's k-d tree, built once, O(log N) per query.
#pragma once

#include "Types.h"

#include <memory>

namespace medialabc {

class NodeLocator
{
public:
  /// Indexes the points position[ids[k]]; Nearest returns such an id.
  NodeLocator(const std::vector<Vec3>& position, const std::vector<int>& ids);
  ~NodeLocator();
  NodeLocator(const NodeLocator&) = delete;
  NodeLocator& operator=(const NodeLocator&) = delete;

  int Nearest(const Vec3& q) const; // -1 when there are no points
  std::vector<int> Nearest(const std::vector<Vec3>& queries) const;
  /// The k nearest ids, nearest first.
  std::vector<int> NearestK(const Vec3& q, int k) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace medialabc
