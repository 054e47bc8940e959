// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/NumberStream.h"

namespace medialabc::io {

std::size_t PlyTypeSize(const std::string& t)
{
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
    return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
    return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  return t == "double" || t == "float64" || t == "int64" || t == "uint64" ? 8 : 0;
}

bool HostIsLittleEndian()
{
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

} // namespace medialabc::io
