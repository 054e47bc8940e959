// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/StlReader.h"

#include "IO/NumberStream.h"
#include "IO/ReaderSupport.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <vector>

namespace medialabc::io {
namespace {

/// ASCII STL: every "vertex x y z" adds a point, every "endloop" closes a polygon of the points since
/// the last one; the other words (solid, facet normal, outer loop, names) carry nothing we keep.
SurfaceMesh ReadAsciiStl(const std::string& path, const std::string& text)
{
  NumberStream words(text, false, false);
  SurfaceMesh out;
  std::vector<double> loop;
  for (std::string w = words.Word(); !w.empty(); w = words.Word())
    if (w == "vertex")
    {
      Vec3 p{0, 0, 0};
      for (double& c : p)
        if (!words.Next("float", c))
          throw Error(path + ": malformed ASCII STL vertex " + std::to_string(out.points.size()));
      loop.push_back(double(out.points.size()));
      out.points.push_back(p);
    }
    else if (w == "endloop")
    {
      AddPolygon(loop, out, path);
      loop.clear();
    }
  return Checked(std::move(out), path);
}

/// Binary STL: 80-byte header, a little-endian 4-byte count, then per triangle a normal, three
/// corners (12 floats) and 2 attribute bytes. Checks the count against the file size first.
SurfaceMesh ReadBinaryStl(const std::string& path, const std::string& bytes)
{
  if (bytes.size() < 84)
    throw Error(path + ": not a mesh (" + std::to_string(bytes.size()) + " bytes is too short for an STL file)");
  // Little-endian throughout: a uint32 count, then per triangle 12 float32 (normal, 3 corners) and
  // a uint16. Decoded in place, record by record (the normal is recomputed from the corners).
  const bool swap = !HostIsLittleEndian();
  auto u32 = [&](std::size_t at) {
    unsigned char b[4];
    std::memcpy(b, bytes.data() + at, 4);
    if (swap)
      std::reverse(b, b + 4);
    std::uint32_t v;
    std::memcpy(&v, b, 4);
    return v;
  };
  const std::uint32_t count = u32(80);
  const std::uintmax_t expected = 84 + 50ull * count;
  if (bytes.size() < expected)
    throw Error(path + ": truncated binary STL: " + std::to_string(count) + " triangles need " +
                std::to_string(expected) + " bytes, the file has " + std::to_string(bytes.size()));
  if (3ull * count > std::uintmax_t(std::numeric_limits<int>::max()))
    throw Error(path + ": " + std::to_string(count) + " triangles are more than MedialABC can index");
  SurfaceMesh out;
  out.points.resize(3 * std::size_t(count));
  out.triangles.resize(count);
  for (std::size_t t = 0; t < count; ++t)
  {
    const std::size_t record = 84 + 50 * t;
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
      {
        const std::uint32_t bits = u32(record + 12 + 12 * k + 4 * c);
        float f;
        std::memcpy(&f, &bits, 4);
        out.points[3 * t + k][c] = f;
      }
    out.triangles[t] = {int(3 * t), int(3 * t + 1), int(3 * t + 2)};
  }
  return Checked(std::move(out), path);
}

} // namespace

SurfaceMesh ReadStl(const std::string& path, std::uintmax_t size)
{
  const std::string bytes = ReadPrefix(path, size);
  const std::string head = bytes.substr(0, 512);
  if (head.rfind("solid", 0) == 0 && head.find("facet") != std::string::npos)
    return ReadAsciiStl(path, bytes);
  // Text is no binary STL whose count happens to fit: say what the file is rather than what a binary
  // header read from its first characters would claim.
  const bool text = std::all_of(head.begin(), head.end(), [](unsigned char c) {
    return c == '\t' || c == '\n' || c == '\r' || (c >= 0x20 && c < 0x7f);
  });
  std::uint64_t count = 0; // little-endian uint32 at byte 80
  for (std::size_t k = 84; k-- > 80 && bytes.size() >= 84;)
    count = (count << 8) | static_cast<unsigned char>(bytes[k]);
  if (text && (bytes.size() < 84 || bytes.size() != 84 + 50 * count))
    throw Error(path + ": not a mesh: a text file that is neither an ASCII STL (\"solid\" ... \"facet\") nor a binary STL");
  return ReadBinaryStl(path, bytes);
}

} // namespace medialabc::io
