// SPDX-License-Identifier: AGPL-3.0-or-later
// What --verify checks on a mesh: topology (components, manifold edges and vertices, orientation, boundary
// loops, Euler characteristic), self-intersections and, for arteries, the distance from the true centerline
// to the surface. Brute force or a uniform grid: for meshes of the phantom's size. Internal to MedialABCPhantom.
#ifndef MEDIALABC_PHANTOM_MESH_CHECKS_H
#define MEDIALABC_PHANTOM_MESH_CHECKS_H

#include "PhantomMesh.h"

#include <vector>

namespace medialabc::phantom {

// Combinatorial summary of a triangle mesh (counts of elements and defects).
struct Topology {
  int vertices = 0, edges = 0, faces = 0;
  int boundaryEdges = 0, nonManifoldEdges = 0, misorientedEdges = 0, nonManifoldVertices = 0;
  int boundaryLoops = 0, components = 0;
  int Euler() const { return vertices - edges + faces; }
};

// Full topology report of a mesh.
Topology Analyse(const Mesh& m);

// Number of intersecting face pairs, found with a uniform grid of cell ~2 mean edge lengths.
int CountSelfIntersections(const Mesh& m);

// Largest |distance to the mesh - true radius| (mm) over the centerline points that are not within
// (largest radius + 1 mm) of a junction, where the fillet legitimately widens the surface.
double WorstRadiusError(const Mesh& m, const std::vector<Branch>& tree);

// Smallest signed distance (mm) of any vertex to the epicardium ellipsoid (> 0: all outside).
double MinEpicardiumClearance(const Mesh& m);

} // namespace medialabc::phantom

#endif
