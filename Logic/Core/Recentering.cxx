// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Recentering.h"

#include "Parallel.h"
#include "TetWalk.h"
#include "TreeUtils.h"

#include <limits>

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

std::vector<Vec3> Recenter(const Tree& shaved, const Tree& axis, const std::vector<Vec3>& position,
                           const SurfaceQuery& surface, const TetMesh& tets, const RecenterOptions& options,
                           RecenterCache* cache)
{
  const Children children = BuildChildren(shaved), axisChildren = BuildChildren(axis);
  auto up = [&](int n, int steps) {
    for (int s = 0; s < steps && shaved.parent[n] >= 0; ++s)
      n = shaved.parent[n];
    return n;
  };
  auto down = [&](int n, int steps) {
    for (int s = 0; s < steps && children.Count(n) == 1; ++s)
      n = *children.begin(n);
    return n;
  };

  RecenterCache local;
  RecenterCache& c = cache ? *cache : local;
  if (c.key.size() != position.size())
  {
    c.key.assign(position.size(), {-1, -1});
    c.centre.assign(position.size(), Vec3{0, 0, 0});
    c.clearance.assign(position.size(), 0.0);
  }
  // Centred: the chain nodes of the shaved tree, and the axis's chain nodes that were junctions
  // there (a pruned spur's). Tangents and smoothing follow the shaved tree's chains, so a node's
  // place never depends on which of its neighbours straightening and pruning keep: a θ_max change
  // moves no node, it only drops some.
  std::vector<int> nodes, junctions, cast;
  for (int n = 0; n < int(shaved.parent.size()); ++n)
  {
    const bool chain = shaved.parent[n] >= 0 && children.Count(n) <= 1;
    const bool formerJunction =
      !chain && shaved.parent[n] >= 0 && axis.parent[n] >= 0 && axisChildren.Count(n) <= 1;
    if (!chain && !formerJunction)
      continue;
    (chain ? nodes : junctions).push_back(n);
    const std::array<int, 2> key{up(n, options.tangentReach), down(n, options.tangentReach)};
    if (c.key[n] != key)
    {
      c.key[n] = key;
      cast.push_back(n);
    }
  }
  // Walks and wall distances are const queries, safe in parallel. A move shorter than the wall
  // distance stays inside the node's inscribed ball, hence inside the artery.
  ParallelFor(int(cast.size()), [&](int k) {
    const int n = cast[k];
    const Vec3& p = position[n];
    const int in = LocateTet(tets, n, p);
    const Vec3 t = Normalized(position[c.key[n][1]] - position[c.key[n][0]]);
    Vec3 u, v;
    Frame(t, u, v);
    Vec3 sum{0, 0, 0};
    double nearest = std::numeric_limits<double>::infinity();
    Vec3 hint = p;
    c.centre[n] = p;
    c.clearance[n] = 0.0;
    for (int r = 0; r < options.rays; ++r)
    {
      const double a = 2.0 * M_PI * r / options.rays;
      const Vec3 d = std::cos(a) * u + std::sin(a) * v;
      std::optional<double> h;
      if (in >= 0)
        if (const WalkResult w = Walk(tets, in, p, d, std::numeric_limits<double>::infinity()); w.tet == WalkResult::kLeft)
          h = w.distance;
      if (!h)
        h = surface.RayHit(p, d);
      if (!h)
        return; // the section is not closed around the node: keep it where it is
      sum = sum + (*h) * d;
      if (*h < nearest)
      {
        nearest = *h;
        hint = p + (*h) * d;
      }
    }
    const Vec3 centre = p + (1.0 / options.rays) * sum;
    const double wall = surface.WallDistance(p, hint), move = Distance(centre, p);
    if (move < wall)
    {
      c.centre[n] = centre;
      c.clearance[n] = wall - move;
    }
  });

  std::vector<Vec3> pos = position;
  std::vector<double> clearance(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k)
  {
    pos[nodes[k]] = c.centre[nodes[k]];
    clearance[k] = c.clearance[nodes[k]];
  }
  for (int s = 0; s < options.smoothing; ++s)
  {
    std::vector<Vec3> next = pos;
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      const int n = nodes[k];
      if (children.Count(n) != 1)
        continue;
      const Vec3 candidate = 0.25 * (pos[shaved.parent[n]] + 2.0 * pos[n] + pos[*children.begin(n)]);
      const double move = Distance(candidate, pos[n]);
      if (move < clearance[k])
      {
        next[n] = candidate;
        clearance[k] -= move;
      }
    }
    pos.swap(next);
  }
  for (int n : junctions)
    pos[n] = c.centre[n];
  return pos;
}

} // namespace medialabc
