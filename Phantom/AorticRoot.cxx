// SPDX-License-Identifier: AGPL-3.0-or-later
#include "AorticRoot.h"

#include "PhantomGeometry.h"

#include <algorithm>
#include <cmath>

namespace medialabc::phantom {

AorticRoot PlaceAorticRoot(const Point& lcaOstium, const Point& rcaOstium) {
  const Point a{lcaOstium[0], lcaOstium[1], 0.0}, b{rcaOstium[0], rcaOstium[1], 0.0};
  const double half = Dist(a, b) / 2;
  AorticRoot aorta;
  aorta.radius = std::max(12.0, half + 2.0);
  const Point middle = Lerp(a, b, 0.5);
  Point normal = Normalized(Cross(Sub(b, a), {0.0, 0.0, 1.0}));
  if (Dot(normal, middle) > 0) normal = Scale(normal, -1.0); // toward the long axis (x = y = 0)
  const Point centre = Add(middle, Scale(normal, std::sqrt(aorta.radius * aorta.radius - half * half)));
  aorta.bottom = {centre[0], centre[1], std::min(lcaOstium[2], rcaOstium[2]) - 2.5};
  aorta.height = 20.0;
  return aorta;
}

bool Inside(const AorticRoot& aorta, const Point& p) {
  const double dx = p[0] - aorta.bottom[0], dy = p[1] - aorta.bottom[1], dz = p[2] - aorta.bottom[2];
  return dz >= 0 && dz <= aorta.height && dx * dx + dy * dy <= aorta.radius * aorta.radius;
}

namespace {

// How far the tube of radius r around p reaches into the cylinder (> 0: it does).
double Reach(const AorticRoot& aorta, const Point& p, double r) {
  const double radial = aorta.radius - std::hypot(p[0] - aorta.bottom[0], p[1] - aorta.bottom[1]);
  const double dz = p[2] - aorta.bottom[2];
  const double vertical = std::min(dz, aorta.height - dz);
  return std::min(radial, vertical) + r;
}

} // namespace

std::vector<std::string> AorticRootClashes(const AorticRoot& aorta, const std::vector<ArteryTruth>& arteries) {
  std::vector<std::string> clashes;
  for (const ArteryTruth& artery : arteries)
    for (const Branch& branch : artery.branches) {
      const double clear = 3.0 * artery.branches[0].radii[0];
      double worst = 0.0, s = branch.parent < 0 ? 0.0 : clear; // side branches start downstream anyway
      for (std::size_t i = 0; i < branch.points.size(); ++i) {
        if (i > 0) s += Dist(branch.points[i - 1], branch.points[i]);
        if (s > clear) worst = std::max(worst, Reach(aorta, branch.points[i], branch.radii[i]));
      }
      if (worst > 0)
        clashes.push_back(artery.name + " " + branch.name + " reaches " + std::to_string(worst) +
                          " mm into the aortic root away from its ostium");
    }
  return clashes;
}

} // namespace medialabc::phantom
