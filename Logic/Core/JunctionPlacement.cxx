// SPDX-License-Identifier: AGPL-3.0-or-later
#include "JunctionPlacement.h"

#include "MergedLumenTrace.h"

#include "TetWalk.h"
#include "TreeUtils.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>
#include <tuple>

namespace medialabc {
namespace {

/// Mean radius of the first few nodes down the chain that starts at `first`: how wide its branch is.
double ChainWidth(int first, const Children& children, const std::vector<double>& radius)
{
  double sum = radius[first];
  int n = 1;
  for (int v = first; n < 8 && children.Count(v) == 1; ++n)
    v = *children.begin(v), sum += radius[v];
  return sum / double(n);
}

/// The chord of the tree's path up from node `from`: from its last node within `farMm` of arc to its last
/// within `nearMm` (near minus far; zero where `from` is a root).
Vec3 UpChord(int from, const Tree& tree, const std::vector<Vec3>& position, double nearMm, double farMm)
{
  Vec3 upNear = position[from], upFar = position[from];
  double arc = 0.0;
  for (int v = from; tree.parent[v] >= 0 && arc < farMm; v = tree.parent[v])
  {
    arc += Distance(position[v], position[tree.parent[v]]);
    if (arc <= nearMm)
      upNear = position[tree.parent[v]];
    upFar = position[tree.parent[v]];
  }
  return upNear - upFar;
}

/// Cosine of the angle between the parent's axis upstream of branch point `j` (the chord from 8 r to 2 r mm
/// up the tree) and the child chain's that starts at `first` (the chord from 2 r to 6 r mm down it, or to where
/// it branches): chords away from j, whose nodes may detour into a side branch's mouth.
double ChordCosine(int j, int first, const Tree& tree, const Children& children, const std::vector<Vec3>& position,
                   double r)
{
  const Vec3 in = UpChord(j, tree, position, 2.0 * r, 8.0 * r);
  Vec3 downNear = position[first], downFar = position[first];
  double arc = Distance(position[j], position[first]);
  for (int v = first; children.Count(v) == 1 && arc < 6.0 * r;)
  {
    const int next = *children.begin(v);
    arc += Distance(position[v], position[next]);
    v = next;
    if (arc <= 2.0 * r)
      downNear = position[v];
    downFar = position[v];
  }
  const Vec3 out = downFar - downNear;
  return Dot(in, out) / std::max(1e-12, Norm(in) * Norm(out));
}

/// The length of the unbranched end that starts at `first` (infinite where it branches).
double EndLength(int first, const Children& children, const std::vector<Vec3>& position)
{
  double length = 0.0;
  for (int v = first; children.Count(v) > 0; v = *children.begin(v))
  {
    if (children.Count(v) > 1)
      return std::numeric_limits<double>::infinity();
    length += Distance(position[v], position[*children.begin(v)]);
  }
  return length;
}

/// Whether the chain from `first` reaches a branch point within the least length a side branch is fitted
/// over (`minFitMm`).
bool IsStub(int first, const Children& children, const std::vector<Vec3>& position, const JunctionOptions& options)
{
  double length = 0.0;
  int v = first;
  for (; children.Count(v) == 1 && length < options.minFitMm; v = *children.begin(v))
    length += Distance(position[v], position[*children.begin(v)]);
  return children.Count(v) > 1 && length < options.minFitMm;
}

/// The side branch's axis from `first` down, up to `reach` mm, a leaf or a branch point; through a
/// branch point where all but one of its branches are short unbranched ends (shorter than `shortEnd`
/// mm: grooves of the merged lumen hanging from the side branch near its parent are no reason to stop).
std::vector<int> SidePath(int first, const Children& children, const std::vector<Vec3>& position, double reach,
                          double shortEnd)
{
  std::vector<int> path{first};
  for (double arc = 0.0; arc < reach && children.Count(path.back()) > 0;)
  {
    int next = *children.begin(path.back());
    if (children.Count(path.back()) > 1)
    {
      int longer = 0;
      for (const int* c = children.begin(path.back()); c != children.end(path.back()); ++c)
        if (EndLength(*c, children, position) >= shortEnd)
          next = *c, ++longer;
      if (longer != 1)
        break;
    }
    arc += Distance(position[path.back()], position[next]);
    path.push_back(next);
  }
  return path;
}

/// Removes `first` and everything below it that is still in the tree.
void RemoveSubtree(int first, const Children& children, Tree& tree)
{
  std::vector<int> stack{first};
  while (!stack.empty())
  {
    const int v = stack.back();
    stack.pop_back();
    for (const int* c = children.begin(v); c != children.end(v); ++c)
      if (tree.parent[*c] == v)
        stack.push_back(*c);
    tree.parent[v] = Tree::kAbsent;
  }
}

/// The leaf of the subtree below `first` when it is one unbranched chain, else -1.
int ChainLeaf(int first, const Children& children, const Tree& tree)
{
  for (int v = first;;)
  {
    int next = -1, count = 0;
    for (const int* c = children.begin(v); c != children.end(v); ++c)
      if (tree.parent[*c] == v)
        next = *c, ++count;
    if (count == 0)
      return v;
    if (count > 1)
      return -1;
    v = next;
  }
}

/// The median radius of a chain's nodes within `reach` mm of its start: the branch's own width.
double MedianRadius(const std::vector<int>& chain, const std::vector<Vec3>& position, const std::vector<double>& radius,
                    double reach)
{
  std::vector<double> r{radius[chain[0]]};
  double arc = 0.0;
  for (std::size_t k = 1; k < chain.size() && arc < reach; ++k)
  {
    arc += Distance(position[chain[k - 1]], position[chain[k]]);
    r.push_back(radius[chain[k]]);
  }
  std::nth_element(r.begin(), r.begin() + long(r.size() / 2), r.end());
  return r[r.size() / 2];
}

/// The parent's axis through branch point `j`: up to `upReach` mm upstream (past `reach` mm not through a
/// further branch point), then down the widest child (through further branch points) up to `reach` mm;
/// `skip` is not taken downstream at `j`. Where the widths mislabel a branch point's daughters, the
/// parent's own continuation is sought as a side branch, and its line runs back along the parent's axis:
/// on through the previous branch point, its take-off would be met there (varied seed 30: the LAD's at
/// the LM's end, 12 mm up, leaving the LAD's first 12 mm to D1).
std::vector<int> ParentPath(int j, int skip, const Tree& tree, const Children& children,
                            const std::vector<Vec3>& position, const std::vector<double>& radius, double upReach,
                            double reach)
{
  std::vector<int> up{j};
  for (double arc = 0.0; tree.parent[up.back()] >= 0 && arc < upReach;)
  {
    const int p = tree.parent[up.back()];
    if (arc >= reach && children.Count(p) >= 2)
      break;
    arc += Distance(position[p], position[up.back()]);
    up.push_back(p);
  }
  std::vector<int> path(up.rbegin(), up.rend());
  for (double arc = 0.0; arc < reach && children.Count(path.back()) > 0;)
  {
    int next = -1;
    double widest = -1.0;
    if (children.Count(path.back()) == 1 && path.back() != j)
      next = *children.begin(path.back());
    else
      for (const int* c = children.begin(path.back()); c != children.end(path.back()); ++c)
        if (!(path.back() == j && *c == skip))
          if (const double w = ChainWidth(*c, children, radius); w > widest)
            widest = w, next = *c;
    if (next < 0)
      break;
    arc += Distance(position[path.back()], position[next]);
    path.push_back(next);
  }
  return path;
}

/// Parameter in [0, 1] of the point of segment ab nearest to p.
double SegmentParameter(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double l2 = Dot(ab, ab);
  return l2 > 0.0 ? std::clamp(Dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
}

/// The nearest point of the polyline through `path` to p: its distance and the path index nearest to it.
std::pair<double, int> NearestOnPath(const Vec3& p, const std::vector<int>& path, const std::vector<Vec3>& position)
{
  double best = std::numeric_limits<double>::infinity();
  int node = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
  {
    const Vec3 &a = position[path[k]], &b = position[path[k + 1]];
    const double t = SegmentParameter(p, a, b);
    const double d = Distance(p, a + t * (b - a));
    if (d < best)
      best = d, node = int(t < 0.5 ? k : k + 1);
  }
  return {best, node};
}

/// Least-squares line through the points: centroid and unit direction (the principal axis), pointing back
/// from the last point toward the first.
std::pair<Vec3, Vec3> FitLine(const std::vector<Vec3>& points)
{
  Vec3 centroid{0, 0, 0};
  for (const Vec3& p : points)
    centroid = centroid + p;
  centroid = (1.0 / double(points.size())) * centroid;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points)
  {
    const Eigen::Vector3d d(p[0] - centroid[0], p[1] - centroid[1], p[2] - centroid[2]);
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  const Eigen::Vector3d u = solver.eigenvectors().col(2); // the largest eigenvalue's
  Vec3 back{u[0], u[1], u[2]};
  if (Dot(back, points.back() - points.front()) > 0.0)
    back = -1.0 * back;
  return {centroid, back};
}

/// TangentAtParting on a polyline: the quadratic fitted from `from` to `to` mm along it, its point and unit
/// tangent (pointing back, toward points[0]) at its start.
bool TangentAtStart(const std::vector<Vec3>& points, double from, double to, Vec3& point, Vec3& back)
{
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero(), rhs = Eigen::Matrix3d::Zero(); // basis 1, s, s^2 by x, y, z
  int count = 0;
  double arc = 0.0;
  for (std::size_t k = 0; k < points.size() && arc <= to; ++k)
  {
    if (k > 0)
      arc += Distance(points[k - 1], points[k]);
    if (arc < from)
      continue;
    const Eigen::Vector3d phi(1.0, arc, arc * arc);
    const Vec3& x = points[k];
    normal += phi * phi.transpose();
    rhs += phi * Eigen::RowVector3d(x[0], x[1], x[2]);
    ++count;
  }
  if (count < 6)
    return false;
  const Eigen::Matrix3d c = normal.ldlt().solve(rhs);
  const Eigen::RowVector3d d = -c.row(1);
  if (!c.allFinite() || d.norm() < 1e-9)
    return false;
  point = {c(0, 0), c(0, 1), c(0, 2)};
  back = (1.0 / d.norm()) * Vec3{d[0], d[1], d[2]};
  return true;
}

constexpr double kAlong = 0.966; // cos 15 degrees: a ray within 15 degrees of a segment runs along it

} // namespace

Approach RayToPath(const Vec3& m, const Vec3& u, const std::vector<int>& path, const std::vector<Vec3>& position,
                   const Vec3* prefer, double slack)
{
  // Minimise |m + t u - (a + s (b - a))| over t >= 0, s in [0, 1] for the segment from path[k].
  const auto toSegment = [&](std::size_t k, double* along = nullptr) {
    const Vec3 &a = position[path[k]], &b = position[path[k + 1]];
    const Vec3 v = b - a, w = m - a;
    const double vv = Dot(v, v), uv = Dot(u, v), uw = Dot(u, w), vw = Dot(v, w);
    const double den = vv - uv * uv;
    double s = den > 1e-12 ? std::clamp((vw - uv * uw) / den, 0.0, 1.0) : 0.0;
    double t = std::max(0.0, Dot(u, a + s * v - m));
    s = vv > 0.0 ? std::clamp(Dot(m + t * u - a, v) / vv, 0.0, 1.0) : 0.0;
    t = std::max(0.0, Dot(u, a + s * v - m));
    if (along)
      *along = t;
    const Vec3 onPath = a + s * v;
    return Approach{onPath, Distance(m + t * u, onPath), int(s < 0.5 ? k : k + 1)};
  };
  if (path.size() < 2)
    return {};
  std::vector<Approach> approach(path.size() - 1);
  std::vector<double> along(approach.size());
  std::size_t closest = 0;
  for (std::size_t k = 0; k < approach.size(); ++k)
    if (approach[k] = toSegment(k, &along[k]); approach[k].distance < approach[closest].distance)
      closest = k;
  Approach best = approach[closest];
  if (!prefer)
  {
    // A local closest approach of its own (between it and the closest, the distance rises by more than the
    // slack above its own) where the ray crosses the path (its chord over 1 mm either side, not within
    // 15 degrees of the ray's direction): not a wiggle of a path the ray runs nearly along.
    const auto crosses = [&](std::size_t k) {
      std::size_t from = k, to = k + 1;
      for (double arc = 0.0; from > 0 && arc < 1.0; --from)
        arc += Distance(position[path[from]], position[path[from - 1]]);
      for (double arc = 0.0; to + 1 < path.size() && arc < 1.0; ++to)
        arc += Distance(position[path[to]], position[path[to + 1]]);
      const Vec3 chord = position[path[to]] - position[path[from]];
      return std::abs(Dot(u, chord)) < kAlong * Norm(chord);
    };
    std::vector<double> highest(approach.size()); // the largest distance between each segment and the closest
    highest[closest] = approach[closest].distance;
    for (std::size_t k = closest; k-- > 0;)
      highest[k] = std::max(highest[k + 1], approach[k].distance);
    for (std::size_t k = closest + 1; k < approach.size(); ++k)
      highest[k] = std::max(highest[k - 1], approach[k].distance);
    double farthest = along[closest];
    for (std::size_t k = 0; k < approach.size(); ++k)
    {
      const double d = approach[k].distance;
      if (along[k] > farthest && d <= approach[closest].distance + slack && (k == 0 || d <= approach[k - 1].distance) &&
          (k + 1 == approach.size() || d <= approach[k + 1].distance) && highest[k] - d > slack && crosses(k))
        farthest = along[k], best = approach[k];
    }
    return best;
  }
  const double nearest = best.distance;
  for (std::size_t k = 0; k < approach.size(); ++k)
  {
    const Vec3 v = position[path[k + 1]] - position[path[k]];
    if (const Approach& a = approach[k]; Dot(v, v) > 0.0 && std::abs(Dot(u, v)) >= kAlong * Norm(v) &&
                                         a.distance <= nearest + slack &&
                                         Distance(a.point, *prefer) < Distance(best.point, *prefer))
      best = a;
  }
  return best;
}

namespace {

/// The parent's axis as the take-off is sought on it: reference[0, searchEnd) without its nodes near
/// `centre` (within `zone` mm) whose radius dips below `dip` times the path's median radius (of its nodes
/// within `reach` mm of `centre`, however far upstream the path goes), or that lie
/// farther than `off` times that radius from the chord across the zone (from the path's last node before
/// it to its first after it). Where a side branch leaves at a wide angle the parent's axis detours into
/// the side branch's mouth there (to the branch point of the medial axis, on the side branch's own axis,
/// with the small balls of the crotch on the way; where the side branch is wide, the balls on the way
/// are wide too), and the side branch's continuation would meet the detour, not the parent's axis;
/// without those nodes the path bridges the mouth on the parent's own line.
std::vector<int> TakeOffPath(const std::vector<int>& reference, std::size_t searchEnd, const Vec3& centre, double zone,
                             double reach, double dip, double off, const std::vector<Vec3>& position,
                             const std::vector<double>& radius)
{
  std::vector<int> path(reference.begin(), reference.begin() + long(std::min(searchEnd, reference.size())));
  std::vector<double> r;
  for (int q : path)
    if (Distance(position[q], centre) <= reach)
      r.push_back(radius[q]);
  if (r.empty())
    r.push_back(radius[path.front()]);
  std::nth_element(r.begin(), r.begin() + long(r.size() / 2), r.end());
  const double median = r[r.size() / 2];
  // The chord across the zone, from the last node before it to the first after it (where the path has both).
  std::size_t first = path.size(), last = 0;
  for (std::size_t k = 0; k < path.size(); ++k)
    if (Distance(position[path[k]], centre) < zone)
      first = std::min(first, k), last = k;
  const bool bridged = first > 0 && first < path.size() && last + 1 < path.size();
  std::vector<int> kept;
  for (std::size_t k = 0; k < path.size(); ++k)
  {
    const int q = path[k];
    bool detour = Distance(position[q], centre) < zone && radius[q] < dip * median;
    if (bridged && k >= first && k <= last)
    {
      const Vec3 &a = position[path[first - 1]], &b = position[path[last + 1]];
      detour = detour || Distance(position[q], a + SegmentParameter(position[q], a, b) * (b - a)) > off * median;
    }
    if (!detour)
      kept.push_back(q);
  }
  return kept.size() >= 2 ? kept : path;
}

/// The parent's node for a take-off met on the path TakeOffPath made from `reference`: of the reference's
/// nodes from the path's node before the nearest to the one after it, the nearest to the take-off. Where the
/// path bridges a detour with one segment, the segment's nearer end may lie millimetres along from the
/// take-off, and the branch would leave the parent there (varied seed 184's OM1b, 2 mm downstream; seed
/// 185's RCA, re-routed as AM1b's continuation, 2 mm upstream of AM1b's take-off).
int NearestBridged(const Approach& meet, const std::vector<int>& path, const std::vector<int>& reference,
                   const std::vector<Vec3>& position)
{
  const std::size_t i = std::size_t(meet.index);
  const auto where = [&](int node) {
    return std::size_t(std::find(reference.begin(), reference.end(), node) - reference.begin());
  };
  const std::size_t from = where(path[i > 0 ? i - 1 : i]);
  const std::size_t to = std::min(where(path[i + 1 < path.size() ? i + 1 : i]), reference.size() - 1);
  int best = path[i];
  for (std::size_t k = from; k <= to; ++k)
    if (Distance(position[reference[k]], meet.point) < Distance(position[best], meet.point))
      best = reference[k];
  return best;
}

/// A side branch's own axis: past its parting (the first node of `side` a ball of `sideRadius` around which
/// is clear of the balls of `reference`'s nearest node: node radii dip in the crotch, so the branch's median
/// radius is used), the line fitted over fitRadii x sideRadius (minFitMm at least).
struct OwnAxis
{
  std::size_t part = 0;  // the parting's index in the side chain
  std::vector<Vec3> fit; // the nodes fitted, from the parting on
  double length = 0.0;   // their path length
  Vec3 centre{}, back{}; // the line: a point and the unit direction back toward the reference
};

std::optional<OwnAxis> FitOwnAxis(const std::vector<int>& side, double sideRadius, const std::vector<int>& reference,
                                  const std::vector<Vec3>& position, const std::vector<double>& radius,
                                  const JunctionOptions& options)
{
  OwnAxis own;
  for (; own.part < side.size(); ++own.part)
  {
    const auto [d, k] = NearestOnPath(position[side[own.part]], reference, position);
    if (d >= radius[reference[k]] + sideRadius)
      break;
  }
  if (own.part == side.size())
    return std::nullopt;
  const double fitLength = std::max(options.minFitMm, options.fitRadii * sideRadius);
  own.fit.push_back(position[side[own.part]]);
  for (std::size_t k = own.part + 1; k < side.size() && own.length < fitLength; ++k)
  {
    own.length += Distance(position[side[k - 1]], position[side[k]]);
    own.fit.push_back(position[side[k]]);
  }
  if (own.fit.size() < 3)
    return std::nullopt;
  std::tie(own.centre, own.back) = FitLine(own.fit); // back toward the reference
  return own;
}

/// The chain from `first` for `reach` mm down the tree, on through branch points along the child that goes
/// on most nearly in the chain's direction (its last 2 mm against the child's first 1 mm).
std::vector<int> StraightPath(int first, const Children& children, const std::vector<Vec3>& position, double reach)
{
  std::vector<int> path{first};
  auto back = [&](std::size_t from, double mm) { // the path's node `mm` up from path[from]
    double arc = 0.0;
    std::size_t k = from;
    while (k > 0 && arc < mm)
      arc += Distance(position[path[k]], position[path[k - 1]]), --k;
    return path[k];
  };
  for (double arc = 0.0; arc < reach && children.Count(path.back()) > 0;)
  {
    const int at = path.back();
    int next = *children.begin(at);
    if (children.Count(at) > 1)
    {
      const Vec3 in = position[at] - position[back(path.size() - 1, 2.0)];
      double straightest = -2.0;
      for (const int* c = children.begin(at); c != children.end(at); ++c)
      {
        int v = *c;
        while (children.Count(v) == 1 && Distance(position[v], position[at]) < 1.0)
          v = *children.begin(v);
        const Vec3 ahead = position[v] - position[at];
        const double cosine = Dot(in, ahead) / std::max(1e-12, Norm(in) * Norm(ahead));
        if (cosine > straightest)
          straightest = cosine, next = *c;
      }
    }
    arc += Distance(position[at], position[next]);
    path.push_back(next);
  }
  return path;
}

/// Of branch point j's two daughters, the one that continues the parent by their own axes: each the line
/// fitted from 2 to 8 of its radii (median radii) past its parting from the other (FitOwnAxis), followed on
/// through branch points (StraightPath). Where the two are within ownWidth of each other's width, one goes on
/// within ownStraightDegrees of the parent's direction above the Y's apex (where the two lines come
/// closest; the chord from 7 to 1 of the parent's radii up the tree `upstream`, positions `at` and radii
/// `atRadius`, from its node nearest the apex) and the other turns off by ownMarginDegrees more: the straight
/// one, and `reference` is then the axis the other is to be sought on. `main` otherwise.
int StraightOwnAxis(int j, int main, const Tree& axis, const Children& children, const std::vector<Vec3>& position,
                    const std::vector<double>& radius, const Tree& upstream, const std::vector<Vec3>& at,
                    const std::vector<double>& atRadius, const JunctionOptions& options, std::vector<int>& reference)
{
  constexpr double kDegree = M_PI / 180.0;
  double width[2];
  std::size_t part[2];
  Vec3 centre[2], back[2];
  std::vector<int> sides[2], others[2];
  for (int k = 0; k < 2; ++k)
  {
    sides[k] = StraightPath(children.begin(j)[k], children, position, options.sideReachMm);
    width[k] = MedianRadius(sides[k], position, radius, options.sideRadiusReachMm);
  }
  if (std::min(width[0], width[1]) < options.ownWidth * std::max(width[0], width[1]))
    return main;
  for (int k = 0; k < 2; ++k)
  {
    const std::vector<int>& side = sides[k];
    others[k] = ParentPath(j, children.begin(j)[k], axis, children, position, radius, options.parentUpReachMm,
                           options.parentReachMm);
    if (others[k].size() < 3)
      return main;
    const std::optional<OwnAxis> own = FitOwnAxis(side, width[k], others[k], position, radius, options);
    if (!own)
      return main;
    part[k] = own->part;
    std::vector<Vec3> far; // farther on than the fit: a side branch's first part curves
    double along = 0.0;
    for (std::size_t q = part[k] + 1; q < side.size() && along < 8.0 * width[k]; ++q)
      if ((along += Distance(position[side[q - 1]], position[side[q]])) >= 2.0 * width[k])
        far.push_back(position[side[q]]);
    if (far.size() < 3)
      return main;
    std::tie(centre[k], back[k]) = FitLine(far); // back toward j
  }
  // The apex: the midpoint of the two lines' closest points (none for lines within 5 degrees of parallel).
  const Vec3 w = centre[0] - centre[1];
  const double uv = Dot(back[0], back[1]), den = 1.0 - uv * uv;
  if (!(den > std::pow(std::sin(5.0 * kDegree), 2)))
    return main;
  const double s0 = (uv * Dot(back[1], w) - Dot(back[0], w)) / den, s1 = (Dot(back[1], w) - uv * Dot(back[0], w)) / den;
  const Vec3 apex = 0.5 * ((centre[0] + s0 * back[0]) + (centre[1] + s1 * back[1]));
  int start = j;
  for (int q = upstream.parent[j]; q >= 0 && Distance(at[q], at[j]) <= options.parentUpReachMm; q = upstream.parent[q])
    if (Distance(at[q], apex) < Distance(at[start], apex))
      start = q;
  const double r = atRadius[start];
  const Vec3 in = UpChord(start, upstream, at, r, 7.0 * r);
  if (!(Norm(in) > r))
    return main;
  double angle[2];
  for (int k = 0; k < 2; ++k)
    angle[k] = std::acos(std::clamp(-Dot(in, back[k]) / Norm(in), -1.0, 1.0)) / kDegree;
  const int m = children.begin(j)[0] == main ? 0 : 1;
  if (!(angle[1 - m] <= options.ownStraightDegrees && angle[m] >= angle[1 - m] + options.ownMarginDegrees))
    return main;
  // The one turning off is sought on the parent's axis down to its node nearest the apex, then on the
  // straight one's own axis from its parting: not on the medial axis between, which runs along the one
  // turning off through the merged lumen (varied seed 142's D2, 20 degrees: the medial branch point 5 mm
  // along it).
  const std::vector<int>& path = others[m];
  const std::size_t atJ = std::size_t(std::find(path.begin(), path.end(), j) - path.begin());
  std::size_t cut = 0;
  for (std::size_t k = 0; k <= atJ && k < path.size(); ++k)
    if (Distance(position[path[k]], apex) < Distance(position[path[cut]], apex))
      cut = k;
  reference.assign(path.begin(), path.begin() + long(cut) + 1);
  reference.insert(reference.end(), sides[1 - m].begin() + long(part[1 - m]), sides[1 - m].end());
  return children.begin(j)[1 - m];
}

/// The junction's move of one chain (stage docs in the header): `side` leaves `reference` (the axis it
/// parts from, nodes in order from upstream), of radius `sideRadius`; its take-off is sought on
/// reference[0, searchEnd), and within `within` mm of `near` when that is given. `position`, `radius` and
/// `children` are the geometry and links the chain and the reference were taken from; the tree,
/// positions and radii changed are `out`'s. True when moved.
bool Reroute(const std::vector<int>& side, double sideRadius, const std::vector<int>& reference, std::size_t searchEnd,
             const std::vector<Vec3>& position, const std::vector<double>& radius, const Children& children,
             const SurfaceQuery& surface, const TetMesh& tets, const JunctionOptions& options, int branchPoint,
             PlacedJunctions& out, bool refit, const Vec3* near = nullptr, double within = 0.0)
{
  Tree& tree = out.axis;
  const std::vector<int>& parent = reference;
  const std::optional<OwnAxis> own = FitOwnAxis(side, sideRadius, parent, position, radius, options);
  if (!own)
    return false;
  const std::size_t part = own->part;
  const double link = own->length;
  const std::vector<Vec3>& fit = own->fit;
  const Vec3 centre = own->centre, u = own->back;
  const Vec3 to = position[side[part]];
  const std::vector<int> onParent = TakeOffPath(parent, searchEnd, position[branchPoint],
                                                options.detourZone * (radius[branchPoint] + sideRadius),
                                                options.parentReachMm, options.detourDip,
                                                options.detourOffRadii, position, radius);
  Approach meet = RayToPath(centre, u, onParent, position, near, 0.1 * sideRadius);
  std::vector<Vec3> waypoints; // the route's points between the take-off and the parting (the side branch's lobe)
  if (refit && meet.index >= 0)
  {
    // An error in the side branch's direction moves the take-off along the parent by the parting's distance
    // over the angle's sine: its direction is taken from a longer stretch of its axis, curved as the branch
    // is, at the parting; and again where its own axis, traced back through the merged lumen while its lobe
    // stands out, ends, nearer the take-off, the route following that trace.
    Vec3 point, back;
    if (TangentAtParting(side, part, options.tangentFromRadii * sideRadius, options.tangentToRadii * sideRadius, position,
                         point, back))
    {
      const Approach at = RayToPath(point, back, onParent, position, nullptr, 0.1 * sideRadius);
      if (at.index >= 0 && at.distance <= radius[onParent[at.index]])
        meet = at; // else the line's take-off stands
      std::vector<Vec3> parentLine;
      for (int q : onParent)
        parentLine.push_back(position[q]);
      const std::vector<Vec3> lobe = TraceMergedSide(position[side[part]], back, sideRadius, parentLine, surface);
      std::vector<Vec3> traced(lobe.rbegin(), lobe.rend());
      for (std::size_t k = part; k < side.size(); ++k)
        traced.push_back(position[side[k]]);
      if (!lobe.empty() &&
          TangentAtStart(traced, options.tangentFromRadii * sideRadius, options.tangentToRadii * sideRadius, point, back))
        if (const Approach tangent = RayToPath(point, back, onParent, position, nullptr, 0.1 * sideRadius);
            tangent.index >= 0 && tangent.distance <= radius[onParent[tangent.index]])
          meet = tangent, waypoints.assign(lobe.rbegin(), lobe.rend());
    }
  }
  if (meet.index < 0)
    return false; // no parent axis to meet (fewer than two nodes)
  int attach = onParent[meet.index];
  if (!(meet.distance <= radius[attach]))
    return false; // the continuation misses the parent's lumen: keep the branch as it is
  if (near && !(Distance(meet.point, *near) <= within))
    return false; // not where it was to be
  attach = NearestBridged(meet, onParent, parent, position);
  if (!tree.Contains(attach) && tree.Contains(branchPoint))
  {
    // An earlier move re-routed the parent's axis there (the continuation of a side branch just upstream):
    // the take-off is on the new route, at the axis node upstream of the branch point nearest to it (as far
    // up as the take-off was sought: varied seed 6's RCA at 24000 faces, AM1b's 14 mm up).
    int best = -1;
    double arc = 0.0;
    for (int v = branchPoint; v >= 0 && arc < options.parentUpReachMm; v = tree.parent[v])
    {
      if (best < 0 || Distance(out.position[v], meet.point) < Distance(out.position[best], meet.point))
        best = v;
      if (tree.parent[v] >= 0)
        arc += Distance(out.position[v], out.position[tree.parent[v]]);
    }
    if (Distance(out.position[best], meet.point) <= out.radius[best])
      attach = best;
  }
  if (!tree.Contains(attach) || !tree.Contains(side[part]))
    return false; // an earlier move took the nodes
  // Nodes on the line from the take-off through the waypoints to the parting, spaced as the side's nodes are.
  const Vec3 from = meet.point;
  std::vector<Vec3> line{from};
  line.insert(line.end(), waypoints.begin(), waypoints.end());
  line.push_back(to);
  double length = 0.0;
  for (std::size_t k = 1; k < line.size(); ++k)
    length += Distance(line[k - 1], line[k]);
  const double spacing = std::max(0.05, link / double(fit.size() - 1));
  const int steps = int(length / spacing);
  std::vector<int> route;
  std::vector<Vec3> places;
  int hint = side[part];
  bool ok = true;
  Vec3 previous = out.position[attach];
  std::size_t leg = 1;     // the line's piece the next node lies on
  double legStart = 0.0;   // arc length at line[leg - 1]
  for (int s = 1; s < steps && ok; ++s)
  {
    const double arc = double(s) / double(steps) * length;
    while (leg + 1 < line.size() && legStart + Distance(line[leg - 1], line[leg]) < arc)
      legStart += Distance(line[leg - 1], line[leg]), ++leg;
    const double legLength = Distance(line[leg - 1], line[leg]);
    const Vec3 x = line[leg - 1] + (legLength > 0.0 ? std::min(1.0, (arc - legStart) / legLength) : 0.0) * (line[leg] - line[leg - 1]);
    const int t = LocateTet(tets, hint, x);
    if (t < 0 || tree.Contains(t) || std::find(route.begin(), route.end(), t) != route.end())
      continue;
    ok = surface.Inside(x) && !surface.Crosses(previous, x);
    route.push_back(t), places.push_back(x), previous = x, hint = t;
  }
  if (!ok || surface.Crosses(previous, to))
    return false;
  // What else hung from the side branch's first part, up to and with the parting, hangs from the nearest
  // node of the new route or the parent's axis: a groove of the merged lumen (an unbranched end whose
  // leaf's ball meets the ball of one of those nodes) goes, anything else is re-hung.
  std::vector<int> hanging;
  for (std::size_t k = 0; k <= part; ++k)
    for (const int* h = children.begin(side[k]); h != children.end(side[k]); ++h)
      if ((k + 1 == side.size() || *h != side[k + 1]) && tree.parent[*h] == side[k])
        hanging.push_back(*h);
  for (std::size_t k = 0; k < part; ++k)
    tree.parent[side[k]] = Tree::kAbsent;
  int up = attach;
  for (std::size_t k = 0; k < route.size(); ++k)
  {
    tree.parent[route[k]] = up;
    out.position[route[k]] = places[k];
    out.radius[route[k]] = surface.WallDistance(places[k]);
    up = route[k];
  }
  tree.parent[side[part]] = up;
  std::vector<int> onRoute = route; // the new route and the parent's axis (what is still in the tree)
  onRoute.push_back(side[part]);
  for (int q : parent)
    if (tree.Contains(q))
      onRoute.push_back(q);
  auto nearest = [&](const Vec3& p) {
    return *std::min_element(onRoute.begin(), onRoute.end(), [&](int a, int b) {
      return Distance(p, out.position[a]) < Distance(p, out.position[b]);
    });
  };
  for (const int h : hanging)
  {
    const int leaf = ChainLeaf(h, children, tree);
    if (leaf >= 0)
      if (const int n = nearest(out.position[leaf]);
          Distance(out.position[leaf], out.position[n]) < out.radius[n] + out.radius[leaf])
      {
        RemoveSubtree(h, children, tree);
        continue;
      }
    const int n = nearest(out.position[h]);
    if (surface.Crosses(out.position[h], out.position[n]))
      RemoveSubtree(h, children, tree);
    else
      tree.parent[h] = n;
  }
  // A groove hanging just past the parting (within two side radii) that runs back beside the new route
  // (the medial axis's own piece of the side branch's lobe, when the route follows the lobe) goes too.
  for (std::size_t k = part + 1; k + 1 < side.size() && Distance(position[side[k]], to) <= 2.0 * sideRadius; ++k)
    for (const int* h = children.begin(side[k]); h != children.end(side[k]); ++h)
      if (*h != side[k + 1] && tree.parent[*h] == side[k])
        if (const int leaf = ChainLeaf(*h, children, tree); leaf >= 0)
          if (const int n = nearest(out.position[leaf]);
              Distance(out.position[leaf], out.position[n]) < out.radius[n] + out.radius[leaf])
            RemoveSubtree(*h, children, tree);
  out.moves.push_back({branchPoint, attach, side[part], from});
  return true;
}

/// The continuing chain `main` of branch point `j` ran through the merged lumen too, between the two
/// daughters (most in a near-symmetric Y), when `side`'s take-off moved well upstream. It is re-routed as a side branch of the axis made of
/// the parent upstream of the new take-off and the side branch's new route, its take-off sought upstream
/// of (or at) that take-off, so both daughters leave from there. `sideRadius`: the side branch's median radius.
/// On the current tree.
void RerouteContinuation(int j, int main, const JunctionMove& side, double sideRadius, const SurfaceQuery& surface,
                         const TetMesh& tets, const JunctionOptions& options, PlacedJunctions& out)
{
  const Tree& tree = out.axis;
  const std::vector<Vec3>& position = out.position;
  const int attach = side.newBranchPoint;
  // The continuation's chain starts below the take-off, on the way to j (j itself when they are one).
  int start = j;
  while (start != attach && tree.parent[start] >= 0 && tree.parent[start] != attach)
    start = tree.parent[start];
  if (start == attach ? start != j : tree.parent[start] != attach)
    return; // the take-off is not upstream of j on the tree
  if (start == attach)
    start = main;
  const Children now = BuildChildren(tree);
  // The reference: the parent upstream of the take-off, then the side branch's route and its chain.
  std::vector<int> up{attach};
  for (double arc = 0.0; tree.parent[up.back()] >= 0 && arc < options.parentReachMm;)
  {
    const int p = tree.parent[up.back()];
    arc += Distance(position[p], position[up.back()]);
    up.push_back(p);
  }
  std::vector<int> reference(up.rbegin(), up.rend());
  const std::size_t searchEnd = reference.size();
  std::vector<int> route{side.parting};
  while (route.back() != attach && tree.parent[route.back()] >= 0)
    route.push_back(tree.parent[route.back()]);
  if (route.back() != attach)
    return;
  reference.insert(reference.end(), route.rbegin() + 1, route.rend());
  const std::vector<int> down = SidePath(side.parting, now, position, options.parentReachMm, options.shortEndMm);
  reference.insert(reference.end(), down.begin() + 1, down.end());
  const std::vector<int> chain = SidePath(start, now, position, options.sideReachMm, options.shortEndMm);
  const double width = MedianRadius(SidePath(main, now, position, options.sideReachMm, options.shortEndMm), position,
                                    out.radius, options.sideRadiusReachMm);
  // Both daughters leave from one take-off: the continuation's must be the side branch's, within its
  // radius. The geometry is out's own (Reroute writes only the new route's nodes, which it does not read).
  if (Reroute(chain, width, reference, searchEnd, out.position, out.radius, now, surface, tets, options, j, out, false,
              &side.takeOff, width))
    return;
  // Else the widths may have misled: the continuation a side branch leaving near j, the side branch the
  // parent going on, its take-off upstream met on its own axis. The continuation's take-off is sought down
  // the side branch's new route too, within its radius of j, or where the side branch is the wider (their
  // median radii) within both radii (as far as the medial branch point of the merged lumen may lie from
  // where the lumens part: varied seed 153's D2b, 1.3 mm); its old first part, beside that route, goes.
  const Vec3 at = position[j]; // a copy: Reroute writes out.position
  Reroute(chain, width, reference, reference.size(), out.position, out.radius, now, surface, tets, options, j, out, false,
          &at, sideRadius >= width ? width + sideRadius : width);
}

} // namespace

bool TangentAtParting(const std::vector<int>& chain, std::size_t part, double from, double to,
                      const std::vector<Vec3>& position, Vec3& point, Vec3& back)
{
  std::vector<Vec3> points;
  for (std::size_t k = part; k < chain.size(); ++k)
    points.push_back(position[chain[k]]);
  return TangentAtStart(points, from, to, point, back);
}

namespace {

/// PlaceJunctions' work at node `j` of the original axis (none where it is no branch point), on `out`
/// as the moves before it left it.
void PlaceAt(int j, const Tree& axis, const Children& children, const std::vector<Vec3>& position,
             const std::vector<double>& radius, const SurfaceQuery& surface, const TetMesh& tets,
             const JunctionOptions& options, PlacedJunctions& out)
{
  Tree& tree = out.axis;
  if (axis.parent[j] < 0 || children.Count(j) < 2)
    return;
  // The widest child continues the parent; where two are about as wide (within 15 %), the one that
  // goes on most nearly in the parent's direction (a side branch's axis turns off where the lumens part).
  // The direction in: along the parent's axis as the moves upstream left it (a continuation re-routed
  // there comes in along the parent, not across the merged lumen from the old branch point: varied
  // seed 184's LCX at OM1b, 4 mm past OM1).
  const double reach = 2.0 * radius[j];
  const bool inTree = tree.Contains(j);
  const Tree& upstream = inTree ? tree : axis;
  const std::vector<Vec3>& at = inTree ? out.position : position;
  Vec3 in = at[j];
  for (int v = j; upstream.parent[v] >= 0 && Distance(in, at[j]) < reach;)
    v = upstream.parent[v], in = at[v];
  in = at[j] - in;
  std::vector<double> width;
  for (const int* c = children.begin(j); c != children.end(j); ++c)
    width.push_back(ChainWidth(*c, children, radius));
  const double widest = *std::max_element(width.begin(), width.end());
  int main = -1;
  double straightest = -2.0;
  for (int k = 0; k < children.Count(j); ++k)
  {
    if (width[k] < 0.85 * widest)
      continue;
    int v = children.begin(j)[k];
    while (children.Count(v) == 1 && Distance(position[v], position[j]) < reach)
      v = *children.begin(v);
    const Vec3 ahead = position[v] - position[j];
    const double cosine = Dot(in, ahead) / std::max(1e-12, Norm(in) * Norm(ahead));
    if (cosine > straightest)
      straightest = cosine, main = children.begin(j)[k];
  }
  std::vector<int> ownReference; // the side branch's reference where StraightOwnAxis relabelled
  if (children.Count(j) == 2)
    main = StraightOwnAxis(j, main, axis, children, position, radius, upstream, at, inTree ? out.radius : radius,
                           options, ownReference);
  const std::size_t firstMove = out.moves.size();
  int widestMove = -1; // the move of the widest side branch moved at j (index in out.moves)
  double widestMoved = 0.0;
  bool unparted = false; // a side branch that reaches a branch point before it can be fitted past its parting
  for (const int* c = children.begin(j); c != children.end(j); ++c)
  {
    if (*c == main)
      continue;
    const std::vector<int> side = SidePath(*c, children, position, options.sideReachMm, options.shortEndMm);
    const std::vector<int> parent =
      ownReference.empty() ? ParentPath(j, *c, axis, children, position, radius, options.parentUpReachMm, options.parentReachMm)
                           : ownReference;
    if (parent.size() < 3)
      continue;
    const double sideRadius = MedianRadius(side, position, radius, options.sideRadiusReachMm);
    if (!Reroute(side, sideRadius, parent, parent.size(), position, radius, children, surface, tets, options, j, out, true))
      unparted = unparted ||
                 (children.Count(side.back()) > 1 && !FitOwnAxis(side, sideRadius, parent, position, radius, options));
    else if (sideRadius > widestMoved)
      widestMoved = sideRadius, widestMove = int(out.moves.size()) - 1;
  }
  // The continuation by width turns off at a wide angle while a side branch goes straight on, and no
  // side branch's take-off moved off j (a straight daughter's axis meets the parent's all along): the
  // widths misled (the first nodes' radii dip in the crotch), and the daughter turning off is the side
  // branch. Its take-off is sought as any side branch's, on the parent's axis down the straight one.
  bool stayed = true;
  for (std::size_t m = firstMove; m < out.moves.size(); ++m)
    stayed = stayed && out.moves[m].newBranchPoint == j;
  double straightSide = -1.0;
  bool stub = unparted; // a side branch that branches again before it could be fitted
  for (const int* c = children.begin(j); c != children.end(j); ++c)
    if (*c != main)
    {
      straightSide = std::max(straightSide, ChordCosine(j, *c, axis, children, position, radius[j]));
      stub = stub || IsStub(*c, children, position, options);
    }
  // Or the side branch is a stub that branches at once, or before it parts from the parent's lumen, while
  // the continuation is an unbranched end: the stub is the parent going on to its next branch point (varied
  // seed 27's RCA, through AM1b's mouth; seed 272's LAD, 2.0 mm through D2's, and seed 307's RCA, 2.8 mm
  // through AM1's, D2 and AM1 taken to continue it).
  const bool stubbed = stub && std::isfinite(EndLength(main, children, position));
  if (stayed && (stubbed || (straightSide > std::cos(options.straightDegrees * M_PI / 180.0) &&
                             ChordCosine(j, main, axis, children, position, radius[j]) <
                               std::cos(options.turningDegrees * M_PI / 180.0))))
  {
    const std::vector<int> side = SidePath(main, children, position, options.sideReachMm, options.shortEndMm);
    const std::vector<int> parent = ParentPath(j, main, axis, children, position, radius, options.parentUpReachMm, options.parentReachMm);
    if (parent.size() >= 3)
      Reroute(side, MedianRadius(side, position, radius, options.sideRadiusReachMm), parent, parent.size(), position, radius,
              children, surface, tets, options, j, out, true);
    return;
  }
  // The side branch about as wide as the continuation and its take-off moved upstream by a radius of
  // the continuation or more (radii: medians over `sideRadiusReachMm`, the first nodes' radii dip in
  // the crotch): the continuation ran through the merged lumen too.
  const double mainRadius =
    widestMove < 0 ? 0.0
                   : MedianRadius(SidePath(main, children, position, options.sideReachMm, options.shortEndMm), position,
                                  radius, options.sideRadiusReachMm);
  if (widestMove >= 0 && widestMoved >= options.continuationWidth * mainRadius &&
      Distance(out.moves[std::size_t(widestMove)].takeOff, position[j]) >= mainRadius)
    RerouteContinuation(j, main, out.moves[std::size_t(widestMove)], widestMoved, surface, tets, options, out);
}

} // namespace

PlacedJunctions PlaceJunctions(const Tree& axis, const std::vector<Vec3>& position, const std::vector<double>& radius,
                               const SurfaceQuery& surface, const TetMesh& tets, const JunctionOptions& options)
{
  PlacedJunctions out{axis, position, radius, {}};
  const Children children = BuildChildren(axis);
  Tree& tree = out.axis;
  // From the roots down: a side branch's take-off is sought on its parent's axis as the moves upstream left it
  // (an earlier move that re-routed it there gives the take-off the node on the new route).
  std::vector<int> points;
  for (int j : TopDownOrder(axis, children))
    if (axis.parent[j] >= 0 && children.Count(j) >= 2)
      points.push_back(j);
  if (!options.lookAhead || points.size() < 2 || std::thread::hardware_concurrency() < 2)
    for (int j : points)
      PlaceAt(j, axis, children, position, radius, surface, tets, options, out);
  else
  {
    // The look-ahead: a second thread takes the branch points from the last up, on its own copy of the
    // axis (no move upstream made yet), while the surface keeps every answer. Where a branch point asks the
    // same there as in the pass from the roots (most do: a move changes the axis near its own branch point
    // only), the pass finds the answers kept. They are the surface's own: the result is the same without it.
    const SurfaceQuery::Memo memo(surface);
    std::atomic<int> started{0}; // branch points the pass from the roots has begun
    std::thread ahead([&] {
      try
      {
        memo.Speculate(); // on a core nothing else wants; given up when the memo closes
        PlacedJunctions scratch{axis, position, radius, {}};
        for (int k = int(points.size()) - 1; k >= started.load(); --k)
          PlaceAt(points[std::size_t(k)], axis, children, position, radius, surface, tets, options, scratch);
      }
      catch (...)
      {
        // Given up (SurfaceQuery::Memo::Closed) or failed: only answers ahead are lost, the pass from the
        // roots asks for itself.
      }
    });
    struct Join // the look-ahead ends with this pass, also when the pass throws
    {
      const SurfaceQuery::Memo& memo;
      std::atomic<int>& started;
      std::thread& ahead;
      int count;
      ~Join()
      {
        started = count;
        memo.Close();
        ahead.join();
      }
    } join{memo, started, ahead, int(points.size())};
    for (std::size_t k = 0; k < points.size(); ++k)
    {
      started = int(k) + 1;
      PlaceAt(points[k], axis, children, position, radius, surface, tets, options, out);
    }
  }
  if (!out.moves.empty())
  {
    // A subtree removed above may have held a node a move re-hung something from: what no longer
    // reaches a root goes too.
    std::vector<char> reached(tree.parent.size(), 0);
    for (int v : TopDownOrder(tree, BuildChildren(tree)))
      reached[v] = 1;
    for (std::size_t v = 0; v < tree.parent.size(); ++v)
      if (tree.Contains(int(v)) && !reached[v])
        tree.parent[v] = Tree::kAbsent;
  }
  return out;
}

} // namespace medialabc
