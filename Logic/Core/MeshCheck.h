// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `check`: merge duplicate vertices and measure what the later stages rely on
// (one component, watertight, 2-manifold, no self-intersections, genus, plausible units).
#pragma once

#include "Types.h"

#include <string>
#include <vector>

namespace medialabc {

struct MeshDiagnostics
{
  int vertices = 0;
  int edges = 0;
  int faces = 0;
  int mergedVertices = 0;      // duplicate vertices merged on reading (STL stores each triangle's corners)
  int degenerateFaces = 0;     // faces with a repeated vertex or zero area, dropped
  int duplicateFaces = 0;      // faces on the same three vertices as an earlier face, dropped
  int components = 0;
  int boundaryEdges = 0;
  int boundaryLoops = 0;
  int nonManifoldEdges = 0;    // edges shared by more than two faces
  int inconsistentEdges = 0;   // interior edges whose two faces traverse them in the same direction
  int selfIntersections = -1;  // intersecting face pairs; -1 when not computed (mesh not a closed manifold)
  int genus = -1;              // from Euler V-E+F = 2-2g per closed component; -1 when not closed
  double volume = 0.0;         // signed, mm^3; negative means inward-facing triangles
  double area = 0.0;           // mm^2
  Vec3 boundsMin{0, 0, 0};
  Vec3 boundsMax{0, 0, 0};
  std::vector<std::string> warnings;
  std::vector<std::string> repairs;  // what `--repair` changed, one line each

  bool IsClosedManifold() const { return boundaryEdges == 0 && nonManifoldEdges == 0 && inconsistentEdges == 0; }
};

/// Merges vertices with identical coordinates and drops degenerate and duplicate faces, counting each in `diag`.
SurfaceMesh CleanMesh(const SurfaceMesh& mesh, MeshDiagnostics& diag);

/// Measures a cleaned mesh. Self-intersections are counted with CGAL only when the mesh is a closed
/// 2-manifold (a prerequisite of the halfedge structure). O(F log F).
MeshDiagnostics Diagnose(const SurfaceMesh& mesh, MeshDiagnostics diag = {});

/// The first problem that makes the mesh unusable for a CDT, in a user's words; empty if none.
std::string Problem(const MeshDiagnostics& diag);

/// Throws Error naming `file` and the first problem that makes the mesh unusable for a CDT.
void RequireUsable(const MeshDiagnostics& diag, const std::string& file);

/// The whole stage `check`: clean, diagnose, repair when asked and needed (RepairMesh), refuse what
/// stays unusable, and turn an all-inward mesh outward. Returns the surface the CDT gets.
SurfaceMesh CheckedSurface(const SurfaceMesh& raw, const std::string& file, bool repair, MeshDiagnostics& diag);

/// The mesh with every triangle's orientation reversed (fixes an all-inward mesh).
SurfaceMesh Flipped(const SurfaceMesh& mesh);

} // namespace medialabc
