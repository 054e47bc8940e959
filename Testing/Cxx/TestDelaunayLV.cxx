// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `tets-lv`, method delaunay (DelaunayLV): on piecewise flat solids whose faces the Delaunay
// cells follow (a cube, an L of cubes, a ring of cubes around a hole, an L-shaped prism whose caps
// are fanned against the Delaunay diagonals) the kept cells fill the volume exactly, also where
// surface triangles are not Delaunay facets; on curved, decimated surfaces the kept cells are the
// cells whose centroid lies inside, and their volume is the surface's within 0.5 %.
#include "DelaunayLV.h"
#include "MeshCheck.h"
#include "SurfaceQuery.h"
#include "TestMeshes.h"
#include "Tetrahedralization.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace medialabc;
using medialabc::testing::Capsule;
using medialabc::testing::CapsuleUnion;
using medialabc::testing::Rotate;
using medialabc::testing::VoxelSurface;

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

double EnclosedVolume(const SurfaceMesh& s)
{
  double v = 0;
  for (const auto& t : s.triangles)
    v += Dot(s.points[t[0]], Cross(s.points[t[1]], s.points[t[2]])) / 6.0;
  return v;
}

std::array<int, 3> Face(const TetMesh& mesh, int t, int k)
{
  const auto& v = mesh.tets[t];
  std::array<int, 3> f{v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4]};
  std::sort(f.begin(), f.end());
  return f;
}

/// The kept tets: the surface's points with their ids, mutual neighbours, every centroid inside (but
/// for slivers of rounding's thickness on a flat face, which the rounded centroid may leave).
double CheckedVolume(const TetMesh& mesh, const SurfaceMesh& surface)
{
  EXPECT_EQ(mesh.points, surface.points);
  EXPECT_EQ(mesh.tets.size(), mesh.neighbors.size());
  const SurfaceQuery query(surface);
  double sum = 0;
  for (int t = 0; t < int(mesh.tets.size()); ++t)
  {
    sum += TetVolume(mesh, t);
    if (TetVolume(mesh, t) > 1e-12)
    {
      EXPECT_TRUE(query.Inside(TetCentroid(mesh, t))) << "tet " << t << " lies outside";
    }
    for (int k = 0; k < 4; ++k)
    {
      const int u = mesh.neighbors[t][k];
      if (u < 0)
        continue;
      int across = 0;
      for (int j = 0; j < 4; ++j)
        across += mesh.neighbors[u][j] == t && Face(mesh, u, j) == Face(mesh, t, k);
      EXPECT_EQ(across, 1) << "tets " << t << " and " << u << " do not name each other across one face";
    }
  }
  return sum;
}

/// A prism of height 1 over the L with corners (0, 0), (3, 0), (3, 1), (1, 1), (1, 2.5), (0, 2.5):
/// its caps fanned from (0, 0), whose skinny triangle (0, 0), (3, 1), (1, 1) is no Delaunay
/// triangle; the sides are rectangles of two triangles each.
SurfaceMesh LPrism()
{
  const std::vector<std::array<double, 2>> corner = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2.5}, {0, 2.5}};
  const int n = int(corner.size());
  SurfaceMesh s;
  for (double z : {0.0, 1.0})
    for (const auto& c : corner)
      s.points.push_back({c[0], c[1], z});
  for (int i = 1; i + 1 < n; ++i)
  {
    s.triangles.push_back({0, i + 1, i});         // bottom, facing -z
    s.triangles.push_back({n, n + i, n + i + 1}); // top, facing +z
  }
  for (int i = 0; i < n; ++i) // the corners run counter-clockwise seen from +z: sides face outward
  {
    const int j = (i + 1) % n;
    s.triangles.push_back({i, j, n + j});
    s.triangles.push_back({i, n + j, n + i});
  }
  return s;
}

SurfaceMesh Rotated(SurfaceMesh s)
{
  for (Vec3& p : s.points)
    p = Rotate(p);
  return s;
}

void ExpectExact(const SurfaceMesh& surface, double volume, int* missing = nullptr)
{
  ASSERT_NEAR(EnclosedVolume(surface), volume, 1e-12 * volume);
  InteriorDelaunayStats stats;
  const TetMesh mesh = InteriorDelaunay(surface, "solid.stl", &stats);
  EXPECT_NEAR(CheckedVolume(mesh, surface), volume, 1e-9 * volume);
  EXPECT_FALSE(stats.fellBack);
  if (missing)
    *missing += stats.missingFacets;
}

} // namespace

TEST(DelaunayLV, CubeIsFilledExactly)
{
  int missing = 0;
  ExpectExact(VoxelSurface({{0, 0, 0}}), 1.0, &missing);
  ExpectExact(Rotated(VoxelSurface({{0, 0, 0}}, 2.0)), 8.0, &missing);
}

