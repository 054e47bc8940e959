// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/PlyReader.h"

#include "IO/NumberStream.h"
#include "IO/ReaderSupport.h"

#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace medialabc::io {
namespace {

/// One PLY property: a scalar of `type`, or (when `countType` is set) a list of `type` items.
struct PlyProperty
{
  std::string name, type, countType;
};

/// One PLY element ("vertex", "face", ...) with its claimed count.
struct PlyElement
{
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

/// Parses the PLY header from `in` (just past "ply"); returns the format and fills `elements`.
std::string ReadPlyHeader(std::istream& in, std::vector<PlyElement>& elements, const std::string& path)
{
  std::string format;
  for (std::string line; std::getline(in, line);)
  {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "end_header")
      return format;
    if (key == "format")
      words >> format;
    else if (key == "element")
    {
      elements.emplace_back();
      if (!(words >> elements.back().name >> elements.back().count) || elements.back().count < 0)
        throw Error(path + ": malformed PLY element line '" + line + "'");
    }
    else if (key == "property" && !elements.empty())
    {
      PlyProperty p;
      words >> p.type;
      if (p.type == "list")
        words >> p.countType >> p.type;
      words >> p.name;
      if (!words || PlyTypeSize(p.type) == 0 || (!p.countType.empty() && PlyTypeSize(p.countType) == 0))
        throw Error(path + ": malformed PLY property line '" + line + "'");
      elements.back().properties.push_back(p);
    }
    else if (key != "comment" && key != "obj_info" && !key.empty())
      throw Error(path + ": not a PLY file (unknown header line '" + line + "')");
  }
  throw Error(path + ": not a PLY file (no end_header)");
}

/// Reads one element's instances: vertex x/y/z into out.points, face vertex lists into out.triangles.
void ReadPlyElement(const PlyElement& e, NumberStream& values, SurfaceMesh& out, const std::string& path)
{
  const bool vertex = e.name == "vertex", face = e.name == "face";
  // Each instance takes at least one byte per property, so the file bounds the count.
  if (e.count > 0 && (e.properties.empty() || std::uintmax_t(e.count) > values.Remaining() / e.properties.size()))
    throw Error(path + ": PLY header claims " + std::to_string(e.count) + " " + e.name +
                " elements, more than the file can hold");
  if (vertex)
    out.points.assign(std::size_t(e.count), Vec3{0, 0, 0});
  std::vector<double> ids;
  for (long long i = 0; i < e.count; ++i)
    for (const PlyProperty& p : e.properties)
    {
      double v = 0;
      const bool list = !p.countType.empty();
      if (!values.Next(list ? p.countType : p.type, v) || (list && !(v >= 0 && v <= double(values.Remaining()))))
        throw Error(path + ": truncated or malformed PLY " + e.name + " " + std::to_string(i));
      const long long n = list ? (long long)v : 1;
      ids.clear();
      for (long long k = 0; k < n; ++k)
      {
        if (list && !values.Next(p.type, v))
          throw Error(path + ": truncated PLY " + e.name + " " + std::to_string(i));
        ids.push_back(v);
      }
      const int axis = p.name == "x" ? 0 : p.name == "y" ? 1 : p.name == "z" ? 2 : -1;
      if (vertex && !list && axis >= 0)
        out.points[std::size_t(i)][std::size_t(axis)] = v;
      else if (face && list && (p.name == "vertex_indices" || p.name == "vertex_index"))
        AddPolygon(ids, out, path);
    }
}

} // namespace

SurfaceMesh ReadPly(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  std::getline(in, magic);
  if (magic != "ply" && magic != "ply\r")
    throw Error(path + ": not a PLY file (no 'ply' first line)");
  std::vector<PlyElement> elements;
  const std::string format = ReadPlyHeader(in, elements, path);
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw Error(path + ": unsupported PLY format '" + format + "'");
  NumberStream values({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}, format != "ascii",
                      format == "binary_big_endian");
  SurfaceMesh out;
  for (const PlyElement& e : elements)
  {
    if (e.name == "vertex" && !out.points.empty())
      throw Error(path + ": PLY file with two vertex elements");
    ReadPlyElement(e, values, out, path);
  }
  return Checked(std::move(out), path);
}

} // namespace medialabc::io
