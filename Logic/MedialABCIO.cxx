// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MedialABCIO.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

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

SurfaceMesh ReadOff(const std::string& path)
{
  OpenMesh::TriMesh_ArrayKernelT<> mesh;
  if (!OpenMesh::IO::read_mesh(mesh, path))
    throw Error(path + ": not a readable OFF mesh");
  SurfaceMesh out;
  for (const auto& v : mesh.vertices())
  {
    const auto p = mesh.point(v);
    out.points.push_back({p[0], p[1], p[2]});
  }
  for (const auto& f : mesh.faces())
  {
    std::array<int, 3> t{};
    int k = 0;
    for (const auto& v : mesh.fv_range(f))
      if (k < 3)
        t[k++] = v.idx();
    out.triangles.push_back(t);
  }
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
