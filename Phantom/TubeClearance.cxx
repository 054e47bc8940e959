// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TubeClearance.h"

#include "CoronaryTree.h"

#include <stdexcept>

namespace medialabc::phantom {

// Junctions of a tree with neighbourhood scale x (largest radius meeting there) + pad mm.
// With `merging`, the neighbourhood also covers the run over which an acute side branch's lumen
// is still merged with its parent's: (r_p + r_c + 1 mm) / sin(take-off angle).
std::vector<Junction> TreeJunctions(const std::vector<Branch>& tree, double scale, double pad, bool merging) {
  std::vector<Junction> out;
  for (const Branch& b : tree) {
    if (b.parent < 0) continue;
    const Branch& parent = tree[b.parent];
    const double r = std::max(parent.radii[b.parentPointIndex], b.radii[0]);
    double reach = scale * r + pad;
    if (merging) {
      const double c = Dot(TangentAt(b, 1), TangentAt(parent, b.parentPointIndex));
      const double sine = std::max(0.2, std::sqrt(std::max(0.0, 1.0 - c * c)));
      reach = std::max(reach, (parent.radii[b.parentPointIndex] + b.radii[0] + 1.0) / sine + pad);
    }
    out.push_back({b.points[0], reach});
  }
  return out;
}

// Bit mask of the junctions whose neighbourhood contains p.
unsigned long long NearJunctions(const Point& p, const std::vector<Junction>& junctions) {
  if (junctions.size() > 64) throw std::logic_error("more than 64 junctions");
  unsigned long long mask = 0;
  for (std::size_t j = 0; j < junctions.size(); ++j)
    if (Dist(p, junctions[j].x) < junctions[j].reach) mask |= 1ull << j;
  return mask;
}

// True if the tubes keep at least `gap` mm of air between each other, except where they meet at a
// shared junction or are neighbours along the same branch (a tree that passes is meshed as intended).
bool TubesClear(const std::vector<const Branch*>& tubes, const std::vector<Junction>& junctions, double gap) {
  std::vector<std::vector<unsigned long long>> masks;
  for (const Branch* b : tubes) {
    masks.emplace_back();
    for (const Point& p : b->points) masks.back().push_back(NearJunctions(p, junctions));
  }
  for (std::size_t a = 0; a < tubes.size(); ++a)
    for (std::size_t c = a; c < tubes.size(); ++c)
      for (std::size_t i = 0; i < tubes[a]->points.size(); ++i)
        for (std::size_t k = a == c ? i + 1 : 0; k < tubes[c]->points.size(); ++k) {
          const double ri = tubes[a]->radii[i], rk = tubes[c]->radii[k];
          if (a == c && (k - i) * kSampleStep < 2.0 * (ri + rk) + 2.0) continue;
          if (masks[a][i] & masks[c][k]) continue;
          if (Dist(tubes[a]->points[i], tubes[c]->points[k]) < ri + rk + gap) return false;
        }
  return true;
}

// The branches of a tree as tubes to check or rasterise.
std::vector<const Branch*> Tubes(const std::vector<Branch>& tree) {
  std::vector<const Branch*> out;
  for (const Branch& b : tree) out.push_back(&b);
  return out;
}

// True if no tube of one tree comes within `gap` mm of a tube of the other.
bool TreesApart(const std::vector<Branch>& a, const std::vector<Branch>& b, double gap) {
  for (const Branch& x : a)
    for (const Branch& y : b)
      for (std::size_t i = 0; i < x.points.size(); ++i)
        for (std::size_t k = 0; k < y.points.size(); ++k)
          if (Dist(x.points[i], y.points[k]) < x.radii[i] + y.radii[k] + gap) return false;
  return true;
}

} // namespace medialabc::phantom
