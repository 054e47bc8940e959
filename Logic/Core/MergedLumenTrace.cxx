// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MergedLumenTrace.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace medialabc {
namespace {

/// The nearest point of the polyline to p.
Vec3 NearestOnPolyline(const Vec3& p, const std::vector<Vec3>& line)
{
  Vec3 best = line.front();
  double bestDistance = Distance(p, best);
  for (std::size_t k = 0; k + 1 < line.size(); ++k)
  {
    const Vec3 ab = line[k + 1] - line[k];
    const double l2 = Dot(ab, ab);
    const double t = l2 > 0.0 ? std::clamp(Dot(p - line[k], ab) / l2, 0.0, 1.0) : 0.0;
    const Vec3 q = line[k] + t * ab;
    if (const double d = Distance(p, q); d < bestDistance)
      bestDistance = d, best = q;
  }
  return best;
}

/// Where the lobe has no waist any more but still stands out of the parent's lumen: in the cross-section
/// through `predicted` normal to the parent's axis, the parent's circle fitted to the wall on the side away
/// from the lobe (rays from the parent's axis point), and the side branch's centre `r` over the cosine of its
/// tilt (`direction` against the parent's axis) in from the wall point farthest from that circle's centre
/// (rays within 32 degrees of the lobe's direction: for a circle and an ellipse overlapping so, the farthest
/// point lies on the line through both centres). None where the wall stands out by less than `minBulge`,
/// the circle does not fit, the tilt is over 45 degrees or a ray misses.
std::optional<Vec3> BulgeCentre(const Vec3& predicted, const Vec3& direction, double r, const std::vector<Vec3>& parentAxis,
                                const SurfaceQuery& surface, double minBulge)
{
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kMaxTilt = 45.0 * kPi / 180.0; // steeper, the cross-section is no longer two near circles
  std::size_t nearest = 0;
  double nearestDistance = 0.0;
  for (std::size_t k = 0; k + 1 < parentAxis.size(); ++k)
  {
    const Vec3 ab = parentAxis[k + 1] - parentAxis[k];
    const double l2 = Dot(ab, ab);
    const double t = l2 > 0.0 ? std::clamp(Dot(predicted - parentAxis[k], ab) / l2, 0.0, 1.0) : 0.0;
    if (const double d = Distance(predicted, parentAxis[k] + t * ab); k == 0 || d < nearestDistance)
      nearestDistance = d, nearest = k;
  }
  Vec3 axis = parentAxis[nearest + 1] - parentAxis[nearest];
  if (!(Norm(axis) > 0.0))
    return std::nullopt;
  axis = (1.0 / Norm(axis)) * axis;
  // The side branch's tube, tilted from the parent's axis, cuts the cross-section in an ellipse whose
  // half-axis toward the lobe is r over the tilt's cosine.
  const double tilt = std::abs(Dot(direction, axis));
  if (!(tilt >= std::cos(kMaxTilt)))
    return std::nullopt;
  const double reach = r / tilt;
  // The cross-section's frame: e1 toward the lobe.
  auto frame = [&](const Vec3& centre, Vec3& e1, Vec3& e2) {
    Vec3 toward = predicted - centre;
    toward = toward - Dot(toward, axis) * axis;
    if (!(Norm(toward) > 0.1 * r))
      return false;
    e1 = (1.0 / Norm(toward)) * toward, e2 = Cross(axis, e1);
    return true;
  };
  Vec3 centre = parentAxis[nearest] + Dot(predicted - parentAxis[nearest], axis) * axis, e1, e2;
  if (!frame(centre, e1, e2))
    return std::nullopt;
  // The parent's circle (Kasa's least squares fit) through the wall away from the lobe.
  constexpr int kFit = 13;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, sz = 0, sxz = 0, syz = 0;
  double xs[kFit], ys[kFit];
  for (int i = 0; i < kFit; ++i)
  {
    const double a = 0.5 * kPi + kPi * double(i) / double(kFit - 1);
    const std::optional<double> h = surface.RayHit(centre, std::cos(a) * e1 + std::sin(a) * e2);
    if (!h)
      return std::nullopt;
    const double x = *h * std::cos(a), y = *h * std::sin(a), z = x * x + y * y;
    xs[i] = x, ys[i] = y;
    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y, sz += z, sxz += x * z, syz += y * z;
  }
  // Minimise sum (x^2 + y^2 - 2ax - 2by - c)^2: the normal equations in (a, b, c), by Cramer's rule.
  const double m[3][3] = {{4 * sxx, 4 * sxy, 2 * sx}, {4 * sxy, 4 * syy, 2 * sy}, {2 * sx, 2 * sy, double(kFit)}};
  const double v[3] = {2 * sxz, 2 * syz, sz};
  auto det = [&](int column) { // of m with that column replaced by v (none: -1)
    auto e = [&](int i, int j) { return j == column ? v[i] : m[i][j]; };
    return e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1)) - e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0)) +
           e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0));
  };
  const double d = det(-1);
  if (!(std::abs(d) > 1e-12))
    return std::nullopt;
  const double ca = det(0) / d, cb = det(1) / d, cc = det(2) / d;
  const double parentRadius = std::sqrt(std::max(0.0, cc + ca * ca + cb * cb));
  double misfit = 0.0;
  for (int i = 0; i < kFit; ++i)
    misfit = std::max(misfit, std::abs(std::hypot(xs[i] - ca, ys[i] - cb) - parentRadius));
  if (!(parentRadius > r) || misfit > 0.1 * r)
    return std::nullopt; // not a circle there: another branch's mouth, a bend
  centre = centre + ca * e1 + cb * e2;
  if (!surface.Inside(centre) || !frame(centre, e1, e2))
    return std::nullopt;
  // The farthest wall point toward the lobe, refined by a parabola through the best ray and its neighbours.
  constexpr int kFan = 9;
  const double spread = 32.0 * kPi / 180.0, spacing = 2.0 * spread / double(kFan - 1);
  double h[kFan];
  int best = 0;
  for (int i = 0; i < kFan; ++i)
  {
    const double a = -spread + spacing * double(i);
    const std::optional<double> hit = surface.RayHit(centre, std::cos(a) * e1 + std::sin(a) * e2);
    if (!hit)
      return std::nullopt;
    h[i] = *hit;
    if (h[i] > h[best])
      best = i;
  }
  if (best == 0 || best == kFan - 1)
    return std::nullopt; // the farthest point lies outside the fan: no lobe there
  const double curve = h[best - 1] - 2.0 * h[best] + h[best + 1];
  const double shift = curve < 0.0 ? std::clamp(0.5 * (h[best - 1] - h[best + 1]) / curve, -0.5, 0.5) : 0.0;
  const double a = -spread + spacing * (double(best) + shift);
  const Vec3 u = std::cos(a) * e1 + std::sin(a) * e2;
  const std::optional<double> far = surface.RayHit(centre, u);
  if (!far || *far - parentRadius < minBulge)
    return std::nullopt;
  return centre + (*far - reach) * u;
}

} // namespace