TEST(DelaunayLV, NonConvexSolidsAreFilledExactlyWhereTrianglesAreNoDelaunayFacets)
{
  int missing = 0;
  const SurfaceMesh l = LPrism();
  ExpectExact(l, 3 * 1 + 1 * 1.5, &missing);
  EXPECT_GT(missing, 0) << "the fanned caps should hold triangles that are no Delaunay facets";
  ExpectExact(Rotated(l), 4.5, &missing);
  ExpectExact(VoxelSurface({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), 3.0, &missing);
  const std::vector<std::array<int, 3>> ring = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0},
                                                {2, 1, 0}, {0, 2, 0}, {1, 2, 0}, {2, 2, 0}};
  ExpectExact(VoxelSurface(ring), 8.0, &missing); // genus 1: the hole's cells are outside
  ExpectExact(Rotated(VoxelSurface(ring, 1.5)), 8.0 * 1.5 * 1.5 * 1.5, &missing);
}

TEST(DelaunayLV, CurvedSurfacesKeepTheCellsWhoseCentroidIsInside)
{
  // A bent tube and a ring of capsules (genus 1), marching-cubed and decimated like CT meshes.
  const std::vector<std::vector<Capsule>> shapes = {
    {{{0, 0, 0}, {4, 0, 0}, 1.0}, {{4, 0, 0}, {4, 3, 1}, 0.8}},
    {{{0, 0, 0}, {4, 0, 0}, 0.7}, {{4, 0, 0}, {4, 4, 0}, 0.7}, {{4, 4, 0}, {0, 4, 0}, 0.7}, {{0, 4, 0}, {0, 0, 0}, 0.7}}};
  for (const auto& shape : shapes)
  {
    SurfaceMesh s = CapsuleUnion(shape);
    if (EnclosedVolume(s) < 0) // outward, as `check` makes it
      s = Flipped(s);
    InteriorDelaunayStats stats;
    const TetMesh mesh = InteriorDelaunay(s, "tube.stl", &stats);
    EXPECT_GT(stats.missingFacets, 0);
    std::cout << stats.missingFacets << " of " << s.triangles.size() << " triangles no Delaunay facet, " << stats.exactTests
              << " of " << stats.cells << " cells tested exactly" << std::endl;
    EXPECT_FALSE(stats.fellBack);
    EXPECT_LT(stats.exactTests, stats.cells / 2) << "the flood should label most cells";
    const double volume = EnclosedVolume(s);
    EXPECT_NEAR(CheckedVolume(mesh, s) / volume, 1.0, 0.005);
    // Every cell left out has its centroid outside: the brute force over all Delaunay cells keeps
    // as many, of the same volume.
    const SurfaceQuery query(s);
    std::vector<Point> points;
    for (const Vec3& p : s.points)
      points.emplace_back(p[0], p[1], p[2]);
    const CGAL::Delaunay_triangulation_3<Kernel> dt(points.begin(), points.end());
    EXPECT_EQ(int(dt.number_of_finite_cells()), stats.cells);
    int inside = 0;
    double insideVolume = 0;
    for (auto c : dt.finite_cell_handles())
    {
      Vec3 v[4];
      for (int k = 0; k < 4; ++k)
        v[k] = {c->vertex(k)->point().x(), c->vertex(k)->point().y(), c->vertex(k)->point().z()};
      if (query.Inside(0.25 * (v[0] + v[1] + v[2] + v[3])))
      {
        ++inside;
        insideVolume += TetVolume(v[0], v[1], v[2], v[3]);
      }
    }
    EXPECT_EQ(inside, int(mesh.tets.size()));
    double kept = 0;
    for (int t = 0; t < int(mesh.tets.size()); ++t)
      kept += TetVolume(mesh, t);
    EXPECT_NEAR(kept, insideVolume, 1e-9 * insideVolume);
  }
}

TEST(DelaunayLV, EverySurfaceTriangleShowsATet)
{
  SurfaceMesh s = CapsuleUnion({{{0, 0, 0}, {4, 0, 0}, 1.0}});
  if (EnclosedVolume(s) < 0)
    s = Flipped(s);
  const TetMesh mesh = InteriorDelaunay(s, "tube.stl");
  const std::vector<int> faceTet = SurfaceFaceTets(mesh, s);
  ASSERT_EQ(faceTet.size(), s.triangles.size());
  for (std::size_t f = 0; f < faceTet.size(); ++f)
  {
    ASSERT_GE(faceTet[f], 0) << "triangle " << f;
    int shared = 0;
    for (int v : mesh.tets[faceTet[f]])
      shared += std::count(s.triangles[f].begin(), s.triangles[f].end(), v) > 0;
    EXPECT_GE(shared, 1) << "triangle " << f << " shows a tet that does not touch it";
  }
}

TEST(DelaunayLV, FlatSurfaceIsRefused)
{
  SurfaceMesh flat;
  flat.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.triangles = {{0, 1, 2}, {1, 3, 2}, {0, 2, 1}, {1, 2, 3}};
  EXPECT_THROW(InteriorDelaunay(flat, "flat.stl"), Error);
}
