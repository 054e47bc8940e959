// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Propagation.h"

#include "Tetrahedralization.h"

namespace medialabc {

std::vector<int> PropagateAssignment(const TetMesh& mesh, const std::vector<std::pair<int, int>>& seeds,
                                     const std::vector<Vec3>& position, const std::vector<int>& segment,
                                     int maxPasses)
{
  std::vector<int> node(mesh.tets.size(), -1);
  std::vector<int> frontier, next;
  for (const auto& [tet, n] : seeds)
    if (node[tet] < 0)
    {
      node[tet] = n;
      frontier.push_back(tet);
    }
  while (!frontier.empty())
  {
    next.clear();
    for (int t : frontier)
      for (int nb : mesh.neighbors[t])
        if (nb >= 0 && node[nb] < 0)
        {
          node[nb] = node[t];
          next.push_back(nb);
        }
    frontier.swap(next);
  }

  std::vector<Vec3> centre(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    centre[t] = TetCentroid(mesh, int(t));
  for (int pass = 0; pass < maxPasses; ++pass)
  {
    bool changed = false;
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    {
      if (node[t] < 0)
        continue;
      double best = Distance(centre[t], position[node[t]]);
      for (int nb : mesh.neighbors[t])
        if (nb >= 0 && node[nb] >= 0 && segment[node[nb]] != segment[node[t]])
        {
          const double d = Distance(centre[t], position[node[nb]]);
          if (d < best)
          {
            best = d;
            node[t] = node[nb];
            changed = true;
          }
        }
    }
    if (!changed)
      break;
  }
  return node;
}

} // namespace medialabc
