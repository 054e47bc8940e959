// SPDX-License-Identifier: AGPL-3.0-or-later
// Where a coronary artery leaves the aorta, from a labelmap holding both: the artery's voxels that touch
// an aortic voxel (a face neighbour, or the same voxel in another layer), their largest 26-connected piece,
// its centroid. That point lies in the artery's lumen where it passes through the aortic wall: the root
// of the artery's medial axis when no root is given.
#pragma once

#include "IO/LabelmapReader.h"
#include "Types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace medialabc {

struct Ostium
{
  Vec3 point{0, 0, 0};           // LPS mm
  std::int64_t contactVoxels = 0; // of the piece chosen
  int pieces = 0;                // separate places where the artery touches the aorta
  std::vector<std::string> warnings;
};

/// The ostium of `artery` on `aorta` in `map`. `arteryName` and `aortaName` are the labels as the user gave
/// them, for messages. Throws Error when the two are the same label or the artery does not touch the aorta;
/// warns when it touches it in several places (the largest is taken). O(voxels).
Ostium FindOstium(const Labelmap& map, const LabelmapSegment& artery, const LabelmapSegment& aorta,
                  const std::string& arteryName, const std::string& aortaName);

} // namespace medialabc
