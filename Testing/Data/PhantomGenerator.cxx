// SPDX-License-Identifier: AGPL-3.0-or-later
// medialabc-phantom: deterministic synthetic heart phantom (LV shell + LCA and RCA trees) with
// ground truth (truth.json). All lengths in mm, frame LPS (+x left, +y posterior, +z superior).
#include "PhantomTruth.h"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkQuadricDecimation.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace ph = medialabc::phantom;
using ph::Point;

constexpr Point kOuter{27.0, 27.0, 50.0}; // epicardium semi-axes; apex at z = -50
constexpr Point kInner{17.0, 17.0, 39.0}; // endocardium: 10 mm wall radially, 11 mm at the apex
constexpr double kBaseZ = 12.0;           // base plane closing the shell
constexpr double kWallMm = 10.0;
constexpr double kGap = 0.3;        // artery surface to epicardium clearance
constexpr double kMinRadius = 0.5;  // no artery is thinner
constexpr double kSampleStep = 0.25; // target centerline sample spacing
constexpr double kWalkStep = 0.05;  // surface walk step (centerlines are resampled afterwards)
constexpr double kBlendK = 0.3;     // smooth-union width where branches meet
constexpr double kFar = 10.0;       // field value outside the narrow band
constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- small vector algebra
Point Add(const Point& a, const Point& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Point Sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point Scale(const Point& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double Dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point Cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double Norm(const Point& a) { return std::sqrt(Dot(a, a)); }
double Dist(const Point& a, const Point& b) { return Norm(Sub(a, b)); }
Point Normalized(const Point& a) { return Scale(a, 1.0 / Norm(a)); }
Point Lerp(const Point& a, const Point& b, double w) { return Add(a, Scale(Sub(b, a), w)); }
double Rad(double deg) { return deg * kPi / 180.0; }

// Rotates v by `angle` radians about the unit axis k (right-handed).
Point Rotate(const Point& v, const Point& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Add(Add(Scale(v, c), Scale(Cross(k, v), s)), Scale(k, Dot(k, v) * (1.0 - c)));
}

// Rounds to 0.1 µm so truth.json and the meshed geometry hold identical numbers (and no -0).
double Round4(double x) { return std::round(x * 1e4) / 1e4 + 0.0; }

double Uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// Independent deterministic random stream per purpose, so e.g. --holes does not change the trees.
std::mt19937 Stream(unsigned seed, unsigned purpose) {
  std::seed_seq seq{seed, purpose};
  return std::mt19937(seq);
}

// ---------------------------------------------------------------- epicardium geometry
// Signed distance estimate (mm) to an origin-centred ellipsoid: exact sign, first-order magnitude.
double EllipsoidDistance(const Point& p, const Point& s) {
  const double k0 = Norm({p[0] / s[0], p[1] / s[1], p[2] / s[2]});
  const double k1 = Norm({p[0] / (s[0] * s[0]), p[1] / (s[1] * s[1]), p[2] / (s[2] * s[2])});
  return k1 > 0.0 ? k0 * (k0 - 1.0) / k1 : -std::min({s[0], s[1], s[2]});
}

// Radial projection onto the epicardium; keeps the surface walker on the surface.
Point OnEpicardium(const Point& p) {
  return Scale(p, 1.0 / Norm({p[0] / kOuter[0], p[1] / kOuter[1], p[2] / kOuter[2]}));
}

// Outward unit normal of the epicardium at a surface point.
Point EpicardiumNormal(const Point& p) {
  return Normalized({p[0] / (kOuter[0] * kOuter[0]), p[1] / (kOuter[1] * kOuter[1]), p[2] / (kOuter[2] * kOuter[2])});
}

// Epicardium point at polar angle theta (from +z, apex at 180) and azimuth phi (from +x toward +y), degrees.
Point EpicardiumAt(double thetaDeg, double phiDeg) {
  const double t = Rad(thetaDeg), f = Rad(phiDeg);
  return {kOuter[0] * std::sin(t) * std::cos(f), kOuter[1] * std::sin(t) * std::sin(f), kOuter[2] * std::cos(t)};
}

// Part of v tangent to a surface with unit normal n.
Point Tangential(const Point& v, const Point& n) { return Sub(v, Scale(n, Dot(v, n))); }

// Unit surface tangents toward the apex and toward increasing azimuth (undefined at the apex itself).
Point TowardApex(const Point& p) { return Normalized(Tangential({0.0, 0.0, -1.0}, EpicardiumNormal(p))); }
Point Eastward(const Point& p) { return Normalized(Tangential({-p[1], p[0], 0.0}, EpicardiumNormal(p))); }

// Heading psi degrees from "toward the apex", positive toward increasing azimuth.
Point HeadingAt(const Point& foot, double psiDeg) {
  return Rotate(TowardApex(foot), EpicardiumNormal(foot), Rad(psiDeg));
}

// ---------------------------------------------------------------- centerline growth
// Desired travel direction at a surface point, given the current heading and the s mm walked so far
// (zero vector: no preference).
using Steer = std::function<Point(const Point& foot, const Point& heading, double s)>;

// An exact centre point a branch starts or ends at, its epicardium foot, and its height above it.
struct Anchor {
  Point centre, foot;
  double offset;
};

struct GrowSpec {
  double length;                          // surface arc length (mm); an arriving walk stops at its end anchor
  double r0, r1;                          // radius at start and end (mm), linear taper, >= kMinRadius
  Steer steer;                            // empty: walk straight (geodesic) apart from the wiggle
  double gain, maxTurn;                   // turn rate per radian of heading error (1/mm), cap (rad/mm)
  double wiggleAmp, wigglePeriod, wigglePhase; // rad/mm, mm, rad: gentle tortuosity
  std::optional<Anchor> start, end;       // start: junction on the parent; end: arrive here (loop)
};

// A branch with the epicardium foot of every centerline point (children start from the feet).
struct GrownBranch {
  ph::Branch branch;
  std::vector<Point> feet;
};

// Spec with a random wiggle; steering and anchors are filled in by the caller.
GrowSpec BasicSpec(double length, double r0, double r1, std::mt19937& rng) {
  GrowSpec g{length, r0, r1, {}, 0.0, 0.0, 0.0, 0.0, 0.0, std::nullopt, std::nullopt};
  g.wiggleAmp = Uniform(rng, 0.004, 0.012);
  g.wigglePeriod = Uniform(rng, 20.0, 35.0);
  g.wigglePhase = Uniform(rng, 0.0, 2.0 * kPi);
  return g;
}

// Signed turn rate (rad/mm, counter-clockwise seen from outside) toward the steering direction.
double TurnRate(const GrowSpec& g, const Point& foot, const Point& heading, const Point& n, double s) {
  double turn = g.wiggleAmp * std::sin(2.0 * kPi * s / g.wigglePeriod + g.wigglePhase);
  if (!g.steer) return turn;
  const Point want = Tangential(g.steer(foot, heading, s), n);
  if (Norm(want) < 1e-9) return turn;
  const double error = std::atan2(Dot(Cross(heading, want), n), Dot(heading, want));
  return turn + std::clamp(g.gain * error, -g.maxTurn, g.maxTurn);
}

// Walks the epicardium from `foot` along `heading`; returns the dense feet, or nothing if an
// arriving walk (g.end set) does not reach its end within g.length.
std::vector<Point> WalkSurface(Point foot, Point heading, const GrowSpec& g) {
  std::vector<Point> feet{foot};
  for (double s = 0.0; s < g.length; s += kWalkStep) {
    if (g.end && Dist(foot, g.end->foot) < 2.0 * kWalkStep) {
      feet.push_back(g.end->foot);
      return feet;
    }
    const Point n = EpicardiumNormal(foot);
    heading = Normalized(Tangential(heading, n));
    heading = Rotate(heading, n, TurnRate(g, foot, heading, n, s) * kWalkStep);
    foot = OnEpicardium(Add(foot, Scale(heading, kWalkStep)));
    feet.push_back(foot);
  }
  return g.end ? std::vector<Point>{} : feet;
}

// Smoothstep on [0, 1]: 0 at x <= 0, 1 at x >= 1.
double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// Lifts the walked feet to the centerline (radius + gap above the epicardium, blended over 4 mm
// from/to the anchors' heights) and resamples it every ~kSampleStep mm.
GrownBranch CenterlineFromFeet(const std::vector<Point>& feet, const GrowSpec& g) {
  std::vector<double> sigma(feet.size(), 0.0);
  for (std::size_t k = 1; k < feet.size(); ++k) sigma[k] = sigma[k - 1] + Dist(feet[k - 1], feet[k]);
  const double total = sigma.back();
  std::vector<Point> centre(feet.size());
  std::vector<double> radius(feet.size());
  for (std::size_t k = 0; k < feet.size(); ++k) {
    radius[k] = std::max(kMinRadius, g.r0 + (g.r1 - g.r0) * sigma[k] / total);
    double offset = radius[k] + kGap;
    if (g.start) offset += (g.start->offset - g.r0 - kGap) * (1.0 - SmoothStep(sigma[k] / 4.0));
    if (g.end) offset += (g.end->offset - g.r1 - kGap) * (1.0 - SmoothStep((total - sigma[k]) / 4.0));
    centre[k] = Add(feet[k], Scale(EpicardiumNormal(feet[k]), offset));
  }
  if (g.start) centre.front() = g.start->centre;
  if (g.end) centre.back() = g.end->centre;
  std::vector<double> arc(centre.size(), 0.0);
  for (std::size_t k = 1; k < centre.size(); ++k) arc[k] = arc[k - 1] + Dist(centre[k - 1], centre[k]);
  const int segments = std::max(2, static_cast<int>(std::lround(arc.back() / kSampleStep)));
  GrownBranch out{{0, "", -1, -1, {}, {}}, {}};
  std::size_t k = 0;
  for (int i = 0; i <= segments; ++i) {
    const double s = arc.back() * i / segments;
    while (k + 2 < arc.size() && arc[k + 1] < s) ++k;
    const double span = arc[k + 1] - arc[k];
    const double w = span > 0.0 ? std::clamp((s - arc[k]) / span, 0.0, 1.0) : 0.0;
    const Point c = i == segments ? centre.back() : Lerp(centre[k], centre[k + 1], w);
    out.branch.points.push_back({Round4(c[0]), Round4(c[1]), Round4(c[2])});
    out.branch.radii.push_back(Round4(radius[k] + w * (radius[k + 1] - radius[k])));
    out.feet.push_back(OnEpicardium(Lerp(feet[k], feet[k + 1], w)));
  }
  return out;
}

// Grows a branch from an epicardium foot point along an initial heading (empty if it cannot arrive).
std::optional<GrownBranch> Grow(const Point& foot, const Point& heading, const GrowSpec& g) {
  const std::vector<Point> feet = WalkSurface(foot, heading, g);
  if (feet.size() < 2) return std::nullopt;
  return CenterlineFromFeet(feet, g);
}

// Junction anchor at centerline point `index` of b.
Anchor AnchorAt(const GrownBranch& b, int index) {
  const Point& c = b.branch.points[index];
  return {c, b.feet[index], Dist(c, b.feet[index])};
}

// Unit centerline tangent at a point index (one-sided at the ends).
Point TangentAt(const ph::Branch& b, int index) {
  const int last = static_cast<int>(b.points.size()) - 1;
  return Normalized(Sub(b.points[std::min(index + 1, last)], b.points[std::max(index - 1, 0)]));
}

// Index of the centerline point about `mm` of arc length from the start, away from both ends.
int IndexAtArc(const ph::Branch& b, double mm) {
  const double spacing = Dist(b.points[0], b.points[1]);
  return std::clamp(static_cast<int>(std::lround(mm / spacing)), 1, static_cast<int>(b.points.size()) - 2);
}

// Appends a branch leaving tree[parent] at point `index`, turned `angleDeg` from the parent's direction
// (positive: counter-clockwise seen from outside). g.r0 must already be set.
void AddChild(std::vector<GrownBranch>& tree, int parent, int index, double angleDeg, GrowSpec g, const std::string& name) {
  g.start = AnchorAt(tree[parent], index);
  const Point n = EpicardiumNormal(g.start->foot);
  const Point heading = Rotate(Normalized(Tangential(TangentAt(tree[parent].branch, index), n)), n, Rad(angleDeg));
  GrownBranch child = *Grow(g.start->foot, heading, g);
  child.branch.id = static_cast<int>(tree.size());
  child.branch.name = name;
  child.branch.parent = parent;
  child.branch.parentPointIndex = index;
  tree.push_back(child);
}

// Steering toward a fixed point while it lies ahead and more than 10 mm away; once passed the walk
// goes straight on, so it never turns back on itself.
Steer Toward(const Point& target) {
  return [target](const Point& p, const Point& heading, double) {
    const Point d = Sub(target, p);
    return Norm(d) > 10.0 && Dot(d, heading) > 0.0 ? d : Point{0.0, 0.0, 0.0};
  };
}

// Steering along the atrioventricular groove: eastward (dir +1) or westward (-1), sinking linearly
// from height z0 to z1 over `length` mm.
Steer Groove(double dir, double z0, double z1, double length) {
  return [=](const Point& p, const Point&, double s) {
    const double zGoal = z0 + (z1 - z0) * std::min(s / length, 1.0);
    return Add(Scale(Eastward(p), dir), Scale(TowardApex(p), std::clamp(0.2 * (p[2] - zGoal), -0.7, 0.7)));
  };
}

// Main vessel radius profile: ~1.8 mm proximal to ~0.7 mm distal.
void MainRadii(GrowSpec& g, std::mt19937& rng) {
  g.r0 = 1.8 * Uniform(rng, 0.97, 1.03);
  g.r1 = 0.7 * Uniform(rng, 0.95, 1.05);
}

// Side branch spec at parent point `index`: starts at 0.6-0.7 x the parent radius, tapers to 0.5 mm.
GrowSpec SideSpec(const GrownBranch& parent, int index, double length, std::mt19937& rng) {
  const double fraction = Uniform(rng, 0.6, 0.7);
  return BasicSpec(length, fraction * parent.branch.radii[index], kMinRadius, rng);
}

// A side branch as patients have them (--anatomy varied): it leaves at 15-70 degrees on either side
// of its parent; past the junction the parent narrows to q = 0.80-0.95 of its radius and the child
// takes the rest of the flow by Murray's law (r_p^3 = r_d^3 + r_s^3), within +-20 %.
struct SideDraw {
  double angle;    // degrees, signed as in AddChild
  double fraction; // child's starting radius / the parent's at the junction
  double narrowing; // q: the parent's radius past the junction / before
};

SideDraw DrawSide(std::mt19937& rng) {
  const double magnitude = Uniform(rng, 15.0, 70.0);
  const double sign = Uniform(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0;
  const double q = Uniform(rng, 0.80, 0.95);
  const double murray = std::cbrt(1.0 - q * q * q) * Uniform(rng, 0.8, 1.2);
  return {sign * magnitude, std::min(murray, 0.85), q};
}

// Narrows tree[parent] past point `index` by `factor` (blended over 1.5 mm): the share of the flow
// its side branch takes there.
void NarrowPast(GrownBranch& parent, int index, double factor) {
  ph::Branch& b = parent.branch;
  double arc = 0.0;
  for (std::size_t k = static_cast<std::size_t>(index) + 1; k < b.points.size(); ++k) {
    arc += Dist(b.points[k - 1], b.points[k]);
    b.radii[k] = Round4(std::max(kMinRadius, b.radii[k] * (1.0 - (1.0 - factor) * SmoothStep(arc / 1.5))));
  }
}

// Adds a drawn side branch of `length` mm at arc `at` mm of tree[parent] and narrows the parent past it.
void AddVariedSide(std::vector<GrownBranch>& tree, int parent, double at, double length, const SideDraw& d,
                   const std::string& name, std::mt19937& rng) {
  const int index = IndexAtArc(tree[parent].branch, at);
  GrowSpec g = BasicSpec(length, std::max(kMinRadius, d.fraction * tree[parent].branch.radii[index]), kMinRadius, rng);
  AddChild(tree, parent, index, d.angle, g, name);
  NarrowPast(tree[parent], index, d.narrowing);
}

// Side branches of one parent at the given arcs (mm), each with probability `pairChance` followed
// 2.5-5 mm on by a second one on the other side (two side branches within a few millimetres).
void AddVariedSides(std::vector<GrownBranch>& tree, int parent, const std::vector<double>& arcs, double minLength,
                    double maxLength, const std::string& prefix, std::mt19937& rng) {
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    const SideDraw d = DrawSide(rng);
    const std::string name = prefix + std::to_string(k + 1);
    AddVariedSide(tree, parent, arcs[k], Uniform(rng, minLength, maxLength), d, name, rng);
    if (Uniform(rng, 0.0, 1.0) < 0.35) {
      SideDraw e = DrawSide(rng);
      e.angle = std::copysign(e.angle, -d.angle);
      AddVariedSide(tree, parent, arcs[k] + Uniform(rng, 2.5, 5.0), Uniform(rng, minLength, maxLength), e, name + "b", rng);
    }
  }
}

// Left coronary tree: LM splitting into LAD (down the anterior wall, over the apex onto the posterior
// wall) and LCX (left AV groove), with 2-3 diagonals and 2 obtuse marginals.
// Ids: LM 0, LAD 1, LCX 2, D1 3, D2 4, [D3 5], OM1, OM2.
std::vector<GrownBranch> BuildLca(std::mt19937& rng, bool varied) {
  const int diagonals = Uniform(rng, 0.0, 1.0) < 0.5 ? 2 : 3;
  const double theta = 74.0 + Uniform(rng, -1.5, 1.5);
  const double phi = -88.0 + Uniform(rng, -5.0, 5.0);
  const Point ostium = EpicardiumAt(theta, phi);
  const double lmHeading = 45.0 + Uniform(rng, -5.0, 5.0);
  const double lmLength = 10.0 * Uniform(rng, 0.9, 1.1);
  GrowSpec lm = BasicSpec(lmLength, 2.0, 1.9, rng);
  std::vector<GrownBranch> tree{*Grow(ostium, HeadingAt(ostium, lmHeading), lm)};
  tree[0].branch.name = "LM";
  const int lmEnd = static_cast<int>(tree[0].branch.points.size()) - 1;

  const double ladLength = 97.0 * Uniform(rng, 0.95, 1.05);
  GrowSpec lad = BasicSpec(ladLength, 0.0, 0.0, rng);
  MainRadii(lad, rng);
  lad.steer = Toward({0.0, 0.0, -kOuter[2]});
  lad.gain = 0.08;
  lad.maxTurn = 0.05;
  const double ladAngle = -45.0 + Uniform(rng, -5.0, 5.0);
  AddChild(tree, 0, lmEnd, ladAngle, lad, "LAD");

  const double lcxLength = 62.0 * Uniform(rng, 0.94, 1.06);
  GrowSpec lcx = BasicSpec(lcxLength, 0.0, 0.0, rng);
  MainRadii(lcx, rng);
  const double z0 = tree[0].branch.points.back()[2];
  lcx.steer = Groove(+1.0, z0, z0 - 4.0, lcxLength);
  lcx.gain = 0.1;
  lcx.maxTurn = 0.06;
  const double lcxAngle = 52.0 + Uniform(rng, -5.0, 5.0);
  AddChild(tree, 0, lmEnd, lcxAngle, lcx, "LCX");

  // Diagonals at 10-14, 33-37 and 56-60 mm keep 3 mm clear of the LAD's 30 % point (27-31 mm), where
  // the territory tests obstruct: a junction's place is defined only to about a vessel diameter.
  if (varied) {
    std::vector<double> diagonalArcs, marginalArcs;
    for (int d = 0; d < diagonals; ++d) diagonalArcs.push_back(12.0 + 23.0 * d + Uniform(rng, -2.0, 2.0));
    for (int m = 0; m < 2; ++m) marginalArcs.push_back(22.0 + 20.0 * m + Uniform(rng, -3.0, 3.0));
    AddVariedSides(tree, 1, diagonalArcs, 18.0, 28.0, "D", rng);
    AddVariedSides(tree, 2, marginalArcs, 20.0, 28.0, "OM", rng);
    return tree;
  }
  for (int d = 0; d < diagonals; ++d) {
    const double at = 12.0 + 23.0 * d + Uniform(rng, -2.0, 2.0);
    const double angle = 50.0 + Uniform(rng, -8.0, 8.0);
    const double length = Uniform(rng, 18.0, 28.0);
    const int index = IndexAtArc(tree[1].branch, at);
    AddChild(tree, 1, index, angle, SideSpec(tree[1], index, length, rng), "D" + std::to_string(d + 1));
  }
  for (int m = 0; m < 2; ++m) {
    const double at = 22.0 + 20.0 * m + Uniform(rng, -3.0, 3.0);
    const double angle = -60.0 + Uniform(rng, -8.0, 8.0);
    const double length = Uniform(rng, 20.0, 28.0);
    const int index = IndexAtArc(tree[2].branch, at);
    AddChild(tree, 2, index, angle, SideSpec(tree[2], index, length, rng), "OM" + std::to_string(m + 1));
  }
  return tree;
}

// Right coronary tree: RCA trunk in the right AV groove with an acute marginal (AM) and the
// posterior descending artery (PDA). Ids: RCA 0, AM 1, PDA 2.
std::vector<GrownBranch> BuildRca(std::mt19937& rng, bool varied) {
  const double theta = 74.0 + Uniform(rng, -1.5, 1.5);
  const double phi = -135.0 + Uniform(rng, -5.0, 5.0);
  const Point ostium = EpicardiumAt(theta, phi);
  const double heading = -70.0 + Uniform(rng, -5.0, 5.0);
  const double length = 66.0 * Uniform(rng, 0.95, 1.05);
  GrowSpec rca = BasicSpec(length, 0.0, 0.0, rng);
  MainRadii(rca, rng);
  rca.steer = Groove(-1.0, ostium[2] - 5.0, ostium[2] - 8.0, length);
  rca.gain = 0.1;
  rca.maxTurn = 0.06;
  std::vector<GrownBranch> tree{*Grow(ostium, HeadingAt(ostium, heading), rca)};
  tree[0].branch.name = "RCA";

  if (varied) {
    AddVariedSides(tree, 0, {20.0 + Uniform(rng, -3.0, 3.0)}, 22.0, 32.0, "AM", rng);
    const SideDraw d = DrawSide(rng);
    GrowSpec pda = BasicSpec(Uniform(rng, 38.0, 48.0), 0.0, kMinRadius, rng);
    const int pdaIndex = IndexAtArc(tree[0].branch, 42.0 + Uniform(rng, -3.0, 3.0));
    pda.r0 = std::max(kMinRadius, d.fraction * tree[0].branch.radii[pdaIndex]);
    pda.steer = Toward({0.0, 0.0, -kOuter[2]});
    pda.gain = 0.05;
    pda.maxTurn = 0.03;
    AddChild(tree, 0, pdaIndex, std::abs(d.angle), pda, "PDA"); // toward the apex: on the apex side
    NarrowPast(tree[0], pdaIndex, d.narrowing);
    return tree;
  }
  const int amIndex = IndexAtArc(tree[0].branch, 20.0 + Uniform(rng, -3.0, 3.0));
  const double amAngle = 60.0 + Uniform(rng, -8.0, 8.0);
  const double amLength = Uniform(rng, 22.0, 32.0);
  AddChild(tree, 0, amIndex, amAngle, SideSpec(tree[0], amIndex, amLength, rng), "AM");

  const int pdaIndex = IndexAtArc(tree[0].branch, 42.0 + Uniform(rng, -3.0, 3.0));
  const double pdaAngle = 65.0 + Uniform(rng, -8.0, 8.0);
  const double pdaLength = Uniform(rng, 38.0, 48.0);
  GrowSpec pda = SideSpec(tree[0], pdaIndex, pdaLength, rng);
  pda.steer = Toward({0.0, 0.0, -kOuter[2]});
  pda.gain = 0.05;
  pda.maxTurn = 0.03;
  AddChild(tree, 0, pdaIndex, pdaAngle, pda, "PDA");
  return tree;
}

// ---------------------------------------------------------------- tube clearance
// A point to keep apart from (junction, tip) and the radius of its neighbourhood (mm).
struct Junction {
  Point x;
  double reach;
};

// Junctions of a tree with neighbourhood scale x (largest radius meeting there) + pad mm.
// With `merging`, the neighbourhood also covers the run over which an acute side branch's lumen
// is still merged with its parent's: (r_p + r_c + 1 mm) / sin(take-off angle).
std::vector<Junction> TreeJunctions(const std::vector<GrownBranch>& tree, double scale, double pad, bool merging = false) {
  std::vector<Junction> out;
  for (const GrownBranch& g : tree) {
    const ph::Branch& b = g.branch;
    if (b.parent < 0) continue;
    const ph::Branch& parent = tree[b.parent].branch;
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
bool TubesClear(const std::vector<const ph::Branch*>& tubes, const std::vector<Junction>& junctions, double gap) {
  std::vector<std::vector<unsigned long long>> masks;
  for (const ph::Branch* b : tubes) {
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
std::vector<const ph::Branch*> Tubes(const std::vector<GrownBranch>& tree) {
  std::vector<const ph::Branch*> out;
  for (const GrownBranch& g : tree) out.push_back(&g.branch);
  return out;
}

// True if no tube of one tree comes within `gap` mm of a tube of the other.
bool TreesApart(const std::vector<GrownBranch>& a, const std::vector<GrownBranch>& b, double gap) {
  for (const GrownBranch& x : a)
    for (const GrownBranch& y : b)
      for (std::size_t i = 0; i < x.branch.points.size(); ++i)
        for (std::size_t k = 0; k < y.branch.points.size(); ++k)
          if (Dist(x.branch.points[i], y.branch.points[k]) < x.branch.radii[i] + y.branch.radii[k] + gap) return false;
  return true;
}

// ---------------------------------------------------------------- optional loop vessel
// A thin vessel joining branch `branchA` at point `indexA` to `branchB` at `indexB`.
struct LoopVessel {
  int branchA, indexA, branchB, indexB;
  ph::Branch path;
};

// Joins D1 and D2 with a 0.5 mm vessel on the epicardium (makes the LCA genus 1); retries until clear.
LoopVessel BuildLoop(const std::vector<GrownBranch>& lca, std::mt19937& rng) {
  const int a = 3, b = 4; // D1, D2
  const std::vector<Junction> junctions = TreeJunctions(lca, 2.0, 2.0);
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
    std::vector<const ph::Branch*> tubes = Tubes(lca);
    tubes.push_back(&loop.path);
    if (TubesClear(tubes, withEnds, 0.6)) return loop;
  }
  throw std::runtime_error("could not place a clear loop vessel");
}

// ---------------------------------------------------------------- meshes in flat arrays
// Triangle mesh: xyz holds 3 coordinates per vertex (mm), tri 3 vertex indices per face.
struct Mesh {
  std::vector<double> xyz;
  std::vector<int> tri;
};

int VertexCount(const Mesh& m) { return static_cast<int>(m.xyz.size() / 3); }
int FaceCount(const Mesh& m) { return static_cast<int>(m.tri.size() / 3); }
Point VertexAt(const Mesh& m, int v) { return {m.xyz[3 * v], m.xyz[3 * v + 1], m.xyz[3 * v + 2]}; }

// Drops degenerate faces and unreferenced vertices, renumbering the rest in order.
Mesh Compact(const Mesh& m) {
  Mesh out;
  std::vector<int> newIndex(VertexCount(m), -1);
  for (std::size_t f = 0; f + 2 < m.tri.size(); f += 3) {
    const int a = m.tri[f], b = m.tri[f + 1], c = m.tri[f + 2];
    if (a == b || b == c || a == c) continue;
    for (int v : {a, b, c}) {
      if (newIndex[v] < 0) {
        newIndex[v] = VertexCount(out);
        for (int k = 0; k < 3; ++k) out.xyz.push_back(m.xyz[3 * v + k]);
      }
      out.tri.push_back(newIndex[v]);
    }
  }
  return out;
}

// Triangles of a vtkPolyData (other cells ignored), compacted.
Mesh FromPolyData(vtkPolyData* pd) {
  Mesh m;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
    double p[3];
    pd->GetPoint(i, p);
    m.xyz.insert(m.xyz.end(), p, p + 3);
  }
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    if (n == 3) m.tri.insert(m.tri.end(), {static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2])});
  return Compact(m);
}

// Triangle vtkPolyData for the STL writer.
vtkSmartPointer<vtkPolyData> ToPolyData(const Mesh& m) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int v = 0; v < VertexCount(m); ++v) points->InsertNextPoint(&m.xyz[3 * v]);
  vtkNew<vtkCellArray> polys;
  for (int f = 0; f < FaceCount(m); ++f) {
    const vtkIdType ids[3] = {m.tri[3 * f], m.tri[3 * f + 1], m.tri[3 * f + 2]};
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

// Enclosed volume (mm^3) by the divergence theorem; positive when faces are counter-clockwise from outside.
double SignedVolume(const Mesh& m) {
  double v = 0.0;
  for (int f = 0; f < FaceCount(m); ++f)
    v += Dot(VertexAt(m, m.tri[3 * f]), Cross(VertexAt(m, m.tri[3 * f + 1]), VertexAt(m, m.tri[3 * f + 2])));
  return v / 6.0;
}

// Area-weighted unit vertex normals (outward for a positively oriented mesh).
std::vector<Point> VertexNormals(const Mesh& m) {
  std::vector<Point> n(VertexCount(m), Point{0.0, 0.0, 0.0});
  for (int f = 0; f < FaceCount(m); ++f) {
    const int* t = &m.tri[3 * f];
    const Point a = VertexAt(m, t[0]);
    const Point w = Cross(Sub(VertexAt(m, t[1]), a), Sub(VertexAt(m, t[2]), a));
    for (int k = 0; k < 3; ++k) n[t[k]] = Add(n[t[k]], w);
  }
  for (Point& v : n) v = Normalized(v);
  return n;
}

// ---------------------------------------------------------------- implicit surfaces to meshes
// Regular grid: voxel (i, j, k) sits at origin + h * (i, j, k) mm.
struct GridGeometry {
  Point origin;
  double h; // voxel size (mm)
  std::array<int, 3> dims;
};

// Polynomial smooth minimum (width k mm): blends two distance fields into a filleted union.
float SmoothMin(float a, float b, float k) {
  const float h = std::max(k - std::fabs(a - b), 0.0f) / k;
  return std::min(a, b) - h * h * k * 0.25f;
}

// Distance (mm) from p to the cone-capsule from a (radius ra) to b (radius rb), negative inside.
double CapsuleDistance(const Point& p, const Point& a, const Point& b, double ra, double rb) {
  const Point ab = Sub(b, a);
  const double len2 = Dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(Dot(Sub(p, a), ab) / len2, 0.0, 1.0) : 0.0;
  return Dist(p, Add(a, Scale(ab, t))) - (ra + t * (rb - ra));
}

// Inclusive voxel index range covering [lo, hi] (mm), clamped to the grid.
struct VoxelBox {
  std::array<int, 3> lo, hi;
};

VoxelBox BoxAround(const Point& lo, const Point& hi, const GridGeometry& g) {
  VoxelBox b{};
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = std::max(0, static_cast<int>(std::floor((lo[k] - g.origin[k]) / g.h)));
    b.hi[k] = std::min(g.dims[k] - 1, static_cast<int>(std::ceil((hi[k] - g.origin[k]) / g.h)));
  }
  return b;
}

// Smooth-unions one tube (hard union of its capsules) into the field `g`, touching only its narrow band.
void RasteriseTube(const ph::Branch& tube, const GridGeometry& geo, float* g) {
  const double band = kBlendK + 3.0 * geo.h;
  Point lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (std::size_t i = 0; i < tube.points.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], tube.points[i][k] - tube.radii[i] - band);
      hi[k] = std::max(hi[k], tube.points[i][k] + tube.radii[i] + band);
    }
  const VoxelBox tb = BoxAround(lo, hi, geo);
  const int nx = tb.hi[0] - tb.lo[0] + 1, ny = tb.hi[1] - tb.lo[1] + 1, nz = tb.hi[2] - tb.lo[2] + 1;
  std::vector<float> local(static_cast<std::size_t>(nx) * ny * nz, static_cast<float>(kFar));
  for (std::size_t i = 0; i + 1 < tube.points.size(); ++i) {
    const Point &a = tube.points[i], &b = tube.points[i + 1];
    const double reach = std::max(tube.radii[i], tube.radii[i + 1]) + band;
    VoxelBox sb = BoxAround({std::min(a[0], b[0]) - reach, std::min(a[1], b[1]) - reach, std::min(a[2], b[2]) - reach},
                            {std::max(a[0], b[0]) + reach, std::max(a[1], b[1]) + reach, std::max(a[2], b[2]) + reach},
                            geo);
    for (int k = 0; k < 3; ++k) sb.lo[k] = std::max(sb.lo[k], tb.lo[k]), sb.hi[k] = std::min(sb.hi[k], tb.hi[k]);
    for (int z = sb.lo[2]; z <= sb.hi[2]; ++z)
      for (int y = sb.lo[1]; y <= sb.hi[1]; ++y)
        for (int x = sb.lo[0]; x <= sb.hi[0]; ++x) {
          const Point p{geo.origin[0] + x * geo.h, geo.origin[1] + y * geo.h, geo.origin[2] + z * geo.h};
          float& v = local[(static_cast<std::size_t>(z - tb.lo[2]) * ny + (y - tb.lo[1])) * nx + (x - tb.lo[0])];
          v = std::min(v, static_cast<float>(CapsuleDistance(p, a, b, tube.radii[i], tube.radii[i + 1])));
        }
  }
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const float v = local[(static_cast<std::size_t>(z) * ny + y) * nx + x];
        if (v >= kFar) continue;
        float& out = g[(static_cast<std::size_t>(z + tb.lo[2]) * geo.dims[1] + (y + tb.lo[1])) * geo.dims[0] + (x + tb.lo[0])];
        out = SmoothMin(out, v, static_cast<float>(kBlendK));
      }
}

