// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/Frame.h"

namespace medialabc {

const char* FrameName(Frame frame) { return frame == Frame::RAS ? "RAS" : "LPS"; }

namespace io {

std::optional<Frame> HeaderTag(const std::string& head)
{
  if (head.find("SPACE=RAS") != std::string::npos)
    return Frame::RAS;
  if (head.find("SPACE=LPS") != std::string::npos)
    return Frame::LPS;
  return std::nullopt;
}

} // namespace io
} // namespace medialabc
