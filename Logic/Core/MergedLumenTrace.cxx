// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MergedLumenTrace.h"

#include <algorithm>
#include <cmath>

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
    if (!(wall >= options.minWall * r && wall <= options.maxWall * r) ||
        Distance(x, predicted) > options.maxShiftRadii * r)
      break;
    // A lobe: the wall distance dips on the way to the parent's axis.
    const Vec3 p = NearestOnPolyline(x, parentAxis);
    const double toParent = Distance(x, p);
    if (toParent < 0.3 * r)
      break;
    const Vec3 d = (1.0 / toParent) * (p - x);
    const double span = std::min(toParent, 1.5 * r);
    bool waist = false;
    for (int k = 1; k <= 8 && !waist; ++k)
      waist = surface.WallDistance(x + (span * double(k) / 8.0) * d) <= wall - options.waistRadii * r;
    if (!waist)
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