// Image of the given geometry with a float scalar array initialised to kFar.
vtkSmartPointer<vtkImageData> MakeImage(const GridGeometry& geo, float** values) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(geo.dims.data());
  image->SetOrigin(geo.origin.data());
  image->SetSpacing(geo.h, geo.h, geo.h);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfValues(static_cast<vtkIdType>(geo.dims[0]) * geo.dims[1] * geo.dims[2]);
  scalars->Fill(kFar);
  image->GetPointData()->SetScalars(scalars);
  *values = scalars->GetPointer(0);
  return image;
}

// Narrow-band distance field of the smooth union of the tubes on a grid of their bounds + 3 mm;
// voxel 0.15 mm unless that exceeds 60 M voxels (memory < 1 GB).
vtkSmartPointer<vtkImageData> TubeField(const std::vector<const ph::Branch*>& tubes, double* voxel) {
  Point lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const ph::Branch* b : tubes)
    for (std::size_t i = 0; i < b->points.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], b->points[i][k] - b->radii[i] - 3.0);
        hi[k] = std::max(hi[k], b->points[i][k] + b->radii[i] + 3.0);
      }
  const Point ext = Sub(hi, lo);
  GridGeometry geo{lo, std::max(0.15, std::cbrt(ext[0] * ext[1] * ext[2] / 6.0e7)), {}};
  for (int k = 0; k < 3; ++k) geo.dims[k] = static_cast<int>(std::ceil(ext[k] / geo.h)) + 1;
  float* g = nullptr;
  vtkSmartPointer<vtkImageData> image = MakeImage(geo, &g);
  for (const ph::Branch* b : tubes) RasteriseTube(*b, geo, g);
  *voxel = geo.h;
  return image;
}

