// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PhantomMesh.h"

#include "PhantomGeometry.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>

#include <stdexcept>

namespace medialabc::phantom {

// Drops degenerate faces and unreferenced vertices, renumbering the rest in order.
Mesh Compact(const Mesh& m) {
  Mesh out;
  std::vector<int> newIndex(VertexCount(m), -1);
  for (std::size_t f = 0; f + 2 < m.tri.size(); f += 3) {
    const int a = m.tri[f], b = m.tri[f + 1], c = m.tri[f + 2];
    if (a == b || b == c || a == c) continue;
    for (int v : {a, b, c}) {
      if (newIndex[v] < 0) {
        newIndex[v] = VertexCount(out);
        for (int k = 0; k < 3; ++k) out.xyz.push_back(m.xyz[3 * v + k]);
      }
      out.tri.push_back(newIndex[v]);
    }
  }
  return out;
}

// Triangles of a vtkPolyData (other cells ignored), compacted.
Mesh FromPolyData(vtkPolyData* pd) {
  Mesh m;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    double p[3];
    pd->GetPoint(i, p);
    m.xyz.insert(m.xyz.end(), p, p + 3);
  }
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    if (n == 3) m.tri.insert(m.tri.end(), {static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2])});
  return Compact(m);
}

// Triangle vtkPolyData for the STL writer.
vtkSmartPointer<vtkPolyData> ToPolyData(const Mesh& m) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int v = 0; v < VertexCount(m); ++v) points->InsertNextPoint(&m.xyz[3 * v]);
  vtkNew<vtkCellArray> polys;
  for (int f = 0; f < FaceCount(m); ++f) {
    const vtkIdType ids[3] = {m.tri[3 * f], m.tri[3 * f + 1], m.tri[3 * f + 2]};
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

// Enclosed volume (mm^3) by the divergence theorem; positive when faces are counter-clockwise from outside.
double SignedVolume(const Mesh& m) {
  double v = 0.0;
  for (int f = 0; f < FaceCount(m); ++f)
    v += Dot(VertexAt(m, m.tri[3 * f]), Cross(VertexAt(m, m.tri[3 * f + 1]), VertexAt(m, m.tri[3 * f + 2])));
  return v / 6.0;
}

// Area-weighted unit vertex normals (outward for a positively oriented mesh).
std::vector<Point> VertexNormals(const Mesh& m) {
  std::vector<Point> n(VertexCount(m), Point{0.0, 0.0, 0.0});
  for (int f = 0; f < FaceCount(m); ++f) {
    const int* t = &m.tri[3 * f];
    const Point a = VertexAt(m, t[0]);
    const Point w = Cross(Sub(VertexAt(m, t[1]), a), Sub(VertexAt(m, t[2]), a));
    for (int k = 0; k < 3; ++k) n[t[k]] = Add(n[t[k]], w);
  }
  for (Point& v : n) v = Normalized(v);
  return n;
}

// Binary STL in mm.
void WriteStl(vtkPolyData* surface, const std::string& path) {
  vtkNew<vtkSTLWriter> writer;
  writer->SetInputData(surface);
  writer->SetFileName(path.c_str());
  writer->SetFileTypeToBinary();
  if (!writer->Write()) throw std::runtime_error(path + ": cannot write");
}

// Reads an STL back with coincident points merged (as any consumer sees it).
Mesh ReadStl(const std::string& path) {
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return FromPolyData(reader->GetOutput());
}

} // namespace medialabc::phantom
