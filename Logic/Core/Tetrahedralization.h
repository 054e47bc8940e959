// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `cdt` (paper §3.1): TetGen's constrained Delaunay tetrahedralization of a closed surface.
#pragma once

#include "Types.h"

#include <string>

namespace medialabc {

/// Tetrahedralizes the interior of a closed, oriented, self-intersection-free surface without
/// inserting Steiner points on it (TetGen switches `pYnQ`), so every tet's circumcentre samples
/// the interior Voronoi diagram of the surface vertices. The tets come in Morton order of their
/// centroids (SortTetsSpatially). Throws Error naming `file` if TetGen fails.
TetMesh ConstrainedDelaunay(const SurfaceMesh& surface, const std::string& file);

/// Unsigned volume of the tet a, b, c, d (mm^3).
double TetVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Unsigned volume of tet t.
double TetVolume(const TetMesh& mesh, int t);

/// Centre of mass of tet t.
Vec3 TetCentroid(const TetMesh& mesh, int t);

/// Centre of the circumsphere of tet t; the centroid for a (near-)degenerate tet.
Vec3 TetCircumcentre(const TetMesh& mesh, int t);

} // namespace medialabc