// Signed distance field (mm) of the LV: epicardium minus endocardium, cut at the base plane (0.4 mm voxels).
vtkSmartPointer<vtkImageData> LvField() {
  const double h = 0.4;
  const Point lo{-kOuter[0] - 2.0, -kOuter[1] - 2.0, -kOuter[2] - 2.0};
  GridGeometry geo{lo, h, {}};
  const Point hi{kOuter[0] + 2.0, kOuter[1] + 2.0, kBaseZ + 2.0};
  for (int k = 0; k < 3; ++k) geo.dims[k] = static_cast<int>(std::ceil((hi[k] - lo[k]) / h)) + 1;
  float* g = nullptr;
  vtkSmartPointer<vtkImageData> image = MakeImage(geo, &g);
  std::size_t i = 0;
  for (int z = 0; z < geo.dims[2]; ++z)
    for (int y = 0; y < geo.dims[1]; ++y)
      for (int x = 0; x < geo.dims[0]; ++x, ++i) {
        const Point p{lo[0] + x * h, lo[1] + y * h, lo[2] + z * h};
        g[i] = static_cast<float>(std::max({EllipsoidDistance(p, kOuter), -EllipsoidDistance(p, kInner), p[2] - kBaseZ}));
      }
  return image;
}

// Zero level set of the field as a closed, positively oriented triangle mesh of about `targetFaces`
// faces: marching cubes, largest component, light windowed-sinc smoothing, quadric decimation.
Mesh IsoSurface(vtkImageData* field, int targetFaces) {
  vtkNew<vtkFlyingEdges3D> mc;
  mc->SetInputData(field);
  mc->SetValue(0, 0.0);
  mc->ComputeNormalsOff();
  mc->ComputeGradientsOff();
  mc->ComputeScalarsOff();
  vtkNew<vtkPolyDataConnectivityFilter> largest;
  largest->SetInputConnection(mc->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(largest->GetOutputPort());
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(clean->GetOutputPort());
  smooth->SetNumberOfIterations(10);
  smooth->SetPassBand(0.1);
  smooth->NormalizeCoordinatesOn();
  smooth->BoundarySmoothingOff();
  smooth->FeatureEdgeSmoothingOff();
  smooth->NonManifoldSmoothingOff();
  smooth->Update();
  const double faces = static_cast<double>(smooth->GetOutput()->GetNumberOfPolys());
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputConnection(smooth->GetOutputPort());
  decimate->SetTargetReduction(std::clamp(1.0 - targetFaces / faces, 0.0, 0.99));
  decimate->VolumePreservationOn();
  vtkNew<vtkCleanPolyData> cleanAgain;
  cleanAgain->SetInputConnection(decimate->GetOutputPort());
  cleanAgain->Update();
  Mesh m = FromPolyData(cleanAgain->GetOutput());
  if (SignedVolume(m) < 0.0)
    for (std::size_t f = 0; f < m.tri.size(); f += 3) std::swap(m.tri[f + 1], m.tri[f + 2]);
  return m;
}

// Moves every vertex along its normal by uniform noise in [-sigma, sigma] mm.
void AddNoise(Mesh& m, double sigma, std::mt19937& rng) {
  const std::vector<Point> n = VertexNormals(m);
  for (int v = 0; v < VertexCount(m); ++v) {
    const double d = Uniform(rng, -sigma, sigma);
    for (int k = 0; k < 3; ++k) m.xyz[3 * v + k] += d * n[v][k];
  }
}

// ---------------------------------------------------------------- topology and geometry checks
// Union-find root with path halving.
int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Combinatorial summary of a triangle mesh (counts of elements and defects).
struct Topology {
  int vertices = 0, edges = 0, faces = 0;
  int boundaryEdges = 0, nonManifoldEdges = 0, misorientedEdges = 0, nonManifoldVertices = 0;
  int boundaryLoops = 0, components = 0;
  int Euler() const { return vertices - edges + faces; }
};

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

// Full topology report of a mesh.
Topology Analyse(const Mesh& m) {
  Topology t;
  t.vertices = VertexCount(m);
  t.faces = FaceCount(m);
  CountEdges(m, t);
  t.nonManifoldVertices = CountPinchedVertices(m);
  return t;
}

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

// Largest |distance to the mesh - true radius| (mm) over the centerline points that are not within
// (largest radius + 1 mm) of a junction, where the fillet legitimately widens the surface.
double WorstRadiusError(const Mesh& m, const std::vector<GrownBranch>& tree) {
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
  for (const GrownBranch& g : tree)
    for (std::size_t i = 0; i < g.branch.points.size(); i += 2) {
      const Point& p = g.branch.points[i];
      if (NearJunctions(p, junctions)) continue;
      double best = std::numeric_limits<double>::infinity();
      for (int f = 0; f < nf; ++f) {
        if (Dist(p, centroid[f]) - reach[f] >= best) continue;
        best = std::min(best, Dist(p, ClosestOnTriangle(p, VertexAt(m, m.tri[3 * f]), VertexAt(m, m.tri[3 * f + 1]),
                                                        VertexAt(m, m.tri[3 * f + 2]))));
      }
      worst = std::max(worst, std::fabs(best - g.branch.radii[i]));
    }
  return worst;
}

// Smallest signed distance (mm) of any vertex to the epicardium ellipsoid (> 0: all outside).
double MinEpicardiumClearance(const Mesh& m) {
  double best = std::numeric_limits<double>::infinity();
  for (int v = 0; v < VertexCount(m); ++v) best = std::min(best, EllipsoidDistance(VertexAt(m, v), kOuter));
  return best;
}

// ---------------------------------------------------------------- holes
struct Hole {
  Point centre;
  double radius;
};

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

// Cuts `count` holes (~1.2-1.8 mm across) on vessel walls of radius >= 1 mm, >= 3 mm from tips and
// junction regions and >= 6 mm apart; each must leave one more clean boundary loop.
std::vector<Hole> CutHoles(Mesh& m, const std::vector<GrownBranch>& tree, int count, std::mt19937& rng) {
  std::vector<Hole> holes;
  std::vector<Junction> avoid = TreeJunctions(tree, 1.0, 4.0);
  for (const GrownBranch& g : tree) {
    avoid.push_back({g.branch.points.back(), g.branch.radii.back() + 3.0});
    if (g.branch.parent < 0) avoid.push_back({g.branch.points.front(), g.branch.radii.front() + 3.0});
  }
  for (int attempt = 0; attempt < 1000 && static_cast<int>(holes.size()) < count; ++attempt) {
    const ph::Branch& b = tree[static_cast<std::size_t>(Uniform(rng, 0.0, tree.size() - 1e-9))].branch;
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

// ---------------------------------------------------------------- output
using OJson = nlohmann::ordered_json;

OJson PointJson(const Point& p) { return OJson::array({p[0], p[1], p[2]}); }

// [[x, y, z], ...] of a branch's centerline.
OJson PolylineJson(const ph::Branch& b) {
  OJson points = OJson::array();
  for (const Point& p : b.points) points.push_back(PointJson(p));
  return points;
}

// Everything generated for one artery: tree, optional loop and holes, mesh, voxel size used (mm).
struct ArteryOutput {
  std::string name, file;
  std::vector<GrownBranch> tree;
  std::vector<LoopVessel> loops;
  std::vector<Hole> holes;
  Mesh mesh;
  double voxel;
};

// root_click: the tip of the ostium cap, i.e. the ostium moved back by its radius along the vessel.
Point RootClick(const ph::Branch& root) {
  const Point back = Scale(TangentAt(root, 0), -root.radii[0]);
  const Point p = Add(root.points[0], back);
  return {Round4(p[0]), Round4(p[1]), Round4(p[2])};
}

// One artery entry of the truth.json schema.
OJson ArteryJson(const ArteryOutput& a) {
  OJson branches = OJson::array();
  for (const GrownBranch& g : a.tree)
    branches.push_back({{"id", g.branch.id}, {"name", g.branch.name}, {"parent", g.branch.parent},
                        {"parent_point_index", g.branch.parentPointIndex}, {"points", PolylineJson(g.branch)},
                        {"radii", g.branch.radii}});
  OJson loops = OJson::array();
  for (const LoopVessel& l : a.loops)
    loops.push_back({{"branches", {l.branchA, l.branchB}}, {"point_indices", {l.indexA, l.indexB}},
                     {"points", PolylineJson(l.path)}, {"radii", l.path.radii}});
  OJson holes = OJson::array();
  for (const Hole& h : a.holes) holes.push_back({{"center", PointJson(h.centre)}, {"radius", h.radius}});
  const ph::Branch& root = a.tree[0].branch;
  return {{"name", a.name}, {"file", a.file}, {"ostium", PointJson(root.points[0])},
          {"root_click", PointJson(RootClick(root))}, {"branches", branches}, {"loops", loops}, {"holes", holes}};
}

// Writes truth.json (key order as in the documented schema).
void WriteTruth(const std::string& path, unsigned seed, const std::vector<ArteryOutput>& arteries, double noise) {
  OJson list = OJson::array();
  for (const ArteryOutput& a : arteries) list.push_back(ArteryJson(a));
  const OJson truth = {{"generator", "medialabc-phantom"}, {"seed", seed}, {"units", "mm"}, {"frame", "LPS"},
                       {"arteries", list},
                       {"lv", {{"file", "lv.stl"}, {"outer_semi_axes", kOuter}, {"inner_semi_axes", kInner},
                               {"base_z", kBaseZ}, {"wall_mm", kWallMm}}},
                       {"noise_mm", noise}};
  std::ofstream out(path);
  out << truth.dump(1) << '\n';
  if (!out) throw std::runtime_error(path + ": cannot write");
}

// Binary STL in mm.
void WriteStl(const Mesh& m, const std::string& path) {
  vtkNew<vtkSTLWriter> writer;
  writer->SetInputData(ToPolyData(m));
  writer->SetFileName(path.c_str());
  writer->SetFileTypeToBinary();
  if (!writer->Write()) throw std::runtime_error(path + ": cannot write");
}

// Reads an STL back with coincident points merged (as any consumer sees it).
Mesh ReadStl(const std::string& path) {
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return FromPolyData(reader->GetOutput());
}

// ---------------------------------------------------------------- command line
struct Options {
  std::string out;
  unsigned seed = 1;
  int arteryFaces = 12000, lvFaces = 70000, holes = 0;
  bool loop = false, verify = false;
  bool varied = false; // --anatomy varied
  double noise = 0.0;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* kUsage =
    "usage: medialabc-phantom --out DIR [--seed N] [--artery-faces N] [--lv-faces N] [--loop]\n"
    "                         [--holes N] [--noise SIGMA_MM] [--anatomy classic|varied] [--verify] [--help]\n"
    "Writes DIR/lca.stl, DIR/rca.stl, DIR/lv.stl and DIR/truth.json (mm, LPS); same seed, same bytes.\n"
    "  --seed N          random seed (default 1)\n"
    "  --artery-faces N  faces per artery mesh, 2000..200000 (default 12000)\n"
    "  --lv-faces N      faces of the LV mesh, 2000..1000000 (default 70000)\n"
    "  --loop            join two LCA diagonals by a thin vessel (LCA genus 1)\n"
    "  --holes N         cut N holes (~1-2 mm) into the LCA surface, 0..8\n"
    "  --noise SIGMA     displace artery vertices along their normals by U[-SIGMA, SIGMA] mm, 0..0.1\n"
    "  --anatomy A       classic (default): side branches leave at 42-68 degrees; varied: at 15-70 degrees\n"
    "                    on either side, some in pairs 2.5-5 mm apart, radii by Murray's law +-20 %\n"
    "  --verify          re-read the outputs and check topology/geometry; exit 1 on failure\n";

// Short text of a number for error messages.
std::string Format(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

// Parses a number occupying the whole argument within [lo, hi].
double ParseNumber(const std::string& opt, const std::string& text, double lo, double hi, bool integer) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(v >= lo && v <= hi) || (integer && v != std::floor(v)))
    throw UsageError(opt + " expects " + (integer ? "an integer" : "a number") + " in [" + Format(lo) + ", " +
                     Format(hi) + "], got '" + text + "'");
  return v;
}

// Parses argv; returns nothing when --help was printed.
std::optional<Options> ParseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return std::nullopt;
    }
    if (a == "--out") o.out = value();
    else if (a == "--seed") o.seed = static_cast<unsigned>(ParseNumber(a, value(), 0, 4294967295.0, true));
    else if (a == "--artery-faces") o.arteryFaces = static_cast<int>(ParseNumber(a, value(), 2000, 200000, true));
    else if (a == "--lv-faces") o.lvFaces = static_cast<int>(ParseNumber(a, value(), 2000, 1000000, true));
    else if (a == "--holes") o.holes = static_cast<int>(ParseNumber(a, value(), 0, 8, true));
    else if (a == "--noise") o.noise = ParseNumber(a, value(), 0.0, 0.1, false);
    else if (a == "--loop") o.loop = true;
    else if (a == "--anatomy") {
      const std::string v = value();
      if (v != "classic" && v != "varied") throw UsageError("--anatomy must be classic or varied, got '" + v + "'");
      o.varied = v == "varied";
    }
    else if (a == "--verify") o.verify = true;
    else throw UsageError("unknown option '" + a + "'");
  }
  if (o.out.empty()) throw UsageError("--out DIR is required");
  return o;
}

