// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ArterySegmentation.h"

#include "NodeLocator.h"
#include "Tetrahedralization.h"

#include <algorithm>

namespace medialabc {

std::vector<int> NearestNodes(const std::vector<Vec3>& queries, const std::vector<int>& axisNodes,
                              const std::vector<Vec3>& position)
{
  return NodeLocator(position, axisNodes).Nearest(queries);
}

std::vector<int> AssignTetsToNearestNode(const TetMesh& mesh, const std::vector<int>& axisNodes,
                                         const std::vector<Vec3>& position, NearestAssignment* update)
{
  std::vector<Vec3> centres(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    centres[t] = TetCentroid(mesh, int(t));
  return update ? update->Assign(centres, position, axisNodes) : NodeLocator(position, axisNodes).Nearest(centres);
}

std::vector<int> BoundaryFaceTets(const TetMesh& mesh, const SurfaceMesh& surface)
{
  // Surface triangles grouped by their smallest vertex id (a counting sort, linear): a boundary face
  // of a tet is looked up among the few triangles at its own smallest vertex.
  auto sorted = [](std::array<int, 3> f) {
    std::sort(f.begin(), f.end());
    return f;
  };
  const std::size_t vertices = std::max(mesh.points.size(), surface.points.size());
  std::vector<std::array<int, 3>> key(surface.triangles.size());
  std::vector<int> offset(vertices + 1, 0);
  for (std::size_t i = 0; i < key.size(); ++i)
  {
    key[i] = sorted(surface.triangles[i]);
    ++offset[key[i][0] + 1];
  }
  for (std::size_t v = 0; v < vertices; ++v)
    offset[v + 1] += offset[v];
  std::vector<int> atVertex(key.size()), next(offset.begin(), offset.end() - 1);
  for (std::size_t i = 0; i < key.size(); ++i)
    atVertex[next[key[i][0]]++] = int(i);

  std::vector<int> result(surface.triangles.size(), -1);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int k = 0; k < 4; ++k)
      if (mesh.neighbors[t][k] < 0)
      {
        const auto& v = mesh.tets[t];
        const std::array<int, 3> f = sorted({v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4]});
        if (std::size_t(f[0]) >= vertices)
          continue;
        for (int j = offset[f[0]]; j < offset[f[0] + 1]; ++j)
          if (key[atVertex[j]] == f && result[atVertex[j]] < 0)
            result[atVertex[j]] = int(t);
      }
  return result;
}

} // namespace medialabc
