// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/LegacyVtkReader.h"

#include "IO/NumberStream.h"
#include "IO/ReaderSupport.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

namespace medialabc::io {
namespace {

/// A legacy VTK data type as a NumberStream type; empty if it is not supported.
std::string LegacyType(const std::string& t)
{
  static const std::map<std::string, std::string> types = {
    {"unsigned_char", "uchar"}, {"char", "char"},     {"unsigned_short", "ushort"}, {"short", "short"},
    {"unsigned_int", "uint"},   {"int", "int"},       {"unsigned_long", "uint64"},  {"long", "int64"},
    {"vtktypeint32", "int"},    {"vtktypeint64", "int64"}, {"vtkIdType", "int64"}, {"float", "float"},
    {"double", "double"}};
  const auto it = types.find(t);
  return it == types.end() ? std::string() : it->second;
}

/// `word` as a count (a non-negative integer); -1 if it is not one.
double Count(const std::string& word)
{
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  return !word.empty() && *end == '\0' && v >= 0 && v == std::floor(v) ? v : -1;
}

/// Reads `count` values of legacy type `type` that follow a keyword line; a count the rest of the
/// file cannot hold (at least one byte per value) is refused before anything is allocated.
std::vector<double> LegacyValues(NumberStream& data, const std::string& type, double count, const std::string& path,
                                 const std::string& what)
{
  const std::string t = LegacyType(type);
  if (t.empty())
    throw Error(path + ": unsupported legacy VTK data type '" + type + "' in " + what);
  if (!(count >= 0 && count <= double(data.Remaining())))
    throw Error(path + ": legacy VTK " + what + " claims more values than the file holds");
  data.EndKeywordLine();
  std::vector<double> v(std::size_t(count), 0.0);
  for (double& x : v)
    if (!data.Next(t, x))
      throw Error(path + ": truncated legacy VTK " + what);
  return v;
}

/// The cells of one VTK 5.x cell section ("OFFSETS type" values, "CONNECTIVITY type" values).
std::vector<std::vector<double>> LegacyCellsWithOffsets(NumberStream& data, double offsets, double size,
                                                        const std::string& path, const std::string& key)
{
  if (data.Word() != "OFFSETS")
    throw Error(path + ": legacy VTK " + key + " without OFFSETS");
  const std::vector<double> off = LegacyValues(data, data.Word(), offsets, path, key + " offsets");
  if (data.Word() != "CONNECTIVITY")
    throw Error(path + ": legacy VTK " + key + " without CONNECTIVITY");
  const std::vector<double> conn = LegacyValues(data, data.Word(), size, path, key + " connectivity");
  std::vector<std::vector<double>> cells;
  for (std::size_t i = 0; i + 1 < off.size(); ++i)
  {
    if (!(off[i] >= 0 && off[i] <= off[i + 1] && off[i + 1] <= size) || off[i] != std::floor(off[i]) ||
        off[i + 1] != std::floor(off[i + 1]))
      throw Error(path + ": legacy VTK " + key + " offsets are not increasing ids into the connectivity");
    cells.emplace_back(conn.begin() + std::ptrdiff_t(off[i]), conn.begin() + std::ptrdiff_t(off[i + 1]));
  }
  return cells;
}

/// The cells of one classic cell section: `count` cells as "n id1 .. idn" in `size` ints.
std::vector<std::vector<double>> LegacyCells(NumberStream& data, double count, double size, const std::string& path,
                                             const std::string& key)
{
  const std::vector<double> v = LegacyValues(data, "int", size, path, key);
  std::vector<std::vector<double>> cells;
  std::size_t at = 0;
  for (double c = 0; c < count; ++c)
  {
    const double n = at < v.size() ? v[at] : -1;
    if (!(n >= 0 && n <= double(v.size() - at - 1)) || n != std::floor(n))
      throw Error(path + ": legacy VTK " + key + " cell sizes do not add up to " + std::to_string(long(size)));
    cells.emplace_back(v.begin() + std::ptrdiff_t(at + 1), v.begin() + std::ptrdiff_t(at + 1 + std::size_t(n)));
    at += 1 + std::size_t(n);
  }
  return cells;
}

/// Reads one VERTICES, LINES, POLYGONS or TRIANGLE_STRIPS section; polygons and strips become triangles.
void ReadLegacyCellSection(NumberStream& data, const std::string& key, bool withOffsets, SurfaceMesh& out,
                           const std::string& path)
{
  const double a = Count(data.Word()), b = Count(data.Word());
  if (a < 0 || b < 0)
    throw Error(path + ": malformed legacy VTK " + key + " line");
  const auto cells = withOffsets ? LegacyCellsWithOffsets(data, a, b, path, key) : LegacyCells(data, a, b, path, key);
  for (const std::vector<double>& ids : cells)
    if (key == "POLYGONS")
      AddPolygon(ids, out, path);
    else if (key == "TRIANGLE_STRIPS")
      AddStrip(ids, out, path);
}

/// Skips a FIELD block: "FIELD name k", then k arrays "name components tuples type" and their values.
void SkipLegacyField(NumberStream& data, const std::string& path)
{
  data.Word();
  const double arrays = Count(data.Word());
  if (!(arrays >= 0 && arrays <= double(data.Remaining())))
    throw Error(path + ": malformed legacy VTK FIELD line");
  for (double i = 0; i < arrays; ++i)
  {
    data.Word();
    const double components = Count(data.Word()), tuples = Count(data.Word());
    if (components < 0 || tuples < 0)
      throw Error(path + ": malformed legacy VTK field array");
    LegacyValues(data, data.Word(), components * tuples, path, "field array");
    if (data.PeekWord() == "METADATA")
    {
      data.Word();
      data.SkipPastBlankLine();
    }
  }
}

} // namespace

SurfaceMesh ReadLegacyVtk(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string version, title, encoding;
  std::getline(in, version);
  std::getline(in, title);
  in >> encoding;
  const std::string prefix = "# vtk DataFile Version ";
  if (version.rfind(prefix, 0) != 0 || (encoding != "ASCII" && encoding != "BINARY"))
    throw Error(path + ": not a legacy VTK file (no '# vtk DataFile' header with ASCII or BINARY)");
  const bool withOffsets = std::atof(version.c_str() + prefix.size()) >= 5.0;
  NumberStream data({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()}, encoding == "BINARY", true);
  if (data.Word() != "DATASET" || data.Word() != "POLYDATA")
    throw Error(path + ": not a legacy VTK polydata file");
  SurfaceMesh out;
  for (std::string key = data.Word(); !key.empty() && key != "POINT_DATA" && key != "CELL_DATA"; key = data.Word())
  {
    if (key == "POINTS")
    {
      const double n = Count(data.Word());
      const std::vector<double> v = LegacyValues(data, data.Word(), n < 0 ? -1 : 3 * n, path, "POINTS");
      out.points.resize(v.size() / 3);
      for (std::size_t i = 0; i < v.size(); ++i)
        out.points[i / 3][i % 3] = v[i];
    }
    else if (key == "VERTICES" || key == "LINES" || key == "POLYGONS" || key == "TRIANGLE_STRIPS")
      ReadLegacyCellSection(data, key, withOffsets, out, path);
    else if (key == "FIELD")
      SkipLegacyField(data, path);
    else if (key == "METADATA")
      data.SkipPastBlankLine();
    else
      throw Error(path + ": unexpected '" + key.substr(0, 40) + "' in legacy VTK file");
  }
  return Checked(std::move(out), path);
}

} // namespace medialabc::io