// ---------------------------------------------------------------- driver
// Wall-clock seconds elapsed since `since`.
double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Both trees, resampled until they are clear of themselves and of each other.
std::pair<std::vector<GrownBranch>, std::vector<GrownBranch>> BuildTrees(unsigned seed, bool varied, int* attempts) {
  std::mt19937 rng = Stream(seed, 0);
  for (*attempts = 1; *attempts <= 200; ++*attempts) {
    std::vector<GrownBranch> lca = BuildLca(rng, varied), rca = BuildRca(rng, varied);
    if (TubesClear(Tubes(lca), TreeJunctions(lca, 2.0, 2.0, varied), 0.6) &&
        TubesClear(Tubes(rca), TreeJunctions(rca, 2.0, 2.0, varied), 0.6) &&
        TreesApart(lca, rca, 1.0))
      return {lca, rca};
  }
  throw std::runtime_error("no clear coronary trees after 200 attempts");
}

// Rasterises the artery's branches (and loop) and extracts its surface mesh.
void MeshArtery(ArteryOutput& a, int faces) {
  std::vector<const ph::Branch*> tubes = Tubes(a.tree);
  for (const LoopVessel& l : a.loops) tubes.push_back(&l.path);
  a.mesh = IsoSurface(TubeField(tubes, &a.voxel), faces);
}

