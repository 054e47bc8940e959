// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MeshChecks.h"

#include "ImplicitSurface.h"
#include "PhantomGeometry.h"
#include "TubeClearance.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace medialabc::phantom {

namespace {

// Union-find root with path halving.
int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Counts edges by kind, loops of boundary edges and connected components.
void CountEdges(const Mesh& m, Topology& t) {
  struct Use {
    int a, b;
    bool forward;
  };
  std::vector<Use> uses;
  for (int f = 0; f < FaceCount(m); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.tri[3 * f + k], b = m.tri[3 * f + (k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), a < b});
    }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  std::vector<int> loopOf(VertexCount(m));
  for (int v = 0; v < VertexCount(m); ++v) loopOf[v] = v;
  std::vector<bool> onBoundary(VertexCount(m), false);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b) ++j;
    ++t.edges;
    if (j - i == 1) {
      ++t.boundaryEdges;
      loopOf[Find(loopOf, uses[i].a)] = Find(loopOf, uses[i].b);
      onBoundary[uses[i].a] = onBoundary[uses[i].b] = true;
    }
    if (j - i > 2) ++t.nonManifoldEdges;
    if (j - i == 2 && uses[i].forward == uses[i + 1].forward) ++t.misorientedEdges;
    i = j;
  }
  for (int v = 0; v < VertexCount(m); ++v)
    if (onBoundary[v] && Find(loopOf, v) == v) ++t.boundaryLoops;
  std::vector<int> part(VertexCount(m));
  for (int v = 0; v < VertexCount(m); ++v) part[v] = v;
  for (std::size_t f = 0; f < m.tri.size(); f += 3) {
    part[Find(part, m.tri[f])] = Find(part, m.tri[f + 1]);
    part[Find(part, m.tri[f])] = Find(part, m.tri[f + 2]);
  }
  for (int v = 0; v < VertexCount(m); ++v)
    if (Find(part, v) == v) ++t.components;
}

// Counts vertices whose incident faces form more than one edge-connected fan (pinch points).
int CountPinchedVertices(const Mesh& m) {
  std::vector<std::vector<int>> incident(VertexCount(m));
  for (int f = 0; f < FaceCount(m); ++f)
    for (int k = 0; k < 3; ++k) incident[m.tri[3 * f + k]].push_back(f);
  int pinched = 0;
  for (int v = 0; v < VertexCount(m); ++v) {
    const std::vector<int>& fs = incident[v];
    std::vector<int> fan(fs.size());
    for (std::size_t i = 0; i < fs.size(); ++i) fan[i] = static_cast<int>(i);
    for (std::size_t i = 0; i < fs.size(); ++i)
      for (std::size_t j = i + 1; j < fs.size(); ++j) {
        int shared = 0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) shared += m.tri[3 * fs[i] + a] == m.tri[3 * fs[j] + b];
        if (shared >= 2) fan[Find(fan, static_cast<int>(i))] = Find(fan, static_cast<int>(j));
      }
    int fans = 0;
    for (std::size_t i = 0; i < fs.size(); ++i) fans += Find(fan, static_cast<int>(i)) == static_cast<int>(i);
    if (fans > 1) ++pinched;
  }
  return pinched;
}

} // namespace

// Full topology report of a mesh.
Topology Analyse(const Mesh& m) {
  Topology t;
  t.vertices = VertexCount(m);
  t.faces = FaceCount(m);
  CountEdges(m, t);
  t.nonManifoldVertices = CountPinchedVertices(m);
  return t;
}

namespace {

// True if segment pq meets triangle abc (Moller-Trumbore; parallel segments count as missing).
bool SegmentHitsTriangle(const Point& p, const Point& q, const Point& a, const Point& b, const Point& c) {
  const Point dir = Sub(q, p), e1 = Sub(b, a), e2 = Sub(c, a);
  const Point pv = Cross(dir, e2);
  const double det = Dot(e1, pv);
  if (std::fabs(det) < 1e-14) return false;
  const Point tv = Sub(p, a);
  const double u = Dot(tv, pv) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Point qv = Cross(tv, e1);
  const double v = Dot(dir, qv) / det;
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = Dot(e2, qv) / det;
  return t >= 0.0 && t <= 1.0;
}

// True if faces f and g cross: disjoint faces by any edge piercing the other, faces sharing one
// vertex by the edge opposite it; faces sharing an edge are neighbours and never count.
bool FacesIntersect(const Mesh& m, int f, int g) {
  const int* A = &m.tri[3 * f];
  const int* B = &m.tri[3 * g];
  int shared = 0, sa = -1, sb = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (A[i] == B[j]) ++shared, sa = i, sb = j;
  if (shared >= 2) return false;
  auto edgeHits = [&](const int* E, int i, const int* T) {
    return SegmentHitsTriangle(VertexAt(m, E[i]), VertexAt(m, E[(i + 1) % 3]), VertexAt(m, T[0]), VertexAt(m, T[1]),
                               VertexAt(m, T[2]));
  };
  if (shared == 1) return edgeHits(A, (sa + 1) % 3, B) || edgeHits(B, (sb + 1) % 3, A);
  for (int i = 0; i < 3; ++i)
    if (edgeHits(A, i, B) || edgeHits(B, i, A)) return true;
  return false;
}

} // namespace

