// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MedialABCIO.h"

#include <vtkCellArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <new>
#include <sstream>

namespace medialabc {
namespace {

std::string Extension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// The first `bytes` bytes of `path` (fewer if the file is shorter).
std::string ReadPrefix(const std::string& path, std::uintmax_t bytes)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(std::size_t(bytes), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  return head;
}

/// `mesh` if its coordinates are finite and it has triangles; throws Error naming `path` otherwise.
SurfaceMesh Checked(SurfaceMesh mesh, const std::string& path)
{
  for (const Vec3& p : mesh.points)
    for (double c : p)
      if (!std::isfinite(c))
        throw Error(path + ": non-finite (NaN or infinite) vertex coordinates");
  if (mesh.triangles.empty())
    throw Error(path + ": not a mesh (no triangles)");
  return mesh;
}

/// OFF: "OFF", then "V F E", V vertices and F polygons "n i1 .. in" ('#' starts a comment).
/// Read here rather than through a half-edge library so non-manifold input reaches `check` intact.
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

/// Bytes of a PLY scalar type (int64 and uint64 added for legacy VTK); 0 for a name that is not one.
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

/// The data of a PLY or legacy VTK file: numbers as ASCII tokens or binary scalars of either byte
/// order, and the keywords between them.
class NumberStream
{
public:
  NumberStream(std::string body, bool binary, bool bigEndian)
    : body_(std::move(body)), binary_(binary), swap_(bigEndian == HostIsLittleEndian())
  {
  }

  /// The next value of scalar `type` (a PLY type name); false at the end of the data or on a malformed token.
  bool Next(const std::string& type, double& value) { return binary_ ? NextBinary(type, value) : NextText(value); }

  /// The next whitespace-separated word; empty at the end of the data.
  std::string Word()
  {
    while (pos_ < body_.size() && std::isspace(static_cast<unsigned char>(body_[pos_])))
      ++pos_;
    const std::size_t start = pos_;
    while (pos_ < body_.size() && !std::isspace(static_cast<unsigned char>(body_[pos_])))
      ++pos_;
    return body_.substr(start, pos_ - start);
  }

  /// The next word, without moving past it.
  std::string PeekWord()
  {
    const std::size_t at = pos_;
    std::string word = Word();
    pos_ = at;
    return word;
  }

  /// In binary data, moves past the end of the current keyword line, where the values start.
  void EndKeywordLine()
  {
    if (!binary_)
      return;
    const std::size_t eol = body_.find('\n', pos_);
    pos_ = eol == std::string::npos ? body_.size() : eol + 1;
  }

  /// Moves past the next empty line (the end of a legacy VTK METADATA block).
  void SkipPastBlankLine()
  {
    const std::size_t blank = body_.find("\n\n", pos_);
    pos_ = blank == std::string::npos ? body_.size() : blank + 2;
  }

  std::size_t Remaining() const { return body_.size() - pos_; }

private:
  bool NextText(double& value)
  {
    const char* start = body_.c_str() + pos_;
    char* end = nullptr;
    value = std::strtod(start, &end);
    pos_ += std::size_t(end - start);
    return end != start;
  }

  bool NextBinary(const std::string& type, double& value)
  {
    const std::size_t n = PlyTypeSize(type);
    if (n == 0 || Remaining() < n)
      return false;
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, n);
    pos_ += n;
    if (swap_)
      std::reverse(b, b + n);
    value = Decoded(type, b);
    return true;
  }

  template <class T>
  static double As(const unsigned char* b)
  {
    T v;
    std::memcpy(&v, b, sizeof v);
    return double(v);
  }

  static double Decoded(const std::string& t, const unsigned char* b)
  {
    if (t == "char" || t == "int8")
      return As<std::int8_t>(b);
    if (t == "uchar" || t == "uint8")
      return As<std::uint8_t>(b);
    if (t == "short" || t == "int16")
      return As<std::int16_t>(b);
    if (t == "ushort" || t == "uint16")
      return As<std::uint16_t>(b);
    if (t == "int" || t == "int32")
      return As<std::int32_t>(b);
    if (t == "uint" || t == "uint32")
      return As<std::uint32_t>(b);
    if (t == "int64")
      return As<std::int64_t>(b);
    if (t == "uint64")
      return As<std::uint64_t>(b);
    return t == "double" || t == "float64" ? As<double>(b) : As<float>(b);
  }

