// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MedialABCIO.h"

#include "IO/LegacyVtkReader.h"
#include "IO/ObjReader.h"
#include "IO/OffReader.h"
#include "IO/PlyReader.h"
#include "IO/ReaderSupport.h"
#include "IO/StlReader.h"
#include "IO/VtpReader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace medialabc {
namespace {

std::string Extension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// Where 3D Slicer puts the tag: a binary STL's 80-byte header or an ASCII STL's first line, a PLY
/// header comment, an OBJ comment line, a legacy VTK file's title line.
std::optional<Frame> FileHeaderTag(const std::string& path, const std::string& ext)
{
  const std::string head = io::ReadPrefix(path, 4096);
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
  return io::HeaderTag(header);
}

} // namespace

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
    return io::ReadStl(path, bytes);
  if (ext == ".obj")
    return io::ReadObj(path);
  if (ext == ".ply")
    return io::ReadPly(path);
  if (ext == ".off")
    return io::ReadOff(path);
  if (ext == ".vtk")
    return io::ReadLegacyVtk(path);
  if (ext != ".vtp")
    throw Error(path + ": unsupported mesh format '" + ext + "' (use STL, OBJ, PLY, OFF, VTK or VTP)");
  return io::ReadVtp(path, tag);
}

} // namespace medialabc
