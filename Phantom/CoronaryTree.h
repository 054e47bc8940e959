// SPDX-License-Identifier: AGPL-3.0-or-later
// The coronary trees of the phantom: centerlines walked on the epicardium, lifted to radius + gap above
// it and resampled (CenterlineFromFeet); the LCA (LM, LAD, LCX, diagonals, obtuse marginals) and the
// RCA (trunk, acute marginal, PDA) drawn as classic or varied anatomy. Internal to MedialABCPhantom.
#ifndef MEDIALABC_PHANTOM_CORONARY_TREE_H
#define MEDIALABC_PHANTOM_CORONARY_TREE_H

#include "PhantomGeometry.h"

#include <functional>
#include <optional>
#include <random>
#include <utility>
#include <vector>

namespace medialabc::phantom {

// Desired travel direction at a surface point, given the current heading and the s mm walked so far
// (zero vector: no preference).
using Steer = std::function<Point(const Point& foot, const Point& heading, double s)>;

// An exact centre point a branch starts or ends at, its epicardium foot, and its height above it.
struct Anchor {
  Point centre, foot;
  double offset;
};

struct GrowSpec {
  double length;                          // surface arc length (mm); an arriving walk stops at its end anchor
  double r0, r1;                          // radius at start and end (mm), linear taper, >= kMinRadius
  Steer steer;                            // empty: walk straight (geodesic) apart from the wiggle
  double gain, maxTurn;                   // turn rate per radian of heading error (1/mm), cap (rad/mm)
  double wiggleAmp, wigglePeriod, wigglePhase; // rad/mm, mm, rad: gentle tortuosity
  std::optional<Anchor> start, end;       // start: junction on the parent; end: arrive here (loop)
};

// A branch with the epicardium foot of every centerline point (children start from the feet).
struct GrownBranch {
  Branch branch;
  std::vector<Point> feet;
};

// Grows a branch from an epicardium foot point along an initial heading (empty if it cannot arrive).
std::optional<GrownBranch> Grow(const Point& foot, const Point& heading, const GrowSpec& g);

// Junction anchor at centerline point `index` of b.
Anchor AnchorAt(const GrownBranch& b, int index);

// Unit centerline tangent at a point index (one-sided at the ends).
Point TangentAt(const Branch& b, int index);

// The branches of a grown tree, without their feet.
std::vector<Branch> Branches(const std::vector<GrownBranch>& tree);

// Both trees (LCA, RCA) from the random stream of `seed`, redrawn until they are clear of themselves
// and of each other; `attempts` receives how many draws that took. Throws after 200.
std::pair<std::vector<GrownBranch>, std::vector<GrownBranch>> BuildTrees(unsigned seed, bool varied, int* attempts);

} // namespace medialabc::phantom

#endif
