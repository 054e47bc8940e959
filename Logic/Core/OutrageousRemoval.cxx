// SPDX-License-Identifier: AGPL-3.0-or-later
#include "OutrageousRemoval.h"

#include "TetWalk.h"
#include "TreeUtils.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace medialabc {
namespace {

/// The kept nodes in cubes of `cell` mm, to find the kept nodes near a point.
class KeptGrid
{
public:
  explicit KeptGrid(double cell) : cell_(cell) {}
  void Add(int n, const Vec3& p) { cells_[Key(p, 0, 0, 0)].push_back(n); }
  /// Kept nodes within the cubes around p (up to `reach` mm away), nearest first.
  std::vector<int> Near(const Vec3& p, double reach, const std::vector<Vec3>& position) const
  {
    std::vector<std::pair<double, int>> found;
    const int k = int(std::ceil(reach / cell_));
    for (int dx = -k; dx <= k; ++dx)
      for (int dy = -k; dy <= k; ++dy)
        for (int dz = -k; dz <= k; ++dz)
          if (const auto it = cells_.find(Key(p, dx, dy, dz)); it != cells_.end())
            for (int n : it->second)
              if (const double d = Distance(p, position[n]); d <= reach)
                found.push_back({d, n});
    std::sort(found.begin(), found.end());
    std::vector<int> out;
    for (const auto& f : found)
      out.push_back(f.second);
    return out;
  }

private:
  long long Key(const Vec3& p, int dx, int dy, int dz) const
  {
    const long long x = std::llround(std::floor(p[0] / cell_)) + dx, y = std::llround(std::floor(p[1] / cell_)) + dy,
                    z = std::llround(std::floor(p[2] / cell_)) + dz;
    return (x & 0x1FFFFF) | ((y & 0x1FFFFF) << 21) | ((z & 0x1FFFFF) << 42);
  }
  double cell_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

} // namespace

Tree RemoveOutrageous(const Tree& tree, const std::vector<Vec3>& position, const SurfaceQuery& surface,
                      const TetMesh& tets)
{
  Tree out = tree;
  KeptGrid grid(1.0);
  std::vector<int> anchor(tree.parent.size(), -1); // nearest kept ancestor-or-self
  std::vector<int> holder(tree.parent.size(), WalkResult::kFailed); // the tet holding a kept node; negative: not known
  for (int n : TopDownOrder(tree, BuildChildren(tree)))
  {
    const int p = tree.parent[n];
    if (p < 0)
    {
      anchor[n] = n;
      holder[n] = LocateTet(tets, n, position[n]);
      grid.Add(n, position[n]);
      continue;
    }
    const int a = anchor[p];
    // The walk from the anchor ends in a tet exactly when the link stays inside the artery.
    int in = holder[a] >= 0 ? WalkSegment(tets, holder[a], position[a], position[n]) : WalkResult::kFailed;
    bool kept = in >= 0;
    if (in == WalkResult::kFailed && surface.Inside(position[n]) && !surface.Crosses(position[a], position[n]))
    {
      kept = true;
      in = LocateTet(tets, n, position[n]);
    }
    int to = a;
    if (!kept && p != a && surface.Inside(position[n]))
    {
      // Inside, but its parent was dropped and the way to the kept ancestor crosses the wall (past an
      // acute branch's crotch, every later node of that branch would be lost so): it hangs from the
      // nearest kept node it sees instead, within 3 mm.
      for (int c : grid.Near(position[n], 3.0, position))
        if (holder[c] >= 0 && (in = WalkSegment(tets, holder[c], position[c], position[n])) >= 0)
        {
          kept = true, to = c;
          break;
        }
    }
    if (kept)
    {
      out.parent[n] = to;
      anchor[n] = n;
      holder[n] = in;
      grid.Add(n, position[n]);
    }
    else
    {
      out.parent[n] = Tree::kAbsent;
      anchor[n] = a;
    }
  }
  return out;
}

} // namespace medialabc
