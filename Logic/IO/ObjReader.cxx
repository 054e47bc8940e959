// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/ObjReader.h"

#include "IO/ReaderSupport.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace medialabc::io {
namespace {

/// One OBJ face corner ("i", "i/t", "i//n" or "i/t/n") as a 0-based vertex id of the `count` read so
/// far (negative ids count back from the last); -1 when malformed.
double ObjCorner(const std::string& corner, std::size_t count)
{
  char* end = nullptr;
  const double i = std::strtod(corner.c_str(), &end);
  if (end == corner.c_str() || (*end != '\0' && *end != '/') || i == 0 || i != std::floor(i))
    return -1;
  return i > 0 ? i - 1 : double(count) + i;
}

} // namespace

SurfaceMesh ReadObj(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  SurfaceMesh out;
  std::vector<double> ids;
  for (std::string line; std::getline(in, line);)
  {
    std::istringstream words(line);
    std::string key, corner;
    words >> key;
    if (key == "v")
    {
      Vec3 p{0, 0, 0};
      if (!(words >> p[0] >> p[1] >> p[2]))
        throw Error(path + ": malformed OBJ vertex " + std::to_string(out.points.size() + 1));
      out.points.push_back(p);
    }
    else if (key == "f")
    {
      ids.clear();
      while (words >> corner)
        ids.push_back(ObjCorner(corner, out.points.size()));
      AddPolygon(ids, out, path);
    }
  }
  return Checked(std::move(out), path);
}

} // namespace medialabc::io
