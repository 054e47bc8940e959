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
  std::vector<std::pair<std::array<int, 3>, int>> owner; // sorted vertex ids of a boundary face, its tet
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int k = 0; k < 4; ++k)
      if (mesh.neighbors[t][k] < 0)
      {
        std::array<int, 3> f;
        for (int j = 0, m = 0; j < 4; ++j)
          if (j != k)
            f[m++] = mesh.tets[t][j];
        std::sort(f.begin(), f.end());
        owner.push_back({f, int(t)});
      }
  std::sort(owner.begin(), owner.end());
  std::vector<int> result(surface.triangles.size(), -1);
  for (std::size_t i = 0; i < surface.triangles.size(); ++i)
  {
    std::array<int, 3> f = surface.triangles[i];
    std::sort(f.begin(), f.end());
    const auto it = std::lower_bound(owner.begin(), owner.end(), std::make_pair(f, -1));
    if (it != owner.end() && it->first == f)
      result[i] = it->second;
  }
  return result;
}

} // namespace medialabc
