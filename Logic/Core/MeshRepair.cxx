// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MeshRepair.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <sstream>

namespace medialabc {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

std::string Words(std::size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

} // namespace

SurfaceMesh RepairMesh(const SurfaceMesh& mesh, const RepairOptions& options, std::vector<std::string>& report)
{
  std::vector<Point> points;
  for (const Vec3& p : mesh.points)
    points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : mesh.triangles)
    polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});

  PMP::repair_polygon_soup(points, polygons);
  if (!PMP::orient_polygon_soup(points, polygons))
    report.push_back("split non-manifold vertices or edges apart to orient the triangles consistently");
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);

  const std::size_t before = num_faces(m);
  const std::size_t dropped = PMP::keep_largest_connected_components(m, 1);
  if (dropped > 0)
  {
    m.collect_garbage();
    report.push_back("kept the largest of " + Words(dropped + 1, "component", "components") + ", dropping " +
                     Words(before - num_faces(m), "face", "faces"));
  }

  std::vector<Mesh::Halfedge_index> holes;
  PMP::extract_boundary_cycles(m, std::back_inserter(holes));
  int filled = 0, tooLarge = 0;
  for (Mesh::Halfedge_index h : holes)
  {
    int edges = 0;
    double perimeter = 0;
    for (Mesh::Halfedge_index e : CGAL::halfedges_around_face(h, m))
    {
      ++edges;
      perimeter += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
    }
    if (edges > options.maxHoleEdges)
    {
      ++tooLarge;
      continue;
    }
    std::vector<Mesh::Face_index> faces;
    std::vector<Mesh::Vertex_index> vertices;
    PMP::triangulate_refine_and_fair_hole(m, h, std::back_inserter(faces), std::back_inserter(vertices));
    std::ostringstream line;
    line.precision(3);
    line << "filled a hole of " << edges << " edges (" << perimeter << " mm around) with " << faces.size()
         << " triangles";
    report.push_back(line.str());
    ++filled;
  }
  if (tooLarge > 0)
    report.push_back("left " + Words(std::size_t(tooLarge), "hole", "holes") + " with more than " +
                     std::to_string(options.maxHoleEdges) + " edges open");

  if (PMP::does_self_intersect(m))
  {
    std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
    PMP::self_intersections(m, std::back_inserter(pairs));
    const bool fixed = PMP::experimental::remove_self_intersections(m);
    m.collect_garbage();
    report.push_back(std::string(fixed ? "removed " : "tried to remove ") + Words(pairs.size(), "self-intersecting face pair", "self-intersecting face pairs") +
                     " by local remeshing");
  }
  if (CGAL::is_closed(m) && !PMP::is_outward_oriented(m))
  {
    PMP::reverse_face_orientations(m);
    report.push_back("reversed the orientation (triangles faced inward)");
  }

  SurfaceMesh out;
  std::vector<int> id(m.number_of_vertices() + m.number_of_removed_vertices(), -1);
  for (Mesh::Vertex_index v : m.vertices())
  {
    id[v] = int(out.points.size());
    const Point& p = m.point(v);
    out.points.push_back({p.x(), p.y(), p.z()});
  }
  for (Mesh::Face_index f : m.faces())
  {
    std::array<int, 3> t{};
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m))
      if (k < 3)
        t[k++] = id[v];
    out.triangles.push_back(t);
  }
  return out;
}

} // namespace medialabc
