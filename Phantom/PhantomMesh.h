// SPDX-License-Identifier: AGPL-3.0-or-later
// Triangle meshes of the phantom in flat arrays, their conversion to and from vtkPolyData and STL.
// Internal to MedialABCPhantom.
#ifndef MEDIALABC_PHANTOM_PHANTOM_MESH_H
#define MEDIALABC_PHANTOM_PHANTOM_MESH_H

#include "PhantomTruth.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace medialabc::phantom {

// Triangle mesh: xyz holds 3 coordinates per vertex (mm), tri 3 vertex indices per face.
struct Mesh {
  std::vector<double> xyz;
  std::vector<int> tri;
};

inline int VertexCount(const Mesh& m) { return static_cast<int>(m.xyz.size() / 3); }
inline int FaceCount(const Mesh& m) { return static_cast<int>(m.tri.size() / 3); }
inline Point VertexAt(const Mesh& m, int v) { return {m.xyz[3 * v], m.xyz[3 * v + 1], m.xyz[3 * v + 2]}; }

// Drops degenerate faces and unreferenced vertices, renumbering the rest in order.
Mesh Compact(const Mesh& m);

// Triangles of a vtkPolyData (other cells ignored), compacted.
Mesh FromPolyData(vtkPolyData* pd);

// Triangle vtkPolyData for the STL writer.
vtkSmartPointer<vtkPolyData> ToPolyData(const Mesh& m);

// Enclosed volume (mm^3) by the divergence theorem; positive when faces are counter-clockwise from outside.
double SignedVolume(const Mesh& m);

// Area-weighted unit vertex normals (outward for a positively oriented mesh).
std::vector<Point> VertexNormals(const Mesh& m);

// Binary STL in mm.
void WriteStl(vtkPolyData* surface, const std::string& path);

// Reads an STL back with coincident points merged (as any consumer sees it).
Mesh ReadStl(const std::string& path);

} // namespace medialabc::phantom

#endif
