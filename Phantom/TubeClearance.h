// SPDX-License-Identifier: AGPL-3.0-or-later
// Clearance between the tubes of the coronary trees (centerline points with radii): a tree whose tubes
// keep apart except at their junctions is meshed as intended. Internal to MedialABCPhantom.
#ifndef MEDIALABC_PHANTOM_TUBE_CLEARANCE_H
#define MEDIALABC_PHANTOM_TUBE_CLEARANCE_H

#include "PhantomTruth.h"

#include <vector>

namespace medialabc::phantom {

// A point to keep apart from (junction, tip) and the radius of its neighbourhood (mm).
struct Junction {
  Point x;
  double reach;
};

// Junctions of a tree with neighbourhood scale x (largest radius meeting there) + pad mm.
// With `merging`, the neighbourhood also covers the run over which an acute side branch's lumen
// is still merged with its parent's: (r_p + r_c + 1 mm) / sin(take-off angle).
std::vector<Junction> TreeJunctions(const std::vector<Branch>& tree, double scale, double pad, bool merging = false);

// Bit mask of the junctions whose neighbourhood contains p.
unsigned long long NearJunctions(const Point& p, const std::vector<Junction>& junctions);

// True if the tubes keep at least `gap` mm of air between each other, except where they meet at a
// shared junction or are neighbours along the same branch (a tree that passes is meshed as intended).
bool TubesClear(const std::vector<const Branch*>& tubes, const std::vector<Junction>& junctions, double gap);

// The branches of a tree as tubes to check or rasterise.
std::vector<const Branch*> Tubes(const std::vector<Branch>& tree);

// True if no tube of one tree comes within `gap` mm of a tube of the other.
bool TreesApart(const std::vector<Branch>& a, const std::vector<Branch>& b, double gap);

} // namespace medialabc::phantom

#endif