// Checks one re-read mesh; prints a line and returns whether it is as intended.
bool VerifyMesh(const std::string& label, const Mesh& m, int genus, int holes, const std::vector<GrownBranch>* tree,
                double noise) {
  const Topology t = Analyse(m);
  const int expectedEuler = 2 - 2 * genus - holes;
  const int intersections = CountSelfIntersections(m);
  const double volume = SignedVolume(m);
  bool ok = t.components == 1 && t.nonManifoldEdges == 0 && t.nonManifoldVertices == 0 && t.misorientedEdges == 0 &&
            t.boundaryLoops == holes && t.Euler() == expectedEuler &&
            intersections == 0 && volume > 0.0;
  std::printf("verify %s: V-E+F=%d (expected %d), components %d, boundary edges %d in %d loops, non-manifold edges %d, "
              "pinched vertices %d, misoriented edges %d, self-intersections %d, volume %.1f mm^3",
              label.c_str(), t.Euler(), expectedEuler, t.components, t.boundaryEdges, t.boundaryLoops,
              t.nonManifoldEdges, t.nonManifoldVertices, t.misorientedEdges, intersections, volume);
  if (tree) {
    const double clearance = MinEpicardiumClearance(m);
    ok = ok && clearance > 0.0;
    std::printf(", min clearance to epicardium %.3f mm", clearance);
    if (holes == 0) {
      const double radiusError = WorstRadiusError(m, *tree);
      ok = ok && radiusError <= 0.15 + noise;
      std::printf(", max |dist-radius| %.3f mm", radiusError);
    }
  }
  std::printf(": %s\n", ok ? "OK" : "FAILED");
  return ok;
}

