// SPDX-License-Identifier: AGPL-3.0-or-later
// The AHA 17-segment model of the LV (Cerqueira et al., "Standardized myocardial segmentation and
// nomenclature for tomographic imaging of the heart", Circulation 105:539-542, 2002): every LV tet
// gets its segment 1-17 from the LV's long axis, its base plane, its apex and the anterior RV
// insertion (the origin of the angles).
//
// The frame, by default from the anatomy (FindAhaFrame):
// - Long axis: the principal axis of largest variance of the LV's convex hull taken as a solid (hull
//   of the myocardium's points, so that an open base, a flat lid and a rounded dome give nearly the
//   same solid). Refused when the two largest variances are within 10 % of each other (an LV too
//   flat or too round to have an axis). The apex end is the hull's tapering end: the end of the
//   longer tail of its distribution along the axis (third central moment); refused when that
//   skewness is below 0.05, where apex and base cannot be told apart.
// - Apex: the axis line's point at the hull's most apical level (the epicardial apex).
// - Cavity tip and base plane, along the axis line: the LV tets it crosses give intervals of
//   myocardium. The first one from the apex is the apical wall; where it ends the cavity begins
//   (the cavity tip). When the line meets myocardium again (a flat lid or a rounded dome closing the
//   base) the base plane lies where it does, at the cavity's basal end; otherwise (an open base) at
//   the hull's most basal level.
// - Anterior RV insertion: the LAD runs in the anterior interventricular groove, over the insertion
//   of the RV's anterior wall. The LAD is the coronary path from its root to the most apical axis
//   node of all arteries (the LAD reaches or wraps the apex; the PDA, the diagonals and the
//   marginals stop short of it); the insertion's direction is the length-weighted mean of that
//   path's radial directions between 30 % and 80 % of the apex-to-base distance (the groove, away
//   from the left main near the base and the apex where every direction meets).
// - Landmarks override: `apex` and `base` (the base plane's centre) fix the axis line through
//   them (one of them given: the line from it through the hull's centroid, or from the mesh's apex);
//   `rvInsertion` (a point on the anterior RV insertion) fixes the origin of the angles.
//
// The rings and segments (Cerqueira 2002, Fig. 1 and Table): segment 17 (apex) is the myocardium
// beyond the end of the cavity; the rest, from the base plane to the cavity tip, is cut into equal
// thirds perpendicular to the axis: basal (1-6, 60 degrees each), mid-cavity (7-12, 60 degrees) and
// apical (13-16, 90 degrees). Numbers run counter-clockwise as seen from the apex (the bull's-eye's
// view, anterior at the top and the septum on the left): 1 basal anterior, 2 anteroseptal,
// 3 inferoseptal, 4 inferior, 5 inferolateral, 6 anterolateral, 7-12 the same at mid level,
// 13 apical anterior, 14 septal, 15 inferior, 16 lateral, 17 apex. The anterior RV insertion is
// the boundary of 1 and 2 (and 7 and 8); the apical segments are centred on the anterior, septal,
// inferior and lateral walls: their boundaries lie 15, 105, 195 and 285 degrees past the insertion
// (the septum's middle, between 2 and 3, is at 60). Myocardium basal to the base plane (a lid, a
// dome) counts as basal.
#pragma once

#include "Territories.h"
#include "Types.h"

#include <optional>
#include <string>
#include <vector>

namespace medialabc {

/// Points the user may give (LPS mm); what is absent comes from the LV mesh and the arteries.
struct AhaLandmarks
{
  std::optional<Vec3> apex, base, rvInsertion;

  bool Any() const { return apex || base || rvInsertion; }
  bool operator==(const AhaLandmarks& o) const { return apex == o.apex && base == o.base && rvInsertion == o.rvInsertion; }
  bool operator!=(const AhaLandmarks& o) const { return !(*this == o); }
  /// The landmarks given, each passed through `f` (a change of frame or units).
  template <class F>
  AhaLandmarks Map(F f) const
  {
    AhaLandmarks m;
    if (apex)
      m.apex = f(*apex);
    if (base)
      m.base = f(*base);
    if (rvInsertion)
      m.rvInsertion = f(*rvInsertion);
    return m;
  }
};

/// The LV's long-axis frame.
struct AhaFrame
{
  Vec3 apex{};        // epicardial apex, on the axis line
  Vec3 axis{};        // unit, apex -> base
  Vec3 rvInsertion{}; // unit, perpendicular to the axis: the anterior RV insertion's direction (0 degrees)
  Vec3 septal{};      // unit: rvInsertion turned 90 degrees the way the numbers run (toward the septum)
  double cavityTipMm = 0.0; // from the apex along the axis: segment 17 lies below
  double baseMm = 0.0;      // from the apex along the axis: the base plane
  std::string axisFrom;     // "mesh", "landmarks" or "apex landmark" / "base landmark"
  std::string rvFrom;       // "LAD" or "landmark"
  std::vector<int> ladPath; // forest nodes of the LAD found, root first (empty with a landmark)
  Vec3 BaseCentre() const { return apex + baseMm * axis; }
};

/// The frame of the LV tets (only points used by a tet count) with the arteries' axes (for the LAD).
/// Throws Error, one line, on: apex equal to the base, a landmark more than 10 mm outside the LV's
/// convex hull, an LV too flat to have an axis, an axis missing the cavity, no artery reaching the
/// apical half when the RV insertion must come from the LAD, an RV insertion on the axis.
AhaFrame FindAhaFrame(const TetMesh& lv, const AxisForest& forest, const AhaLandmarks& landmarks = {});

/// The segment, 1-17, of a point of the myocardium.
int AhaSegmentAt(const AhaFrame& frame, const Vec3& p);

/// Per tet: the segment of its centre of mass.
std::vector<int> AhaSegments(const TetMesh& lv, const AhaFrame& frame);

/// The segment's name as the standard gives it ("basal anterior", ..., "apex"); "" outside 1-17.
const char* AhaSegmentName(int segment);

/// Ring of a segment: 0 basal (1-6), 1 mid (7-12), 2 apical (13-16), 3 apex (17).
inline int AhaRing(int segment) { return segment <= 6 ? 0 : segment <= 12 ? 1 : segment <= 16 ? 2 : 3; }

} // namespace medialabc
