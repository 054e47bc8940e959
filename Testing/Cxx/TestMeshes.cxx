// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TestMeshes.h"

#include "MedialABCIO.h"

#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkQuadricDecimation.h>

#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace medialabc::testing {

Vec3 Rotate(const Vec3& p)
{
  // Rz(0.7) * Ry(0.4) * Rx(0.3)
  const double cx = std::cos(0.3), sx = std::sin(0.3), cy = std::cos(0.4), sy = std::sin(0.4);
  const double cz = std::cos(0.7), sz = std::sin(0.7);
  const Vec3 a{p[0], cx * p[1] - sx * p[2], sx * p[1] + cx * p[2]};
  const Vec3 b{cy * a[0] + sy * a[2], a[1], -sy * a[0] + cy * a[2]};
  return {cz * b[0] - sz * b[1], sz * b[0] + cz * b[1], b[2]};
}

SurfaceMesh CapsuleUnion(const std::vector<Capsule>& capsules, double h, double reduction)
{
  std::vector<Capsule> rotated;
  Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const Capsule& c : capsules)
  {
    rotated.push_back({Rotate(c.a), Rotate(c.b), c.radius});
    for (const Vec3& p : {rotated.back().a, rotated.back().b})
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], p[k] - c.radius - 3 * h);
        hi[k] = std::max(hi[k], p[k] + c.radius + 3 * h);
      }
  }
  int dims[3];
  for (int k = 0; k < 3; ++k)
    dims[k] = int(std::ceil((hi[k] - lo[k]) / h)) + 1;
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  image->SetOrigin(lo.data());
  image->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfValues(vtkIdType(dims[0]) * dims[1] * dims[2]);
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        const Vec3 p{lo[0] + i * h, lo[1] + j * h, lo[2] + k * h};
        double f = std::numeric_limits<double>::infinity();
        for (const Capsule& c : rotated)
        {
          const Vec3 ab = c.b - c.a;
          const double t = std::clamp(Dot(p - c.a, ab) / Dot(ab, ab), 0.0, 1.0);
          f = std::min(f, Distance(p, c.a + t * ab) - c.radius);
        }
        values->SetValue(id, float(f));
      }
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputConnection(contour->GetOutputPort());
  decimate->SetTargetReduction(reduction);
  decimate->Update();
  return FromPolyData(decimate->GetOutput(), "test capsules");
}

AdjacencyGraph GraphFromEdges(std::vector<Vec3> position, const std::vector<Edge>& edges)
{
  AdjacencyGraph g;
  g.position = std::move(position);
  const int n = g.NodeCount();
  std::vector<std::vector<std::pair<int, double>>> links(n);
  for (const Edge& e : edges)
    links[e.a].push_back({e.b, e.weight}), links[e.b].push_back({e.a, e.weight});
  g.offset.assign(1, 0);
  for (int v = 0; v < n; ++v)
  {
    for (const auto& [t, w] : links[v])
      g.target.push_back(t), g.weight.push_back(w);
    g.offset.push_back(int(g.target.size()));
  }
  return g;
}

SurfaceMesh VoxelSurface(const std::vector<std::array<int, 3>>& cubes, double size)
{
  const std::set<std::array<int, 3>> filled(cubes.begin(), cubes.end());
  std::map<std::array<int, 3>, int> corner;
  SurfaceMesh s;
  auto vertex = [&](const std::array<int, 3>& g) {
    const auto [it, added] = corner.emplace(g, int(s.points.size()));
    if (added)
      s.points.push_back({size * g[0], size * g[1], size * g[2]});
    return it->second;
  };
  // The face of axis a at side 0 or 1; its corners counter-clockwise seen from the +a side.
  constexpr int square[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& c : cubes)
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side)
      {
        std::array<int, 3> across = c;
        across[a] += side ? 1 : -1;
        if (filled.count(across))
          continue;
        int q[4];
        for (int k = 0; k < 4; ++k)
        {
          std::array<int, 3> g = c;
          g[a] += side;
          g[(a + 1) % 3] += square[k][0];
          g[(a + 2) % 3] += square[k][1];
          q[k] = vertex(g);
        }
        if (side)
          s.triangles.insert(s.triangles.end(), {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}});
        else
          s.triangles.insert(s.triangles.end(), {{q[0], q[2], q[1]}, {q[0], q[3], q[2]}});
      }
  return s;
}

TetMesh TetStrip()
{
  TetMesh m;
  for (int i = 0; i < 23; ++i)
    m.points.push_back({double(i), double(i % 2), double((i / 2) % 2)});
  for (int k = 0; k < 20; ++k)
  {
    m.tets.push_back({{k, k + 1, k + 2, k + 3}});
    m.neighbors.push_back({{k + 1 < 20 ? k + 1 : -1, -1, -1, k - 1}});
  }
  return m;
}

} // namespace medialabc::testing
