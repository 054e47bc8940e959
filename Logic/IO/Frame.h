// SPDX-License-Identifier: AGPL-3.0-or-later
// Patient coordinate systems and the SPACE tag 3D Slicer writes into model files.
#pragma once

#include "Types.h"

#include <optional>
#include <string>

namespace medialabc {

/// Patient coordinate systems: LPS (DICOM, ITK, Slicer's files) and RAS (Slicer's world).
enum class Frame
{
  LPS,
  RAS
};

/// "LPS" or "RAS".
const char* FrameName(Frame frame);

/// RAS <-> LPS: x and y change sign.
inline Vec3 FlipRasLps(const Vec3& p) { return {-p[0], -p[1], p[2]}; }

namespace io {

/// The SPACE=RAS|LPS tag of a text header (`head`: the header bytes only); empty when it holds neither.
std::optional<Frame> HeaderTag(const std::string& head);

} // namespace io
} // namespace medialabc
