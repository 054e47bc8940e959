// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `shave` (paper §4.2, Appendix A, Alg. 3): hairy node shaving by path contributions.
#pragma once

#include "Types.h"

#include <optional>

namespace medialabc {

/// The Appendix A profile: leaves in Q^Shave order (non-increasing root path length, ties by id)
/// and, for each, delta_i = Dist_{i-1} - Dist_i. `dist[0]` is Dist_0; dist[i] is Dist_i.
struct HairContributions
{
  std::vector<int> leaf;
  std::vector<double> delta;
  std::vector<double> dist;
  double MeanDelta() const;
};

/// O(|N| log |N|) (the sort): when pi_i joins T_{i-1}, each new link lowers the lambda of every leaf
/// below it by the link length, so delta_i = sum over the new links of length x leaves below.
/// `linkLength[n]` is the length of the link from n to its parent.
HairContributions ComputeHairContributions(const Tree& tree, const std::vector<double>& linkLength);

/// T^Shaved: the roots and the root paths of the leaves whose delta_i >= deltaMin, and of every root
/// that would keep no leaf (a deltaMin above every delta_i) the trunk: its deepest leaf's path. O(|N|).
Tree ShaveHairs(const Tree& tree, const HairContributions& contributions, double deltaMin);

} // namespace medialabc
