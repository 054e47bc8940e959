// SPDX-License-Identifier: AGPL-3.0-or-later
#include "PhantomDefects.h"

#include "MeshChecks.h"
#include "PhantomGeometry.h"
#include "TubeClearance.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace medialabc::phantom {

// Joins D1 and D2 with a 0.5 mm vessel on the epicardium (makes the LCA genus 1); retries until clear.
LoopVessel BuildLoop(const std::vector<GrownBranch>& lca, std::mt19937& rng) {
  const int a = 3, b = 4; // D1, D2
  const std::vector<Branch> branches = Branches(lca);
  const std::vector<Junction> junctions = TreeJunctions(branches, 2.0, 2.0);
  for (int attempt = 0; attempt < 50; ++attempt) {
    const int ia = static_cast<int>(std::lround(Uniform(rng, 0.45, 0.65) * (lca[a].branch.points.size() - 1)));
    const int ib = static_cast<int>(std::lround(Uniform(rng, 0.30, 0.50) * (lca[b].branch.points.size() - 1)));
    const Anchor from = AnchorAt(lca[a], ia), to = AnchorAt(lca[b], ib);
    const Point target = to.foot;
    const Steer straight = [target](const Point& p, const Point&, double) { return Sub(target, p); };
    const GrowSpec g{40.0, kMinRadius, kMinRadius, straight, 0.5, 0.3, 0.0, 1.0, 0.0, from, to};
    const Point n = EpicardiumNormal(g.start->foot);
    const std::optional<GrownBranch> path =
        Grow(g.start->foot, Normalized(Tangential(Sub(target, g.start->foot), n)), g);
    if (!path) continue;
    LoopVessel loop{a, ia, b, ib, path->branch};
    loop.path.name = "loop";
    std::vector<Junction> withEnds = junctions;
    withEnds.push_back({loop.path.points.front(), 2.0 * lca[a].branch.radii[ia] + 2.0});
    withEnds.push_back({loop.path.points.back(), 2.0 * lca[b].branch.radii[ib] + 2.0});
    std::vector<const Branch*> tubes = Tubes(branches);
    tubes.push_back(&loop.path);
    if (TubesClear(tubes, withEnds, 0.6)) return loop;
  }
  throw std::runtime_error("could not place a clear loop vessel");
}

// Moves every vertex along its normal by uniform noise in [-sigma, sigma] mm.
void AddNoise(Mesh& m, double sigma, std::mt19937& rng) {
  const std::vector<Point> n = VertexNormals(m);
  for (int v = 0; v < VertexCount(m); ++v) {
    const double d = Uniform(rng, -sigma, sigma);
    for (int k = 0; k < 3; ++k) m.xyz[3 * v + k] += d * n[v][k];
  }
}

namespace {

// Faces whose centroid lies within `radius` of `centre` removed.
Mesh CutHole(const Mesh& m, const Point& centre, double radius) {
  Mesh out{m.xyz, {}};
  for (int f = 0; f < FaceCount(m); ++f) {
    const Point sum = Add(VertexAt(m, m.tri[3 * f]), Add(VertexAt(m, m.tri[3 * f + 1]), VertexAt(m, m.tri[3 * f + 2])));
    if (Dist(Scale(sum, 1.0 / 3.0), centre) >= radius) out.tri.insert(out.tri.end(), &m.tri[3 * f], &m.tri[3 * f + 3]);
  }
  return Compact(out);
}

// Index of the mesh vertex closest to p (brute force; used a few times per hole).
int NearestVertex(const Mesh& m, const Point& p) {
  int best = 0;
  for (int v = 1; v < VertexCount(m); ++v)
    if (Dist(VertexAt(m, v), p) < Dist(VertexAt(m, best), p)) best = v;
  return best;
}

} // namespace

// Cuts `count` holes (~1.2-1.8 mm across) on vessel walls of radius >= 1 mm, >= 3 mm from tips and
// junction regions and >= 6 mm apart; each must leave one more clean boundary loop.
std::vector<Hole> CutHoles(Mesh& m, const std::vector<Branch>& tree, int count, std::mt19937& rng) {
  std::vector<Hole> holes;
  std::vector<Junction> avoid = TreeJunctions(tree, 1.0, 4.0);
  for (const Branch& b : tree) {
    avoid.push_back({b.points.back(), b.radii.back() + 3.0});
    if (b.parent < 0) avoid.push_back({b.points.front(), b.radii.front() + 3.0});
  }
  for (int attempt = 0; attempt < 1000 && static_cast<int>(holes.size()) < count; ++attempt) {
    const Branch& b = tree[static_cast<std::size_t>(Uniform(rng, 0.0, tree.size() - 1e-9))];
    const int i = static_cast<int>(Uniform(rng, 1.0, b.points.size() - 1.0));
    const double angle = Uniform(rng, 0.0, 2.0 * kPi);
    const double radius = Uniform(rng, 0.6, 0.9);
    if (b.radii[i] < 1.0 || NearJunctions(b.points[i], avoid)) continue;
    const Point t = TangentAt(b, i);
    const Point side = Normalized(Cross(t, std::fabs(t[2]) < 0.9 ? Point{0.0, 0.0, 1.0} : Point{1.0, 0.0, 0.0}));
    const Point onWall = Add(b.points[i], Scale(Rotate(side, t, angle), b.radii[i]));
    const Point centre = VertexAt(m, NearestVertex(m, onWall));
    if (std::any_of(holes.begin(), holes.end(), [&](const Hole& h) { return Dist(h.centre, centre) < 6.0; })) continue;
    const Mesh cut = CutHole(m, centre, radius);
    const Topology topo = Analyse(cut);
    if (topo.components != 1 || topo.nonManifoldVertices || topo.boundaryLoops != static_cast<int>(holes.size()) + 1)
      continue;
    m = cut;
    holes.push_back({{Round4(centre[0]), Round4(centre[1]), Round4(centre[2])}, Round4(radius)});
  }
  if (static_cast<int>(holes.size()) < count) throw std::runtime_error("could not place all holes");
  return holes;
}

} // namespace medialabc::phantom
