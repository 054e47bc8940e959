// SPDX-License-Identifier: AGPL-3.0-or-later
#include "AdjacencyGraph.h"

#include "Tetrahedralization.h"

namespace medialabc {

AdjacencyGraph BuildAdjacencyGraph(const TetMesh& mesh)
{
  AdjacencyGraph g;
  const int n = int(mesh.tets.size());
  g.position.resize(n);
  for (int t = 0; t < n; ++t)
    g.position[t] = TetCircumcentre(mesh, t);
  g.offset.assign(n + 1, 0);
  for (int t = 0; t < n; ++t)
    for (int nb : mesh.neighbors[t])
      g.offset[t + 1] += (nb >= 0);
  for (int t = 0; t < n; ++t)
    g.offset[t + 1] += g.offset[t];
  g.target.resize(g.offset[n]);
  g.weight.resize(g.offset[n]);
  for (int t = 0; t < n; ++t)
  {
    int k = g.offset[t];
    for (int nb : mesh.neighbors[t])
      if (nb >= 0)
      {
        g.target[k] = nb;
        g.weight[k] = Distance(g.position[t], g.position[nb]);
        ++k;
      }
  }
  return g;
}

std::vector<double> LinkLengths(const Tree& tree, const std::vector<Vec3>& position)
{
  std::vector<double> length(tree.parent.size(), 0.0);
  for (std::size_t n = 0; n < tree.parent.size(); ++n)
    if (tree.parent[n] >= 0)
      length[n] = Distance(position[n], position[tree.parent[n]]);
  return length;
}

} // namespace medialabc
