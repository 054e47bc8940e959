// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `check`: the verdicts on tiny meshes whose counts are known by construction: a tetrahedron,
// a cube, a ring of cubes (genus 1), a cube with a hole, with a flipped face, inward, as a triangle
// soup, in metres, two pieces, two cubes meeting along an edge, a cube pushed through itself.
#include "MeshCheck.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace medialabc;
using medialabc::testing::VoxelSurface;

namespace {

MeshDiagnostics Check(const SurfaceMesh& mesh)
{
  MeshDiagnostics diag;
  const SurfaceMesh clean = CleanMesh(mesh, diag);
  return Diagnose(clean, diag);
}

/// The unit corner tetrahedron, faces outward.
SurfaceMesh Tetrahedron()
{
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

SurfaceMesh UnitCube() { return VoxelSurface({{0, 0, 0}}); }

bool StartsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

} // namespace

TEST(MeshCheck, TetrahedronIsAClosedGenusZeroSurface)
{
  const MeshDiagnostics d = Check(Tetrahedron());
  EXPECT_EQ(d.vertices, 4);
  EXPECT_EQ(d.edges, 6);
  EXPECT_EQ(d.faces, 4);
  EXPECT_EQ(d.components, 1);
  EXPECT_EQ(d.boundaryEdges, 0);
  EXPECT_EQ(d.nonManifoldEdges, 0);
  EXPECT_EQ(d.inconsistentEdges, 0);
  EXPECT_EQ(d.selfIntersections, 0);
  EXPECT_EQ(d.genus, 0);
  EXPECT_NEAR(d.volume, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(d.area, 1.5 + std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_TRUE(d.IsClosedManifold());
  EXPECT_TRUE(d.warnings.empty()) << ::testing::PrintToString(d.warnings);
  EXPECT_EQ(Problem(d), "");
}

TEST(MeshCheck, CubeAndRingOfCubesHaveGenusZeroAndOne)
{
  const MeshDiagnostics cube = Check(UnitCube());
  EXPECT_EQ(cube.vertices, 8);
  EXPECT_EQ(cube.edges, 18);
  EXPECT_EQ(cube.faces, 12);
  EXPECT_EQ(cube.genus, 0);
  EXPECT_EQ(cube.selfIntersections, 0);
  EXPECT_NEAR(cube.volume, 1.0, 1e-12);
  EXPECT_NEAR(cube.area, 6.0, 1e-12);
  EXPECT_EQ(cube.boundsMin, (Vec3{0, 0, 0}));
  EXPECT_EQ(cube.boundsMax, (Vec3{1, 1, 1}));
  EXPECT_EQ(Problem(cube), "");

  // Eight cubes around an empty middle one: a torus of 32 corners, 32 squares (64 triangles),
  // V - E + F = 32 - 96 + 64 = 0.
  const MeshDiagnostics ring =
      Check(VoxelSurface({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 1, 0}, {0, 2, 0}, {1, 2, 0}, {2, 2, 0}}));
  EXPECT_EQ(ring.vertices, 32);
  EXPECT_EQ(ring.edges, 96);
  EXPECT_EQ(ring.faces, 64);
  EXPECT_TRUE(ring.IsClosedManifold());
  EXPECT_EQ(ring.selfIntersections, 0);
  EXPECT_EQ(ring.genus, 1);
  EXPECT_NEAR(ring.volume, 8.0, 1e-12);
  ASSERT_EQ(ring.warnings.size(), 1u);
  EXPECT_TRUE(StartsWith(ring.warnings[0], "genus 1:")) << ring.warnings[0];
  EXPECT_EQ(Problem(ring), ""); // a handle is a warning: its cycle is cut later
}

TEST(MeshCheck, HolesAreCountedAsBoundaryEdgesAndLoops)
{
  SurfaceMesh oneTriangle = UnitCube();
  oneTriangle.triangles.erase(oneTriangle.triangles.begin());
  const MeshDiagnostics a = Check(oneTriangle);
  EXPECT_EQ(a.boundaryEdges, 3);
  EXPECT_EQ(a.boundaryLoops, 1);
  EXPECT_FALSE(a.IsClosedManifold());
  EXPECT_EQ(a.genus, -1);
  EXPECT_EQ(a.selfIntersections, -1);
  EXPECT_TRUE(StartsWith(Problem(a), "not watertight: 3 boundary edges in 1 holes")) << Problem(a);

  // VoxelSurface writes the faces -x, +x, -y, +y, -z, +z, two triangles each: the -x and +x squares
  // removed leave two square holes of four edges each.
  SurfaceMesh twoSquares = UnitCube();
  twoSquares.triangles.erase(twoSquares.triangles.begin(), twoSquares.triangles.begin() + 4);
  const MeshDiagnostics b = Check(twoSquares);
  EXPECT_EQ(b.boundaryEdges, 8);
  EXPECT_EQ(b.boundaryLoops, 2);
  EXPECT_EQ(b.components, 1);
  EXPECT_TRUE(StartsWith(Problem(b), "not watertight: 8 boundary edges in 2 holes")) << Problem(b);
}

TEST(MeshCheck, AFlippedFaceMakesItsThreeEdgesInconsistent)
{
  SurfaceMesh cube = UnitCube();
  std::swap(cube.triangles[5][1], cube.triangles[5][2]);
  const MeshDiagnostics d = Check(cube);
  EXPECT_EQ(d.boundaryEdges, 0);
  EXPECT_EQ(d.nonManifoldEdges, 0);
  EXPECT_EQ(d.inconsistentEdges, 3);
  EXPECT_FALSE(d.IsClosedManifold());
  EXPECT_TRUE(StartsWith(Problem(d), "inconsistent orientation: 3 edges")) << Problem(d);
}

TEST(MeshCheck, AnInwardSurfaceIsConsistentAndTurnedOutward)
{
  const SurfaceMesh inward = Flipped(UnitCube());
  const MeshDiagnostics d = Check(inward);
  EXPECT_EQ(d.inconsistentEdges, 0);
  EXPECT_NEAR(d.volume, -1.0, 1e-12);
  EXPECT_EQ(Problem(d), "");

  MeshDiagnostics checked;
  const SurfaceMesh out = CheckedSurface(inward, "inward.stl", false, checked);
  EXPECT_NEAR(checked.volume, 1.0, 1e-12);
  EXPECT_NEAR(Check(out).volume, 1.0, 1e-12);
  ASSERT_EQ(checked.warnings.size(), 1u);
  EXPECT_TRUE(StartsWith(checked.warnings[0], "triangles faced inward")) << checked.warnings[0];
}

TEST(MeshCheck, DuplicateVerticesDegenerateAndRepeatedFacesAreCleanedAway)
{
  // As an STL stores it: three corners per triangle, 36 points for the cube's 8.
  const SurfaceMesh cube = UnitCube();
  SurfaceMesh soup;
  for (const auto& t : cube.triangles)
  {
    const int base = int(soup.points.size());
    for (int v : t)
      soup.points.push_back(cube.points[v]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  // A face with a repeated corner, one on three collinear points (the middle one, the centre of the
  // -x face, on no other face), and the first triangle again in another rotation.
  const int middle = int(soup.points.size());
  soup.points.push_back(0.5 * (soup.points[0] + soup.points[1]));
  soup.triangles.push_back({0, 0, 1});
  soup.triangles.push_back({0, middle, 1});
  soup.triangles.push_back({soup.triangles[0][1], soup.triangles[0][2], soup.triangles[0][0]});
  const MeshDiagnostics d = Check(soup);
  EXPECT_EQ(d.mergedVertices, 28);
  EXPECT_EQ(d.degenerateFaces, 2);
  EXPECT_EQ(d.duplicateFaces, 1);
  EXPECT_EQ(d.vertices, 8); // the collinear face's middle point went with it
  EXPECT_EQ(d.faces, 12);
  EXPECT_TRUE(d.IsClosedManifold());
  EXPECT_NEAR(d.volume, 1.0, 1e-12);
  EXPECT_EQ(Problem(d), "");
}

TEST(MeshCheck, TwoPiecesAreRefusedAsNotOnePiece)
{
  SurfaceMesh two = UnitCube();
  const SurfaceMesh tet = Tetrahedron();
  const int base = int(two.points.size());
  for (const Vec3& p : tet.points)
    two.points.push_back(p + Vec3{5, 0, 0});
  for (const auto& t : tet.triangles)
    two.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  const MeshDiagnostics d = Check(two);
  EXPECT_EQ(d.components, 2);
  EXPECT_TRUE(d.IsClosedManifold());
  EXPECT_EQ(d.genus, 0); // V - E + F = 2 per closed piece
  EXPECT_NEAR(d.volume, 1.0 + 1.0 / 6.0, 1e-12);
  EXPECT_TRUE(StartsWith(Problem(d), "not one piece: 2 connected components")) << Problem(d);
  MeshDiagnostics checked;
  try
  {
    CheckedSurface(two, "two.stl", false, checked);
    FAIL() << "two pieces accepted";
  }
  catch (const Error& e)
  {
    EXPECT_TRUE(StartsWith(e.what(), "two.stl: not one piece")) << e.what();
  }
}

TEST(MeshCheck, CubesMeetingAlongAnEdgeMakeOneNonManifoldEdge)
{
  // The edge x = y = 1 is shared by four faces; its two corners join the cubes into one piece.
  const MeshDiagnostics d = Check(VoxelSurface({{0, 0, 0}, {1, 1, 0}}));
  EXPECT_EQ(d.vertices, 14);
  EXPECT_EQ(d.edges, 35);
  EXPECT_EQ(d.faces, 24);
  EXPECT_EQ(d.components, 1);
  EXPECT_EQ(d.boundaryEdges, 0);
  EXPECT_EQ(d.nonManifoldEdges, 1);
  EXPECT_EQ(d.inconsistentEdges, 0);
  EXPECT_EQ(d.genus, -1);
  EXPECT_TRUE(StartsWith(Problem(d), "not 2-manifold: 1 edges")) << Problem(d);

  // A fin: one more triangle on a cube edge, which three faces then share; the fin's other two
  // edges are boundary edges of one hole.
  SurfaceMesh fin = UnitCube();
  const auto edge = fin.triangles[0];
  fin.points.push_back({-1, -1, -1});
  fin.triangles.push_back({edge[0], edge[2], int(fin.points.size()) - 1});
  const MeshDiagnostics f = Check(fin);
  EXPECT_EQ(f.nonManifoldEdges, 1);
  EXPECT_EQ(f.boundaryEdges, 2);
  EXPECT_EQ(f.boundaryLoops, 1);
}

TEST(MeshCheck, ACubePushedThroughItselfSelfIntersects)
{
  // The corner (1, 1, 1) moved below the bottom face: its three faces pierce it.
  SurfaceMesh cube = UnitCube();
  for (Vec3& p : cube.points)
    if (p == Vec3{1, 1, 1})
      p = {0.5, 0.5, -0.5};
  const MeshDiagnostics d = Check(cube);
  EXPECT_TRUE(d.IsClosedManifold());
  EXPECT_GT(d.selfIntersections, 0);
  EXPECT_TRUE(StartsWith(Problem(d), "self-intersecting")) << Problem(d);
}

TEST(MeshCheck, UnitsAndCoordinates)
{
  // A 0.1 mm cube (diagonal 0.17 mm) is an artery in metres; a 1 mm cube (1.73 mm) is not.
  const MeshDiagnostics small = Check(VoxelSurface({{0, 0, 0}}, 0.1));
  ASSERT_EQ(small.warnings.size(), 1u);
  EXPECT_NE(small.warnings[0].find("metres"), std::string::npos) << small.warnings[0];
  EXPECT_EQ(Problem(small), ""); // a warning, not a refusal
  EXPECT_TRUE(Check(UnitCube()).warnings.empty());

  SurfaceMesh far = UnitCube();
  far.points[3][1] = 2e5;
  MeshDiagnostics checked;
  try
  {
    CheckedSurface(far, "far.stl", false, checked);
    FAIL() << "a vertex 200 m away accepted";
  }
  catch (const Error& e)
  {
    EXPECT_TRUE(StartsWith(e.what(), "far.stl: vertex 3")) << e.what();
  }
}
