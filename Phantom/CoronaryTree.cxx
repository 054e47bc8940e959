// SPDX-License-Identifier: AGPL-3.0-or-later
#include "CoronaryTree.h"

#include "TubeClearance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace medialabc::phantom {

namespace {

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

} // namespace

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
Point TangentAt(const Branch& b, int index) {
  const int last = static_cast<int>(b.points.size()) - 1;
  return Normalized(Sub(b.points[std::min(index + 1, last)], b.points[std::max(index - 1, 0)]));
}

namespace {

// Index of the centerline point about `mm` of arc length from the start, away from both ends.
int IndexAtArc(const Branch& b, double mm) {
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
  Branch& b = parent.branch;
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

} // namespace

std::vector<Branch> Branches(const std::vector<GrownBranch>& tree) {
  std::vector<Branch> out;
  for (const GrownBranch& g : tree) out.push_back(g.branch);
  return out;
}

std::pair<std::vector<GrownBranch>, std::vector<GrownBranch>> BuildTrees(unsigned seed, bool varied, int* attempts) {
  std::mt19937 rng = Stream(seed, 0);
  for (*attempts = 1; *attempts <= 200; ++*attempts) {
    std::vector<GrownBranch> lca = BuildLca(rng, varied), rca = BuildRca(rng, varied);
    const std::vector<Branch> lcaBranches = Branches(lca), rcaBranches = Branches(rca);
    if (TubesClear(Tubes(lcaBranches), TreeJunctions(lcaBranches, 2.0, 2.0, varied), 0.6) &&
        TubesClear(Tubes(rcaBranches), TreeJunctions(rcaBranches, 2.0, 2.0, varied), 0.6) &&
        TreesApart(lcaBranches, rcaBranches, 1.0))
      return {lca, rca};
  }
  throw std::runtime_error("no clear coronary trees after 200 attempts");
}

} // namespace medialabc::phantom
