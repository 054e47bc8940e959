// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Recentering.h"

#include "Parallel.h"
#include "TreeUtils.h"

namespace medialabc {
namespace {

Vec3 Normalized(const Vec3& v)
{
  const double n = Norm(v);
  return n > 0 ? (1.0 / n) * v : Vec3{0, 0, 1};
}

/// Two unit vectors completing t to an orthonormal frame.
void Frame(const Vec3& t, Vec3& u, Vec3& v)
{
  const Vec3 helper = std::abs(t[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  u = Normalized(Cross(t, helper));
  v = Cross(t, u);
}

} // namespace

std::vector<Vec3> Recenter(const Tree& tree, const std::vector<Vec3>& position, const SurfaceQuery& surface,
                           const RecenterOptions& options)
{
  const Children children = BuildChildren(tree);
  const std::vector<int> order = TopDownOrder(tree, children);
  std::vector<Vec3> pos = position;
  auto movable = [&](int n) { return tree.parent[n] >= 0 && children.Count(n) <= 1; };
  auto up = [&](int n, int steps) {
    for (int s = 0; s < steps && tree.parent[n] >= 0; ++s)
      n = tree.parent[n];
    return n;
  };
  auto down = [&](int n, int steps) {
    for (int s = 0; s < steps && children.Count(n) == 1; ++s)
      n = *children.begin(n);
    return n;
  };

  std::vector<int> nodes;
  for (int n : order)
    if (movable(n))
      nodes.push_back(n);
  // A lower bound on each node's wall distance: measured before a move, less the move since, so
  // later moves can be kept inside without another distance query.
  std::vector<double> clearance(nodes.size(), 0.0);
  for (int it = 0; it < options.iterations; ++it)
  {
    // Ray casts and wall distances are const AABB queries, safe in parallel. A move shorter than the
    // wall distance stays inside the node's inscribed ball, hence inside the artery.
    std::vector<Vec3> candidate(nodes.size());
    std::vector<char> closed(nodes.size(), 0);
    ParallelFor(int(nodes.size()), [&](int k) {
      const int n = nodes[k];
      const Vec3 t = Normalized(pos[down(n, options.tangentReach)] - pos[up(n, options.tangentReach)]);
      Vec3 u, v;
      Frame(t, u, v);
      Vec3 sum{0, 0, 0};
      for (int r = 0; r < options.rays; ++r)
      {
        const double a = 2.0 * M_PI * r / options.rays;
        const Vec3 d = std::cos(a) * u + std::sin(a) * v;
        const auto h = surface.RayHit(pos[n], d);
        if (!h)
          return; // the section is not closed around the node (a tip or a junction): keep it
        sum = sum + (*h) * d;
      }
      candidate[k] = pos[n] + (1.0 / options.rays) * sum;
      const double wall = surface.WallDistance(pos[n]), move = Distance(candidate[k], pos[n]);
      closed[k] = move < wall;
      clearance[k] = closed[k] ? wall - move : wall;
    });
    for (std::size_t k = 0; k < nodes.size(); ++k)
      if (closed[k])
        pos[nodes[k]] = candidate[k];
  }
  for (int s = 0; s < options.smoothing; ++s)
  {
    std::vector<Vec3> next = pos;
    ParallelFor(int(nodes.size()), [&](int k) {
      const int n = nodes[k];
      if (children.Count(n) != 1)
        return;
      const Vec3 candidate = 0.25 * (pos[tree.parent[n]] + 2.0 * pos[n] + pos[*children.begin(n)]);
      const double move = Distance(candidate, pos[n]);
      if (move < clearance[k])
      {
        next[n] = candidate;
        clearance[k] -= move;
      }
    });
    pos.swap(next);
  }
  return pos;
}

} // namespace medialabc