// Re-reads truth.json and scores each true centerline against itself (must be perfect).
bool VerifyTruth(const std::string& path, const std::vector<ArteryOutput>& arteries) {
  const ph::Truth truth = ph::LoadTruth(path);
  bool ok = truth.arteries.size() == arteries.size();
  for (std::size_t i = 0; ok && i < arteries.size(); ++i) {
    std::vector<std::vector<Point>> lines;
    for (const ph::Branch& b : truth.arteries[i].branches) lines.push_back(b.points);
    const ph::CenterlineScore s = ph::ScoreCenterline(truth.arteries[i], lines);
    const bool good = s.meanOverRadius < 1e-9 && s.branchesFound == s.branchesTotal && s.samples > 0;
    std::printf("verify truth %s: %zu samples, %d/%d branches found, %d end points, self mean d/r %.2g: %s\n",
                truth.arteries[i].name.c_str(), s.samples, s.branchesFound, s.branchesTotal, s.trueEndPoints,
                s.meanOverRadius, good ? "OK" : "FAILED");
    ok = ok && good;
  }
  return ok;
}

// One summary line: branch count, radius range, voxel size, mesh size.
void PrintRadii(const ArteryOutput& a) {
  double lo = 1e9, hi = 0.0;
  for (const GrownBranch& g : a.tree)
    for (double r : g.branch.radii) lo = std::min(lo, r), hi = std::max(hi, r);
  std::printf("%s: %zu branches, radius %.3f..%.3f mm, voxel %.3f mm, %d vertices, %d faces\n", a.name.c_str(),
              a.tree.size(), lo, hi, a.voxel, VertexCount(a.mesh), FaceCount(a.mesh));
}