std::vector<Vec3> TraceMergedSide(const Vec3& parting, const Vec3& back, double sideRadius,
                                  const std::vector<Vec3>& parentAxis, const SurfaceQuery& surface,
                                  const LobeTraceOptions& options)
{
  std::vector<Vec3> centres;
  if (parentAxis.size() < 2 || !(sideRadius > 0.0) || !(Norm(back) > 0.0))
    return centres;
  const double r = sideRadius;
  const double step = std::max(0.2, options.stepRadii * r);
  Vec3 u = (1.0 / Norm(back)) * back, c = parting;
  bool bulging = false; // past the lobe's waist, nearer the take-off
  double lobeRadius = r; // the side branch's radius there: the last lobe centre's wall distance
  // The direction back: the last move, smoothed with the one before.
  auto Advance = [&](const Vec3& x) {
    const Vec3 moved = x - c;
    if (Norm(moved) > 0.0)
    {
      u = u + (1.0 / Norm(moved)) * moved;
      u = (1.0 / Norm(u)) * u;
    }
    centres.push_back(x);
    c = x;
  };
  for (double length = 0.0; length < options.maxLengthMm; length += step)
  {
    const Vec3 predicted = c + step * u;
    if (!surface.Inside(predicted))
      break; // the wall distance outside grows without bound: no climb from there
    if (bulging)
    {
      // Past the lobe's waist: the side branch's centre from how far its wall stands out of the parent's.
      const std::optional<Vec3> x = BulgeCentre(predicted, u, lobeRadius, parentAxis, surface, options.minBulgeRadii * r);
      if (!x || Distance(*x, predicted) > options.maxShiftRadii * r || !surface.Inside(*x))
        break;
      Advance(*x);
      continue;
    }
    // Climb the wall distance in the cross-section through the predicted point, away from the nearest
    // wall point (the distance's gradient, in the cross-section), halving the step where it does not
    // rise (inside, steps of at most half the wall distance stay inside), no further than a centre may shift.
    Vec3 x = predicted, wallPoint = surface.ClosestPoint(x);
    double wall = Distance(x, wallPoint);
    for (double probe = 0.25 * r; probe > 0.02 * r && Distance(x, predicted) <= options.maxShiftRadii * r;)
    {
      Vec3 away = x - wallPoint;
      away = away - Dot(away, u) * u;
      if (!(Norm(away) > 1e-12))
        break;
      const Vec3 y = x + (std::min(probe, 0.5 * wall) / Norm(away)) * away;
      const Vec3 yWall = surface.ClosestPoint(y);
      if (const double w = Distance(y, yWall); w > wall)
        x = y, wallPoint = yWall, wall = w;
      else
        probe *= 0.5;
    }
    const bool lobe = wall >= options.minWall * r && wall <= options.maxWall * r &&
                      Distance(x, predicted) <= options.maxShiftRadii * r;
    // A lobe: the wall distance dips on the way to the parent's axis.
    const Vec3 p = NearestOnPolyline(x, parentAxis);
    const double toParent = Distance(x, p);
    bool waist = false;
    if (lobe && toParent >= 0.3 * r)
    {
      const Vec3 d = (1.0 / toParent) * (p - x);
      const double span = std::min(toParent, 1.5 * r);
      for (int k = 1; k <= 8 && !waist; ++k)
        waist = surface.WallDistance(x + (span * double(k) / 8.0) * d) <= wall - options.waistRadii * r;
    }
    if (!waist)
    {
      if (centres.empty() || options.minBulgeRadii <= 0.0)
        break;
      bulging = true; // a lobe was traced: go on by its bulge from this step
      length -= step;
      continue;
    }
    lobeRadius = wall;
    Advance(x);
  }
  return centres;
}

} // namespace medialabc