  std::string body_;
  bool binary_, swap_;
  std::size_t pos_ = 0;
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

/// Throws unless every id is an integer naming an existing vertex of `out`.
void RequireVertexIds(const std::vector<double>& ids, const SurfaceMesh& out, const std::string& path)
{
  for (double id : ids)
    if (!(id >= 0 && id < double(out.points.size())) || id != std::floor(id))
      throw Error(path + ": a face names a vertex that does not exist");
}

/// Adds a polygon of `ids` (fan-triangulated) after checking them.
void AddPolygon(const std::vector<double>& ids, SurfaceMesh& out, const std::string& path)
{
  if (ids.size() < 3)
    throw Error(path + ": a face with fewer than 3 vertices");
  RequireVertexIds(ids, out, path);
  for (std::size_t j = 1; j + 1 < ids.size(); ++j)
    out.triangles.push_back({int(ids[0]), int(ids[j]), int(ids[j + 1])});
}

/// Adds the triangles of a triangle strip of `ids` (every other one flipped) after checking them.
void AddStrip(const std::vector<double>& ids, SurfaceMesh& out, const std::string& path)
{
  RequireVertexIds(ids, out, path);
  for (std::size_t j = 0; j + 2 < ids.size(); ++j)
    if (j % 2 == 0)
      out.triangles.push_back({int(ids[j]), int(ids[j + 1]), int(ids[j + 2])});
    else
      out.triangles.push_back({int(ids[j + 1]), int(ids[j]), int(ids[j + 2])});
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

/// PLY (ASCII or binary of either byte order): vertex x, y, z and face vertex_indices lists; other
/// elements and properties are skipped. Read here so that every count and index is checked.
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

/// Throws Error naming `path` if the VTK XML header `xml` (of a file `bytes` long) claims more points,
/// cells or values than the file can hold (VTK's XML readers allocate them before reading any data).
void RequireXmlCountsFit(const std::string& xml, std::uintmax_t bytes, const std::string& path)
{
  // zlib, LZ4 and LZMA expand at most ~1032 times; plain data needs at least a byte per value.
  const double capacity = double(bytes) * (xml.find("compressor=\"") != std::string::npos ? 1032.0 : 1.0);
  double largest = 0, components = 1;
  for (std::size_t at = xml.find("NumberOf"); at != std::string::npos; at = xml.find("NumberOf", at + 1))
  {
    const std::size_t quote = xml.find("=\"", at);
    if (quote == std::string::npos || quote > at + 40)
      continue;
    const double v = std::strtod(xml.c_str() + quote + 2, nullptr);
    if (xml.compare(at, 18, "NumberOfComponents") == 0)
      components = std::max(components, v);
    else
      largest = std::max(largest, v);
  }
  if (!(largest * components <= capacity))
    throw Error(path + ": VTK XML header claims more points, cells or values than the file can hold");
}

/// Throws Error naming `path` if a <PointData> or <CellData> block of the VTK XML header `xml` holds
/// two arrays of one name: ambiguous, and VTK's XML readers crash on such cell data.
void RequireXmlUniqueArrayNames(const std::string& xml, const std::string& path)
{
  for (const std::string tag : {"PointData", "CellData"})
    for (std::size_t at = xml.find("<" + tag); at != std::string::npos; at = xml.find("<" + tag, at + 1))
    {
      const std::size_t end = std::min(xml.find("</" + tag + ">", at), xml.size());
      std::vector<std::string> names;
      for (std::size_t d = xml.find("<DataArray", at); d < end; d = xml.find("<DataArray", d + 1))
      {
        const std::size_t close = xml.find('>', d), name = xml.find(" Name=\"", d);
        if (name >= close)
          continue;
        const std::size_t from = name + 7, to = xml.find('"', from);
        names.push_back(xml.substr(from, to - from));
      }
      std::sort(names.begin(), names.end());
      if (const auto twice = std::adjacent_find(names.begin(), names.end()); twice != names.end())
      {
        std::string shown = twice->substr(0, 40); // on the one error line: printable, short
        for (char& c : shown)
          c = std::isprint(static_cast<unsigned char>(c)) ? c : '?';
        throw Error(path + ": VTK XML <" + tag + "> holds two arrays named '" + shown + "'");
      }
    }
}

/// STL, ASCII when it starts with "solid" and has "facet" soon after (some binary headers also
/// start with "solid"), binary otherwise. Corners are not merged: `check` merges and counts them.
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

/// OBJ: "v x y z" vertices and "f" polygons (fan-triangulated); texture coordinates, normals,
/// groups and materials are ignored. Read here so that every index is checked.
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

/// Legacy VTK POLYDATA (ASCII or big-endian binary, classic or 5.x cell layout): POINTS, POLYGONS and
/// TRIANGLE_STRIPS; point and cell data are not read. Read here so that every count and id is checked.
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

/// Throws unless every cell of `cells` names only points below `points` (VTK's readers do not check).
void RequireValidIds(vtkCellArray* cells, vtkIdType points, const std::string& name)
{
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
    for (vtkIdType k = 0; k < n; ++k)
      if (ids[k] < 0 || ids[k] >= points)
        throw Error(name + ": a face names a vertex that does not exist (index " + std::to_string(ids[k]) + " of " +
                    std::to_string(points) + " vertices)");
}

/// The SPACE=RAS|LPS tag of a text header (`head`: the header bytes only).
std::optional<Frame> HeaderTag(const std::string& head)
{
  if (head.find("SPACE=RAS") != std::string::npos)
    return Frame::RAS;
  if (head.find("SPACE=LPS") != std::string::npos)
    return Frame::LPS;
  return std::nullopt;
}

/// Where 3D Slicer puts the tag: a binary STL's 80-byte header or an ASCII STL's first line, a PLY
/// header comment, an OBJ comment line, a legacy VTK file's title line.
std::optional<Frame> FileHeaderTag(const std::string& path, const std::string& ext)
{
  const std::string head = ReadPrefix(path, 4096);
  std::istringstream lines(head);
  std::string line, header;
  if (ext == ".stl")
    header = head.compare(0, 5, "solid") == 0 ? head.substr(0, head.find('\n')) : head.substr(0, 80);
  else if (ext == ".ply")
    header = head.substr(0, head.find("end_header"));
  else if (ext == ".vtk")
    for (int i = 0; i < 2 && std::getline(lines, line); ++i)
      header += line + "\n";
  else if (ext == ".obj")
    while (std::getline(lines, line))
      if (!line.empty() && line[0] == '#')
        header += line + "\n";
  return HeaderTag(header);
}

} // namespace

QuietVtkWarnings::QuietVtkWarnings() : saved_(vtkObject::GetGlobalWarningDisplay())
{
  vtkObject::GlobalWarningDisplayOff();
}

QuietVtkWarnings::~QuietVtkWarnings() { vtkObject::SetGlobalWarningDisplay(saved_); }

const char* FrameName(Frame frame) { return frame == Frame::RAS ? "RAS" : "LPS"; }

SurfaceMesh ReadSurfaceMeshLPS(const std::string& path, Frame untagged, Frame* frame)
{
  std::optional<Frame> tag;
  SurfaceMesh mesh = ReadSurfaceMesh(path, &tag);
  const Frame f = tag.value_or(untagged);
  if (f == Frame::RAS)
    for (Vec3& p : mesh.points)
      p = FlipRasLps(p);
  if (frame)
    *frame = f;
  return mesh;
}

SurfaceMesh FromPolyData(vtkPolyData* polyData, const std::string& name)
{
  if (!polyData || polyData->GetNumberOfPolys() == 0)
    throw Error(name + ": not a mesh (no polygons)");
  RequireValidIds(polyData->GetPolys(), polyData->GetNumberOfPoints(), name);
  RequireValidIds(polyData->GetStrips(), polyData->GetNumberOfPoints(), name);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(polyData);
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  triangles->Update();
  vtkPolyData* t = triangles->GetOutput();
  SurfaceMesh out;
  out.points.resize(t->GetNumberOfPoints());
  for (vtkIdType i = 0; i < t->GetNumberOfPoints(); ++i)
  {
    t->GetPoint(i, out.points[i].data());
    for (double c : out.points[i])
      if (!std::isfinite(c))
        throw Error(name + ": non-finite (NaN or infinite) vertex coordinates");
  }
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  auto polys = t->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    if (n == 3)
      out.triangles.push_back({int(ids[0]), int(ids[1]), int(ids[2])});
  if (out.triangles.empty())
    throw Error(name + ": not a mesh (no triangles)");
  return out;
}

/// Throws Error naming `path` if the XML `text` nests more than `maxDepth` elements (VTK's XML element
/// tree recurses, so a deep file overflows the stack) or holds a tag, with its attributes, longer than
/// `maxTag` bytes (expat rescans a token on every buffer refill: a huge attribute takes quadratic time).
/// Comments, CDATA, declarations and quoted values are skipped as XML defines them.
void RequireXmlShape(const std::string& text, const std::string& path, int maxDepth, std::size_t maxTag)
{
  int depth = 0;
  for (std::size_t i = text.find('<'); i != std::string::npos && i + 1 < text.size(); i = text.find('<', i))
  {
    const char next = text[i + 1];
    const char* close = text.compare(i, 4, "<!--") == 0 ? "-->" : text.compare(i, 9, "<![CDATA[") == 0 ? "]]>" : ">";
    if (next == '!' || next == '?' || next == '/')
    {
      depth -= next == '/';
      i = text.find(close, i + 1);
      continue;
    }
    std::size_t j = i + 1;
    for (char quote = 0; j < text.size() && (quote || text[j] != '>'); ++j)
      if (quote ? text[j] == quote : (text[j] == '"' || text[j] == '\''))
        quote = quote ? 0 : text[j];
    if (j - i > maxTag)
      throw Error(path + ": an XML element's tag and attributes take more than " + std::to_string(maxTag >> 20) +
                  " MB (a corrupt or hostile file)");
    if (text[j - 1] != '/' && ++depth > maxDepth)
      throw Error(path + ": XML elements nested more than " + std::to_string(maxDepth) +
                  " deep (a corrupt or hostile file)");
    i = j;
  }
}

void ReadXmlFile(vtkXMLReader* reader, const std::string& path, const std::string& what)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw Error(path + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(path + ": is not a regular file (a folder, FIFO or device), not a " + what + " file");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  const std::string text = ec ? std::string() : ReadPrefix(path, bytes);
  const std::string xml = text.substr(0, text.find("<AppendedData")); // raw appended bytes are no XML
  RequireXmlShape(xml, path, kMaxXmlDepth, kMaxXmlTag);
  RequireXmlCountsFit(xml, bytes, path);
  RequireXmlUniqueArrayNames(xml, path);
  reader->SetFileName(path.c_str());
  try
  {
    reader->Update();
  }
  catch (const std::bad_alloc&)
  {
    throw Error(path + ": not a readable " + what + " (its data claims more memory than there is: corrupt?)");
  }
  if (reader->GetErrorCode() != 0)
    throw Error(path + ": not a readable " + what);
}

SurfaceMesh ReadSurfaceMesh(const std::string& path, std::optional<Frame>* tag)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw Error(path + ": no such file");
  if (fs::is_directory(path, ec))
    throw Error(path + ": is a directory, not a mesh file");
  if (!fs::is_regular_file(path, ec))
    throw Error(path + ": is not a regular file (a FIFO, device or socket), not a mesh file");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec || bytes == 0)
    throw Error(path + ": empty file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe)
    throw Error(path + ": cannot be opened for reading");

  const std::string ext = Extension(path);
  const QuietVtkWarnings quiet;
  if (tag)
    *tag = FileHeaderTag(path, ext);
  if (ext == ".stl")
    return ReadStl(path, bytes);
  if (ext == ".obj")
    return ReadObj(path);
  if (ext == ".ply")
    return ReadPly(path);
  if (ext == ".off")
    return ReadOff(path);
  if (ext == ".vtk")
    return ReadLegacyVtk(path);
  if (ext != ".vtp")
    throw Error(path + ": unsupported mesh format '" + ext + "' (use STL, OBJ, PLY, OFF, VTK or VTP)");
  vtkNew<vtkXMLPolyDataReader> xml;
  if (!xml->CanReadFile(path.c_str()))
    throw Error(path + ": not a VTK XML PolyData file");
  ReadXmlFile(xml, path, "VTP mesh");
  if (auto* space = vtkStringArray::SafeDownCast(xml->GetOutput()->GetFieldData()->GetAbstractArray("SPACE"));
      tag && space && space->GetNumberOfValues() > 0)
    *tag = HeaderTag("SPACE=" + space->GetValue(0));
  return FromPolyData(xml->GetOutput(), path);
}

} // namespace medialabc
