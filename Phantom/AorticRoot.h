// SPDX-License-Identifier: AGPL-3.0-or-later
// The aortic root of the phantom's labelmaps: a vertical cylinder standing on the LV's base whose wall
// passes through both ostia, so that each tree's label touches the aorta's label at its ostium and
// nowhere else (as coronary labels touch the aorta in a CT segmentation). Not part of the meshes.
#ifndef MEDIALABC_PHANTOM_AORTIC_ROOT_H
#define MEDIALABC_PHANTOM_AORTIC_ROOT_H

#include "PhantomTruth.h"

#include <string>
#include <vector>

namespace medialabc::phantom {

struct AorticRoot {
  Point bottom;         // centre of the bottom disc (LPS mm); the axis is +z
  double radius = 0.0;  // mm
  double height = 0.0;  // mm
};

// The cylinder of radius max(12 mm, half the ostia's horizontal distance + 2 mm) whose wall passes through
// both ostia, on the side of the LV's long axis, from 2.5 mm below the lower ostium up 20 mm.
AorticRoot PlaceAorticRoot(const Point& lcaOstium, const Point& rcaOstium);

bool Inside(const AorticRoot& aorta, const Point& p);

// Problems of the placement for `arteries`: a centerline point farther than 3 ostium radii (along the
// vessel) from its ostium whose tube reaches into the aorta. Empty when each tree touches the aorta only
// at its ostium.
std::vector<std::string> AorticRootClashes(const AorticRoot& aorta, const std::vector<ArteryTruth>& arteries);

} // namespace medialabc::phantom

#endif
