// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MedialABCIO.h"

#include <vtkAbstractPolyDataReader.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObject.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cstring>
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

/// Binary STL: 80-byte header, a 4-byte count, 50 bytes per triangle. ASCII STL starts with "solid"
/// and has "facet" soon after (some binary headers also start with "solid").
void CheckStl(const std::string& path, std::uintmax_t bytes)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(std::min<std::uintmax_t>(bytes, 512), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  const bool ascii = head.rfind("solid", 0) == 0 && head.find("facet") != std::string::npos;
  if (ascii)
    return;
  if (bytes < 84)
    throw Error(path + ": not a mesh (" + std::to_string(bytes) + " bytes is too short for an STL file)");
  std::uint32_t count = 0;
  std::memcpy(&count, head.data() + 80, 4);
  const std::uintmax_t expected = 84 + 50ull * count;
  if (bytes < expected)
    throw Error(path + ": truncated binary STL: " + std::to_string(count) + " triangles need " +
                std::to_string(expected) + " bytes, the file has " + std::to_string(bytes));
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
  for (const Vec3& p : out.points)
    for (double c : p)
      if (!std::isfinite(c))
        throw Error(path + ": non-finite (NaN or infinite) vertex coordinates");
  if (out.triangles.empty())
    throw Error(path + ": not a mesh (no triangles)");
  return out;
}

} // namespace

SurfaceMesh FromPolyData(vtkPolyData* polyData, const std::string& name)
{
  if (!polyData || polyData->GetNumberOfPolys() == 0)
    throw Error(name + ": not a mesh (no polygons)");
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

SurfaceMesh ReadSurfaceMesh(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw Error(path + ": no such file");
  if (fs::is_directory(path, ec))
    throw Error(path + ": is a directory, not a mesh file");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec || bytes == 0)
    throw Error(path + ": empty file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe)
    throw Error(path + ": cannot be opened for reading");

  const std::string ext = Extension(path);
  vtkSmartPointer<vtkAbstractPolyDataReader> reader;
  vtkSmartPointer<vtkXMLPolyDataReader> xml;
  vtkSmartPointer<vtkPolyDataReader> legacy;
  vtkObject::GlobalWarningDisplayOff(); // VTK's own messages would be a second, less clear line
  vtkPolyData* output = nullptr;
  if (ext == ".stl")
  {
    CheckStl(path, bytes);
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->MergingOff(); // `check` merges exactly and reports how many it merged
    reader = r;
  }
  else if (ext == ".obj")
    reader = vtkSmartPointer<vtkOBJReader>::New();
  else if (ext == ".ply")
    reader = vtkSmartPointer<vtkPLYReader>::New();
  else if (ext == ".off")
    return ReadOff(path);
  else if (ext == ".vtp")
    xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  else if (ext == ".vtk")
    legacy = vtkSmartPointer<vtkPolyDataReader>::New();
  else
    throw Error(path + ": unsupported mesh format '" + ext + "' (use STL, OBJ, PLY, OFF, VTK or VTP)");

  if (reader)
  {
    reader->SetFileName(path.c_str());
    reader->Update();
    if (reader->GetErrorCode() != 0)
      throw Error(path + ": not a readable " + ext.substr(1) + " mesh");
    output = reader->GetOutput();
  }
  else if (xml)
  {
    if (!xml->CanReadFile(path.c_str()))
      throw Error(path + ": not a VTK XML PolyData file");
    xml->SetFileName(path.c_str());
    xml->Update();
    if (xml->GetErrorCode() != 0)
      throw Error(path + ": not a readable VTP mesh");
    output = xml->GetOutput();
  }
  else
  {
    legacy->SetFileName(path.c_str());
    if (!legacy->IsFilePolyData())
      throw Error(path + ": not a legacy VTK polydata file");
    legacy->Update();
    if (legacy->GetErrorCode() != 0)
      throw Error(path + ": not a readable VTK mesh");
    output = legacy->GetOutput();
  }
  return FromPolyData(output, path);
}

} // namespace medialabc