// Generates (and with --verify checks) the phantom; returns the exit status.
int Run(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  namespace fs = std::filesystem;
  fs::create_directories(o.out);
  int attempts = 0;
  auto [lcaTree, rcaTree] = BuildTrees(o.seed, o.varied, &attempts);
  std::vector<ArteryOutput> arteries{{"LCA", "lca.stl", lcaTree, {}, {}, {}, 0.0}, {"RCA", "rca.stl", rcaTree, {}, {}, {}, 0.0}};
  if (o.loop) {
    std::mt19937 rng = Stream(o.seed, 1);
    arteries[0].loops.push_back(BuildLoop(arteries[0].tree, rng));
  }
  std::printf("medialabc-phantom: seed %u, trees accepted after %d attempt(s)\n", o.seed, attempts);
  std::mt19937 noiseRng = Stream(o.seed, 2);
  for (ArteryOutput& a : arteries) {
    const auto t = std::chrono::steady_clock::now();
    MeshArtery(a, o.arteryFaces);
    if (o.noise > 0.0) AddNoise(a.mesh, o.noise, noiseRng);
    PrintRadii(a);
    std::printf("%s: meshed in %.2f s\n", a.name.c_str(), Seconds(t));
  }
  if (o.holes > 0) {
    std::mt19937 rng = Stream(o.seed, 3);
    arteries[0].holes = CutHoles(arteries[0].mesh, arteries[0].tree, o.holes, rng);
  }
  const auto tLv = std::chrono::steady_clock::now();
  const Mesh lv = IsoSurface(LvField(), o.lvFaces);
  std::printf("LV: %d vertices, %d faces, meshed in %.2f s\n", VertexCount(lv), FaceCount(lv), Seconds(tLv));
  for (const ArteryOutput& a : arteries) WriteStl(a.mesh, (fs::path(o.out) / a.file).string());
  WriteStl(lv, (fs::path(o.out) / "lv.stl").string());
  WriteTruth((fs::path(o.out) / "truth.json").string(), o.seed, arteries, o.noise);
  std::printf("generated %s in %.2f s\n", o.out.c_str(), Seconds(t0));
  if (!o.verify) return 0;
  bool ok = true;
  for (const ArteryOutput& a : arteries)
    ok = VerifyMesh(a.name, ReadStl((fs::path(o.out) / a.file).string()), static_cast<int>(a.loops.size()),
                    static_cast<int>(a.holes.size()), &a.tree, o.noise) && ok;
  ok = VerifyMesh("LV", ReadStl((fs::path(o.out) / "lv.stl").string()), 0, 0, nullptr, 0.0) && ok;
  ok = VerifyTruth((fs::path(o.out) / "truth.json").string(), arteries) && ok;
  std::printf("verify: %s (%.2f s total)\n", ok ? "all checks passed" : "FAILED", Seconds(t0));
  return ok ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
  std::optional<Options> options;
  try {
    options = ParseOptions(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "medialabc-phantom: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  if (!options) return 0;
  try {
    return Run(*options);
  } catch (const std::exception& e) {
    std::cerr << "medialabc-phantom: error: " << e.what() << '\n';
    return 1;
  }
}