// Number of intersecting face pairs, found with a uniform grid of cell ~2 mean edge lengths.
int CountSelfIntersections(const Mesh& m) {
  const int nf = FaceCount(m);
  std::vector<Point> lo(nf), hi(nf);
  Point glo{1e9, 1e9, 1e9}, ghi{-1e9, -1e9, -1e9};
  double edgeSum = 0.0;
  for (int f = 0; f < nf; ++f) {
    lo[f] = hi[f] = VertexAt(m, m.tri[3 * f]);
    for (int k = 1; k < 3; ++k) {
      const Point p = VertexAt(m, m.tri[3 * f + k]);
      for (int d = 0; d < 3; ++d) lo[f][d] = std::min(lo[f][d], p[d]), hi[f][d] = std::max(hi[f][d], p[d]);
    }
    edgeSum += Dist(VertexAt(m, m.tri[3 * f]), VertexAt(m, m.tri[3 * f + 1]));
    for (int d = 0; d < 3; ++d) glo[d] = std::min(glo[d], lo[f][d]), ghi[d] = std::max(ghi[d], hi[f][d]);
  }
  GridGeometry g{glo, 2.0 * edgeSum / nf, {}};
  for (int d = 0; d < 3; ++d) g.dims[d] = static_cast<int>((ghi[d] - glo[d]) / g.h) + 1;
  auto cellsOf = [&](int f, const std::function<void(std::size_t)>& visit) {
    const VoxelBox b = BoxAround(lo[f], hi[f], g);
    for (int z = b.lo[2]; z <= b.hi[2]; ++z)
      for (int y = b.lo[1]; y <= b.hi[1]; ++y)
        for (int x = b.lo[0]; x <= b.hi[0]; ++x) visit((static_cast<std::size_t>(z) * g.dims[1] + y) * g.dims[0] + x);
  };
  const std::size_t cells = static_cast<std::size_t>(g.dims[0]) * g.dims[1] * g.dims[2];
  std::vector<int> start(cells + 1, 0);
  for (int f = 0; f < nf; ++f) cellsOf(f, [&](std::size_t c) { ++start[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  std::vector<int> fill(start.begin(), start.end() - 1), members(start.back());
  for (int f = 0; f < nf; ++f) cellsOf(f, [&](std::size_t c) { members[fill[c]++] = f; });
  std::vector<int> seen(nf, -1);
  int count = 0;
  for (int f = 0; f < nf; ++f)
    cellsOf(f, [&](std::size_t c) {
      for (int i = start[c]; i < start[c + 1]; ++i) {
        const int o = members[i];
        if (o <= f || seen[o] == f) continue;
        seen[o] = f;
        bool overlap = true;
        for (int d = 0; d < 3; ++d) overlap = overlap && lo[o][d] <= hi[f][d] && lo[f][d] <= hi[o][d];
        if (overlap && FacesIntersect(m, f, o)) ++count;
      }
    });
  return count;
}

namespace {

// Closest point to p on triangle abc (region tests on the barycentric coordinates).
Point ClosestOnTriangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  const Point ab = Sub(b, a), ac = Sub(c, a), ap = Sub(p, a);
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Point bp = Sub(p, b);
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return Add(a, Scale(ab, d1 / (d1 - d3)));
  const Point cp = Sub(p, c);
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return Add(a, Scale(ac, d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return Add(b, Scale(Sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denom = 1.0 / (va + vb + vc);
  return Add(a, Add(Scale(ab, vb * denom), Scale(ac, vc * denom)));
}

} // namespace

// Largest |distance to the mesh - true radius| (mm) over the centerline points that are not within
// (largest radius + 1 mm) of a junction, where the fillet legitimately widens the surface.
double WorstRadiusError(const Mesh& m, const std::vector<Branch>& tree) {
  const int nf = FaceCount(m);
  std::vector<Point> centroid(nf);
  std::vector<double> reach(nf);
  for (int f = 0; f < nf; ++f) {
    const Point a = VertexAt(m, m.tri[3 * f]), b = VertexAt(m, m.tri[3 * f + 1]), c = VertexAt(m, m.tri[3 * f + 2]);
    centroid[f] = Scale(Add(a, Add(b, c)), 1.0 / 3.0);
    reach[f] = std::max({Dist(a, centroid[f]), Dist(b, centroid[f]), Dist(c, centroid[f])});
  }
  const std::vector<Junction> junctions = TreeJunctions(tree, 1.0, 1.0);
  double worst = 0.0;
  for (const Branch& b : tree)
    for (std::size_t i = 0; i < b.points.size(); i += 2) {
      const Point& p = b.points[i];
      if (NearJunctions(p, junctions)) continue;
      double best = std::numeric_limits<double>::infinity();
      for (int f = 0; f < nf; ++f) {
        if (Dist(p, centroid[f]) - reach[f] >= best) continue;
        best = std::min(best, Dist(p, ClosestOnTriangle(p, VertexAt(m, m.tri[3 * f]), VertexAt(m, m.tri[3 * f + 1]),
                                                        VertexAt(m, m.tri[3 * f + 2]))));
      }
      worst = std::max(worst, std::fabs(best - b.radii[i]));
    }
  return worst;
}

// Smallest signed distance (mm) of any vertex to the epicardium ellipsoid (> 0: all outside).
double MinEpicardiumClearance(const Mesh& m) {
  double best = std::numeric_limits<double>::infinity();
  for (int v = 0; v < VertexCount(m); ++v) best = std::min(best, EllipsoidDistance(VertexAt(m, v), kOuter));
  return best;
}

} // namespace medialabc::phantom
