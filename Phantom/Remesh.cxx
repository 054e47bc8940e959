// SPDX-License-Identifier: AGPL-3.0-or-later
// medialabc-remesh: the same surface at another mesh density, to test that the medial axis does not
// depend on it. `--density F` remeshes isotropically (CGAL) to F times the faces (edge length over
// sqrt(F)); `--subdivide N` splits every triangle into four N times (the geometry exactly unchanged,
// the new points coplanar with the old ones).
#include "MedialABCIO.h"
#include "MeshCheck.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include <unistd.h>

namespace {

using namespace medialabc; // Vec3 arithmetic
namespace fs = std::filesystem;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

/// Every triangle split into four at its edge midpoints (shared midpoints merged).
medialabc::SurfaceMesh Subdivide(const medialabc::SurfaceMesh& in)
{
  medialabc::SurfaceMesh out;
  out.points = in.points;
  std::map<std::pair<int, int>, int> midpoint;
  auto mid = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    if (const auto it = midpoint.find(key); it != midpoint.end())
      return it->second;
    out.points.push_back(0.5 * (in.points[a] + in.points[b]));
    return midpoint[key] = int(out.points.size()) - 1;
  };
  for (const auto& t : in.triangles)
  {
    const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({t[1], bc, ab});
    out.triangles.push_back({t[2], ca, bc});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

/// Isotropic remeshing to `density` times the faces.
medialabc::SurfaceMesh Remesh(const medialabc::SurfaceMesh& in, double density)
{
  std::vector<Kernel::Point_3> points;
  for (const medialabc::Vec3& p : in.points)
    points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> soup;
  for (const auto& t : in.triangles)
    soup.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  PMP::orient_polygon_soup(points, soup);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, soup, mesh);
  double total = 0.0;
  for (auto e : mesh.edges())
    total += std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(mesh.halfedge(e))), mesh.point(mesh.target(mesh.halfedge(e)))));
  const double target = total / double(mesh.number_of_edges()) / std::sqrt(density);
  PMP::isotropic_remeshing(CGAL::faces(mesh), target, mesh, CGAL::parameters::number_of_iterations(3));
  mesh.collect_garbage();
  medialabc::SurfaceMesh out;
  for (auto v : mesh.vertices())
    out.points.push_back({mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
  for (auto f : mesh.faces())
  {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[k++] = int(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

void WriteStl(const medialabc::SurfaceMesh& mesh, const std::string& path)
{
  vtkNew<vtkPoints> points;
  for (const medialabc::Vec3& p : mesh.points)
    points->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> cells;
  for (const auto& t : mesh.triangles)
  {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(cells);
  vtkNew<vtkSTLWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(poly);
  writer->SetFileTypeToBinary();
  if (!writer->Write())
    throw medialabc::Error(path + ": could not be written");
}

} // namespace

int main(int argc, char** argv)
{
  const std::string usage = "usage: medialabc-remesh IN.stl OUT.stl (--density F | --subdivide N) [--force]\n"
                            "OUT is written whole or not at all; an existing OUT is replaced only with --force.\n";
  try
  {
    const bool force = argc == 6 && std::string(argv[5]) == "--force";
    if (argc != 5 && !force)
      throw medialabc::Error(usage);
    const std::string option = argv[3], in = argv[1], out = argv[2];
    if (option != "--density" && option != "--subdivide")
      throw medialabc::Error(usage);
    std::size_t used = 0;
    double value = 0.0;
    try
    {
      value = std::stod(argv[4], &used);
    }
    catch (const std::exception&)
    {
    }
    const bool density = option == "--density";
    if (used == 0 || used != std::string(argv[4]).size() ||
        !(density ? value > 0 && value <= 16 : value >= 0 && value <= 3 && value == std::floor(value)))
      throw medialabc::Error(option + (density ? " expects a number in (0, 16]" : " expects 0, 1, 2 or 3") +
                             ", got '" + argv[4] + "'");
    std::error_code ec;
    if (fs::exists(out, ec))
    {
      if (fs::equivalent(out, in, ec))
        throw medialabc::Error(out + ": is the input itself");
      if (!fs::is_regular_file(out, ec))
        throw medialabc::Error(out + ": not a regular file; it is never replaced");
      if (!force)
        throw medialabc::Error(out + ": exists (--force replaces it)");
    }
    const fs::path folder = fs::path(out).parent_path();
    if (!folder.empty() && !fs::is_directory(folder, ec))
      throw medialabc::Error(out + ": its folder does not exist");
    medialabc::MeshDiagnostics diagnostics;
    medialabc::SurfaceMesh mesh = medialabc::CleanMesh(medialabc::ReadSurfaceMesh(in), diagnostics);
    if (density)
      mesh = Remesh(mesh, value);
    else
      for (int k = 0; k < int(value); ++k)
        mesh = Subdivide(mesh);
    // Written beside OUT and renamed over it, so a failure leaves no half-written OUT.
    const std::string partial = out + ".partial-" + std::to_string(getpid()); // not named like a mesh
    try
    {
      WriteStl(mesh, partial);
      fs::rename(partial, out);
    }
    catch (...)
    {
      fs::remove(partial, ec);
      throw;
    }
    std::cout << out << ": " << mesh.points.size() << " vertices, " << mesh.triangles.size() << " faces\n";
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "medialabc-remesh: " << e.what() << (std::string(e.what()).back() == '\n' ? "" : "\n");
    return 1;
  }
}
