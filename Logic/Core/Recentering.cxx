// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Recentering.h"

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

  for (int it = 0; it < options.iterations; ++it)
  {
    std::vector<Vec3> next = pos;
    for (int n : order)
    {
      if (!movable(n))
        continue;
      const Vec3 t = Normalized(pos[down(n, options.tangentReach)] - pos[up(n, options.tangentReach)]);
      Vec3 u, v;
      Frame(t, u, v);
      Vec3 sum{0, 0, 0};
      int hits = 0;
      for (int r = 0; r < options.rays; ++r)
      {
        const double a = 2.0 * M_PI * r / options.rays;
        const Vec3 d = std::cos(a) * u + std::sin(a) * v;
        if (const auto h = surface.RayHit(pos[n], d))
        {
          sum = sum + (*h) * d;
          ++hits;
        }
      }
      if (hits < options.rays)
        continue; // the section is not closed around the node (a tip or a junction): keep it
      const Vec3 candidate = pos[n] + (1.0 / hits) * sum;
      if (Distance(candidate, pos[n]) <= surface.WallDistance(pos[n]) && surface.Inside(candidate))
        next[n] = candidate;
    }
    pos.swap(next);
  }
  for (int s = 0; s < options.smoothing; ++s)
  {
    std::vector<Vec3> next = pos;
    for (int n : order)
      if (movable(n) && children.Count(n) == 1)
      {
        const Vec3 candidate = 0.25 * (pos[tree.parent[n]] + 2.0 * pos[n] + pos[*children.begin(n)]);
        if (surface.Inside(candidate))
          next[n] = candidate;
      }
    pos.swap(next);
  }
  return pos;
}

} // namespace medialabc
