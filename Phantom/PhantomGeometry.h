// SPDX-License-Identifier: AGPL-3.0-or-later
// The phantom's fixed geometry (LV semi-axes, clearances, sampling steps), small vector algebra on
// Point, the random streams, and the epicardium ellipsoid the coronary walker moves on. Internal to
// the MedialABCPhantom library. All lengths in mm, frame LPS (+x left, +y posterior, +z superior).
#ifndef MEDIALABC_PHANTOM_GEOMETRY_H
#define MEDIALABC_PHANTOM_GEOMETRY_H

#include "PhantomTruth.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace medialabc::phantom {

inline constexpr Point kOuter{27.0, 27.0, 50.0}; // epicardium semi-axes; apex at z = -50
inline constexpr Point kInner{17.0, 17.0, 39.0}; // endocardium: 10 mm wall radially, 11 mm at the apex
inline constexpr double kBaseZ = 12.0;           // base plane closing the shell
inline constexpr double kWallMm = 10.0;
inline constexpr double kGap = 0.3;        // artery surface to epicardium clearance
inline constexpr double kMinRadius = 0.5;  // no artery is thinner
inline constexpr double kSampleStep = 0.25; // target centerline sample spacing
inline constexpr double kWalkStep = 0.05;  // surface walk step (centerlines are resampled afterwards)
inline constexpr double kBlendK = 0.3;     // smooth-union width where branches meet
inline constexpr double kFar = 10.0;       // field value outside the narrow band
inline constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- small vector algebra
inline Point Add(const Point& a, const Point& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Point Sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Point Scale(const Point& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double Dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Point Cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double Norm(const Point& a) { return std::sqrt(Dot(a, a)); }
inline double Dist(const Point& a, const Point& b) { return Norm(Sub(a, b)); }
inline Point Normalized(const Point& a) { return Scale(a, 1.0 / Norm(a)); }
inline Point Lerp(const Point& a, const Point& b, double w) { return Add(a, Scale(Sub(b, a), w)); }
inline double Rad(double deg) { return deg * kPi / 180.0; }

// Rotates v by `angle` radians about the unit axis k (right-handed).
inline Point Rotate(const Point& v, const Point& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Add(Add(Scale(v, c), Scale(Cross(k, v), s)), Scale(k, Dot(k, v) * (1.0 - c)));
}

// Rounds to 0.1 µm so truth.json and the meshed geometry hold identical numbers (and no -0).
inline double Round4(double x) { return std::round(x * 1e4) / 1e4 + 0.0; }

inline double Uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// Independent deterministic random stream per purpose, so e.g. --holes does not change the trees.
inline std::mt19937 Stream(unsigned seed, unsigned purpose) {
  std::seed_seq seq{seed, purpose};
  return std::mt19937(seq);
}

// ---------------------------------------------------------------- epicardium geometry
// Signed distance estimate (mm) to an origin-centred ellipsoid: exact sign, first-order magnitude.
inline double EllipsoidDistance(const Point& p, const Point& s) {
  const double k0 = Norm({p[0] / s[0], p[1] / s[1], p[2] / s[2]});
  const double k1 = Norm({p[0] / (s[0] * s[0]), p[1] / (s[1] * s[1]), p[2] / (s[2] * s[2])});
  return k1 > 0.0 ? k0 * (k0 - 1.0) / k1 : -std::min({s[0], s[1], s[2]});
}

// Radial projection onto the epicardium; keeps the surface walker on the surface.
inline Point OnEpicardium(const Point& p) {
  return Scale(p, 1.0 / Norm({p[0] / kOuter[0], p[1] / kOuter[1], p[2] / kOuter[2]}));
}

// Outward unit normal of the epicardium at a surface point.
inline Point EpicardiumNormal(const Point& p) {
  return Normalized({p[0] / (kOuter[0] * kOuter[0]), p[1] / (kOuter[1] * kOuter[1]), p[2] / (kOuter[2] * kOuter[2])});
}

// Epicardium point at polar angle theta (from +z, apex at 180) and azimuth phi (from +x toward +y), degrees.
inline Point EpicardiumAt(double thetaDeg, double phiDeg) {
  const double t = Rad(thetaDeg), f = Rad(phiDeg);
  return {kOuter[0] * std::sin(t) * std::cos(f), kOuter[1] * std::sin(t) * std::sin(f), kOuter[2] * std::cos(t)};
}

// Part of v tangent to a surface with unit normal n.
inline Point Tangential(const Point& v, const Point& n) { return Sub(v, Scale(n, Dot(v, n))); }

// Unit surface tangents toward the apex and toward increasing azimuth (undefined at the apex itself).
inline Point TowardApex(const Point& p) { return Normalized(Tangential({0.0, 0.0, -1.0}, EpicardiumNormal(p))); }
inline Point Eastward(const Point& p) { return Normalized(Tangential({-p[1], p[0], 0.0}, EpicardiumNormal(p))); }

// Heading psi degrees from "toward the apex", positive toward increasing azimuth.
inline Point HeadingAt(const Point& foot, double psiDeg) {
  return Rotate(TowardApex(foot), EpicardiumNormal(foot), Rad(psiDeg));
}

} // namespace medialabc::phantom

#endif
