// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MergedLumenTrace.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

/// Two unit vectors perpendicular to the unit vector u and to each other.
std::pair<Vec3, Vec3> Frame(const Vec3& u)
{
  const Vec3 seed = std::abs(u[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  Vec3 e1 = Cross(u, seed);
  e1 = (1.0 / Norm(e1)) * e1;
  return {e1, Cross(u, e1)};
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
  for (double length = 0.0; length < options.maxLengthMm; length += step)
  {
    const Vec3 predicted = c + step * u;
    if (!surface.Inside(predicted))
      break; // the wall distance outside grows without bound: no climb from there
    // Climb the wall distance in the cross-section through the predicted point (inside, so steps of at
    // most half the wall distance stay inside), no further than a centre may shift.
    const auto [e1, e2] = Frame(u);
    Vec3 x = predicted;
    double wall = surface.WallDistance(x);
    for (double probe = 0.25 * r; probe > 0.02 * r && Distance(x, predicted) <= options.maxShiftRadii * r;)
    {
      const double s = std::min(probe, 0.5 * wall);
      Vec3 best = x;
      double bestWall = wall;
      for (const Vec3& d : {e1, -1.0 * e1, e2, -1.0 * e2})
        if (const Vec3 y = x + s * d; surface.WallDistance(y) > bestWall)
          best = y, bestWall = surface.WallDistance(y);
      if (bestWall > wall)
        x = best, wall = bestWall;
      else
        probe *= 0.5;
    }
    if (!(wall >= options.minWall * r && wall <= options.maxWall * r) ||
        Distance(x, predicted) > options.maxShiftRadii * r)
      break;
    // A lobe: the wall distance dips on the way to the parent's axis.
    const Vec3 p = NearestOnPolyline(x, parentAxis);
    const double toParent = Distance(x, p);
    if (toParent < 0.3 * r)
      break;
    const Vec3 d = (1.0 / toParent) * (p - x);
    double waist = std::numeric_limits<double>::infinity();
    const double span = std::min(toParent, 1.5 * r);
    for (int k = 1; k <= 8; ++k)
      waist = std::min(waist, surface.WallDistance(x + (span * double(k) / 8.0) * d));
    if (!(waist <= wall - options.waistRadii * r))
      break;
    // The direction back: the last move, smoothed with the one before.
    const Vec3 moved = x - c;
    if (Norm(moved) > 0.0)
    {
      u = u + (1.0 / Norm(moved)) * moved;
      u = (1.0 / Norm(u)) * u;
    }
    centres.push_back(x);
    c = x;
  }
  return centres;
}

} // namespace medialabc
