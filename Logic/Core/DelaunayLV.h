// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `tets-lv` (its default method): the LV's tets as the cells of the Delaunay triangulation of
// its surface vertices that lie inside the surface. The LV's tets carry only a volume and a nearest
// node (§5.3), so they need not conform to the surface as the CDT does: where a surface triangle is
// not a Delaunay facet, a cell that straddles it is kept when its centroid lies inside.
#pragma once

#include "Types.h"

#include <string>

namespace medialabc {

/// How InteriorDelaunay classified the cells, for tests and reports.
struct InteriorDelaunayStats
{
  int cells = 0;            // finite Delaunay cells
  int missingFacets = 0;    // surface triangles that are not Delaunay facets
  int exactTests = 0;       // cells classified by an exact side-of-surface test of their centroid
  bool fellBack = false;    // the flood disagreed with a surface facet: every cell was tested exactly
};

/// The cells of DT(surface vertices) (CGAL's Delaunay_triangulation_3, spatially sorted insertion)
/// whose centroid lies inside the closed, outward-oriented, self-intersection-free `surface`; the
/// points are the surface's, with the same ids, and the tets come in Morton order (SortTetsSpatially).
///
/// Every side is exact. A cell that meets no surface triangle except along its own facets lies on
/// one side (a sliver of rounding's thickness on a flat face may then hold its rounded centroid on
/// the other): it takes the side of a surface facet it has (from the facet's orientation) or, across
/// facets that are not surface triangles, of its neighbours (a flood from the infinite cells). Only
/// the cells that a surface triangle which is not a Delaunay facet cuts (or overlaps along a facet)
/// are tested one by one, by CGAL's Side_of_triangle_mesh on their centroid. O(n log n) for n
/// vertices plus O(log F) per tested cell. Should the flood ever disagree with a surface facet, every
/// cell is tested (InteriorDelaunayStats::fellBack). Throws Error naming `file` if the vertices span
/// no volume or coincide.
TetMesh InteriorDelaunay(const SurfaceMesh& surface, const std::string& file, InteriorDelaunayStats* stats = nullptr);

/// Per surface triangle, the tet that has it as a face (BoundaryFaceTets) or, for a triangle that is
/// no tet's face, the tet at one of its corners whose centroid is nearest the triangle's: the tet
/// whose label the triangle shows. -1 only where no tet touches the triangle.
std::vector<int> SurfaceFaceTets(const TetMesh& mesh, const SurfaceMesh& surface);

} // namespace medialabc
