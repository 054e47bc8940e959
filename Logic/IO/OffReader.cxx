// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/OffReader.h"

#include "IO/ReaderSupport.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace medialabc::io {

SurfaceMesh ReadOff(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  for (std::string line; std::getline(in, line);)
    text << line.substr(0, line.find('#')) << '\n';
  std::string magic;
  long v = -1, f = -1, e = -1;
  if (!(text >> magic) || (magic != "OFF" && magic != "COFF" && magic != "NOFF") || !(text >> v >> f >> e) || v < 0 ||
      f < 0 || v > 100000000 || f > 100000000)
    throw Error(path + ": not a mesh (no OFF header with vertex and face counts)");
  // A vertex takes at least 6 characters ("0 0 0\n"), a face 8 ("3 0 1 2\n").
  if (6.0 * double(v) + 8.0 * double(f) > double(text.str().size()))
    throw Error(path + ": OFF header claims " + std::to_string(v) + " vertices and " + std::to_string(f) +
                " faces, more than the file can hold");
  SurfaceMesh out;
  out.points.resize(std::size_t(v));
  std::string rest;
  for (Vec3& p : out.points)
  {
    if (!(text >> p[0] >> p[1] >> p[2]))
      throw Error(path + ": truncated OFF file: fewer than " + std::to_string(v) + " vertices");
    if (magic != "OFF")
      std::getline(text, rest); // colours or normals after the coordinates
  }
  for (long k = 0; k < f; ++k)
  {
    long n = 0;
    if (!(text >> n) || n < 3 || n > 1000)
      throw Error(path + ": truncated or malformed OFF face " + std::to_string(k));
    std::vector<long> ids(static_cast<std::size_t>(n));
    for (long& id : ids)
      if (!(text >> id) || id < 0 || id >= v)
        throw Error(path + ": OFF face " + std::to_string(k) + " names a vertex that does not exist");
    std::getline(text, rest); // a face colour, if any
    for (long j = 1; j + 1 < n; ++j)
      out.triangles.push_back({int(ids[0]), int(ids[std::size_t(j)]), int(ids[std::size_t(j + 1)])});
  }
  return Checked(std::move(out), path);
}

} // namespace medialabc::io
