// SPDX-License-Identifier: AGPL-3.0-or-later
// Nearest-site assignment kept up to date when the sites change (a threshold moved, the axis nodes
// with it): a point whose site is still there only needs comparing with the sites that are new.
#pragma once

#include "Types.h"

namespace medialabc {

class NearestAssignment
{
public:
  /// Each point's nearest site among position[ids[k]] (ties to the smaller id, as NodeLocator).
  /// After an earlier Assign for the same points, a point whose site is still a site at the same
  /// position is compared with the new sites only (those at no earlier site's position); the others
  /// search every site. Equals a fresh search but for exact ties between earlier sites, which may
  /// fall the other way when their ids changed. Call Clear() when the points change.
  const std::vector<int>& Assign(const std::vector<Vec3>& points, const std::vector<Vec3>& position,
                                 const std::vector<int>& ids);
  void Clear();

private:
  std::vector<Vec3> sitePosition_; // the last Assign's sites
  std::vector<int> site_;          // per point: its site then, an index into sitePosition_
  std::vector<int> result_;        // per point: its site's id
};

} // namespace medialabc
