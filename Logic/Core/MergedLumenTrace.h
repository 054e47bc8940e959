// SPDX-License-Identifier: AGPL-3.0-or-later
// Part of stage `junction`: a side branch's own axis through the lumen it still shares with its parent.
// Where a side branch leaves at an acute angle, the two lumens are one for millimetres: in a cross-section
// the side branch is a lobe on the parent's lumen. While the lobe stands out (its wall spans more than
// half a circle), its centre is a local maximum of the wall distance, a waist of smaller wall distance
// between it and the parent's axis. Nearer the take-off the waist is gone, but the side branch's wall still
// bulges out of the parent's circle: its centre lies one side radius in from the wall point farthest from
// the parent's axis. Traced back from where the lumens part, those centres are the side branch's axis,
// nearer the take-off than anything past the parting.
#pragma once

#include "SurfaceQuery.h"
#include "Types.h"

#include <vector>

namespace medialabc {

struct LobeTraceOptions
{
  double stepRadii = 0.5;    // a step back along the side branch: this many of its radii (at least 0.2 mm)
  double minWall = 0.6;      // a lobe's centre has a wall distance of at least this many side radii
  double maxWall = 1.4;      // ... and at most this many
  double maxShiftRadii = 0.5; // the centre lies within this many side radii of where the last step predicted it
  double waistRadii = 0.08;  // the waist toward the parent's axis is at least this many side radii below the centre
  double maxLengthMm = 20.0; // traced at most this far
  double minBulgeRadii = 0.2; // past the lobe's waist, followed while its wall stands out of the parent's circle by
                              // this many side radii (0: not followed)
};

/// The side branch's axis from `parting` (its first node clear of the parent's lumen, `back` its unit
/// direction back toward the parent) back through the merged lumen: each step goes `stepRadii` of the
/// side branch's radius `sideRadius` along the direction the last centres give, then climbs the wall
/// distance in the cross-section there, away from the nearest wall point, halving its step where the
/// distance does not rise (steps of at most half the wall distance, so the climb never leaves the lumen),
/// to the lobe's centre. The lobe ends where the climb's point has a wall distance outside `minWall`..`maxWall`
/// side radii, moved more than `maxShiftRadii`, or has no waist on the way to the nearest point of
/// `parentAxis` (a polyline, the parent's axis near the branch point). Past it (when a lobe was traced), the
/// trace goes on by the bulge: in the cross-section normal to the parent's axis, the parent's circle is fitted
/// (least squares) to the wall on the side away from the lobe, and the centre lies the side branch's radius
/// there (the last lobe centre's wall distance, over the cosine of the side branch's tilt from the parent's
/// axis: its tube cuts the cross-section in an ellipse; not past 45 degrees) in from the wall point farthest
/// from the circle's centre. That goes on while the wall stands out of the circle by `minBulgeRadii` and the
/// centre lies within `maxShiftRadii` of the prediction. The trace ends where a step lands outside the lumen.
/// Returns the centres from the parting back (the parting not among them), empty where the first
/// step finds no lobe. O(steps x cross-section probes) wall-distance and ray queries.
std::vector<Vec3> TraceMergedSide(const Vec3& parting, const Vec3& back, double sideRadius,
                                  const std::vector<Vec3>& parentAxis, const SurfaceQuery& surface,
                                  const LobeTraceOptions& options = {});

} // namespace medialabc
