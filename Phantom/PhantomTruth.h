// SPDX-License-Identifier: AGPL-3.0-or-later
// Ground truth of the synthetic heart phantom (truth.json written by medialabc-phantom)
// and the centerline score the tests use to compare a computed centerline against it.
#ifndef MEDIALABC_PHANTOM_TRUTH_H
#define MEDIALABC_PHANTOM_TRUTH_H

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace medialabc::phantom {

using Point = std::array<double, 3>;

// One vessel segment of a tree; points in mm (LPS), radii in mm, one radius per point.
// A child's first point equals points[parentPointIndex] of its parent (the junction).
struct Branch {
  int id;
  std::string name;
  int parent;           // -1 for the root branch (starts at the ostium)
  int parentPointIndex; // -1 for the root branch
  std::vector<Point> points;
  std::vector<double> radii;
};

struct ArteryTruth {
  std::string name, file;
  Point ostium, rootClick; // first centerline point; a point on the surface at the ostium cap
  std::vector<Branch> branches;
  std::vector<std::vector<Point>> loops; // the centerlines of vessels that join two branches (a handle)
};

struct LVTruth {
  std::string file;
  std::array<double, 3> outerSemiAxes, innerSemiAxes; // mm
  double baseZ, wallMm;
};

struct Truth {
  unsigned seed;
  std::vector<ArteryTruth> arteries;
  LVTruth lv;
};

// Reads and validates truth.json; throws std::runtime_error naming the file on any problem.
Truth LoadTruth(const std::string& path);

// Distances of the kept true samples to our centerline, relative to the true radius.
struct CenterlineScore {
  double meanOverRadius, p95OverRadius;
  std::size_t samples;
  int branchesFound, branchesTotal;
  int trueEndPoints; // free ends: leaf branch ends plus the ostium
};

// Scores polylines `ours` (mm) against one artery: each true branch is sampled every `step` mm;
// samples within (end radius + 1 mm) of arc length of a free end, or closer than 1.5 radii of
// the branch starting there to a junction, are excluded. A branch is found if at
// least 90 % of its kept samples (all samples if none is kept) have d/r <= 0.5.
// With no polyline point at all, d is infinite.
CenterlineScore ScoreCenterline(const ArteryTruth& truth, const std::vector<std::vector<Point>>& ours,
                                double step = 0.2);

} // namespace medialabc::phantom

#endif
