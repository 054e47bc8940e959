// SPDX-License-Identifier: AGPL-3.0-or-later
#include "AhaSegments.h"

#include "Tetrahedralization.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace medialabc {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLandmarkToleranceMm = 10.0; // how far beyond the LV's convex hull a landmark may lie
constexpr double kMinVarianceRatio = 1.1;     // largest over second-largest variance of the hull solid
constexpr double kMinSkewness = 0.05;         // |third central moment| / sigma^3 along the axis
constexpr double kWindowLow = 0.3, kWindowHigh = 0.8; // the LAD's groove, as fractions apex -> base

Vec3 Unit(const Vec3& v) { return (1.0 / Norm(v)) * v; }

std::string Format(const Vec3& p)
{
  std::ostringstream s;
  s.precision(4);
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

/// The convex hull of the LV's points as a solid: its faces (outward), volume, centroid, covariance and
/// third central moment along a direction (computed later from the faces).
struct Hull
{
  std::vector<std::array<Vec3, 3>> faces;
  std::vector<Vec3> vertices;
  Vec3 reference{}; // inside: the fan's apex
  double volume = 0.0;
  Vec3 centroid{};
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();

  /// How far p lies outside (positive) or inside (negative) the hull: the largest signed plane distance.
  double Outside(const Vec3& p) const
  {
    double worst = -std::numeric_limits<double>::infinity();
    for (const auto& f : faces)
    {
      const Vec3 n = Cross(f[1] - f[0], f[2] - f[0]);
      const double length = Norm(n);
      if (length > 0)
        worst = std::max(worst, Dot(n, p - f[0]) / length);
    }
    return worst;
  }

  /// Integral over the solid of ((x - centroid) . e)^3, divided by the volume.
  double ThirdMoment(const Vec3& e) const
  {
    double sum = 0.0;
    for (const auto& f : faces)
    {
      const double v = Dot(f[0] - reference, Cross(f[1] - reference, f[2] - reference)) / 6.0;
      // Over a tet, the integral of a linear function's cube is V/20 times the complete homogeneous
      // symmetric polynomial h3 of its vertex values.
      const double x[4] = {Dot(reference - centroid, e), Dot(f[0] - centroid, e), Dot(f[1] - centroid, e),
                           Dot(f[2] - centroid, e)};
      double p1 = 0, p2 = 0, p3 = 0;
      for (double xi : x)
        p1 += xi, p2 += xi * xi, p3 += xi * xi * xi;
      sum += v / 20.0 * (p1 * p1 * p1 + 3 * p1 * p2 + 2 * p3) / 6.0;
    }
    return sum / volume;
  }
};

Hull ConvexHull(const TetMesh& lv)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<char> used(lv.points.size(), 0);
  for (const auto& t : lv.tets)
    for (int v : t)
      used[v] = 1;
  std::vector<K::Point_3> points;
  for (std::size_t i = 0; i < lv.points.size(); ++i)
    if (used[i])
      points.emplace_back(lv.points[i][0], lv.points[i][1], lv.points[i][2]);
  Hull hull;
  if (points.size() < 4)
    throw Error("the LV has no tetrahedra to find its long axis in");
  CGAL::Surface_mesh<K::Point_3> mesh;
  CGAL::convex_hull_3(points.begin(), points.end(), mesh);
  auto vec = [](const K::Point_3& p) { return Vec3{p.x(), p.y(), p.z()}; };
  for (auto v : mesh.vertices())
    hull.vertices.push_back(vec(mesh.point(v)));
  for (auto f : mesh.faces())
  {
    std::vector<Vec3> corners;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      corners.push_back(vec(mesh.point(v)));
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) // a coplanar input gives one polygon
      hull.faces.push_back({corners[0], corners[k], corners[k + 1]});
  }
  for (const Vec3& v : hull.vertices)
    hull.reference = hull.reference + (1.0 / double(hull.vertices.size())) * v;
  // Moments of the solid: a fan of tets from the reference point over the faces.
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& f : hull.faces)
  {
    const Vec3& o = hull.reference;
    const double v = Dot(f[0] - o, Cross(f[1] - o, f[2] - o)) / 6.0;
    Eigen::Vector3d corner[4] = {{o[0], o[1], o[2]}, {f[0][0], f[0][1], f[0][2]}, {f[1][0], f[1][1], f[1][2]},
                                 {f[2][0], f[2][1], f[2][2]}};
    const Eigen::Vector3d sum = corner[0] + corner[1] + corner[2] + corner[3];
    Eigen::Matrix3d outer = sum * sum.transpose();
    for (const auto& c : corner)
      outer += c * c.transpose();
    hull.volume += v;
    first += v / 4.0 * sum;
    second += v / 20.0 * outer;
  }
  if (hull.volume < 0) // CGAL orients the hull outward; keep the moments right if it did not
  {
    for (auto& f : hull.faces)
      std::swap(f[1], f[2]);
    hull.volume = -hull.volume, first = -first, second = -second;
  }
  double extent = 0.0;
  for (const Vec3& v : hull.vertices)
    extent = std::max(extent, Distance(v, hull.reference));
  if (!(hull.volume > 1e-6 * extent * extent * extent))
    throw Error("the LV is too flat to have a long axis (its points lie in one plane)");
  const Eigen::Vector3d c = first / hull.volume;
  hull.centroid = {c[0], c[1], c[2]};
  hull.covariance = second / hull.volume - c * c.transpose();
  return hull;
}

/// The hull's long axis, pointing from the apex to the base.
Vec3 MeshAxis(const Hull& hull)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(hull.covariance);
  const Eigen::Vector3d values = solver.eigenvalues(); // ascending
  if (!(values[2] >= kMinVarianceRatio * values[1]))
  {
    std::ostringstream msg;
    msg.precision(3);
    msg << "the LV is too flat to have a long axis (its two largest extents differ by "
        << 100.0 * (std::sqrt(std::max(values[2], 0.0) / std::max(values[1], 1e-300)) - 1.0)
        << " %, under 5 %): give the apex and the base";
    throw Error(msg.str());
  }
  const Eigen::Vector3d e = solver.eigenvectors().col(2);
  const Vec3 axis{e[0], e[1], e[2]};
  const double skewness = hull.ThirdMoment(axis) / std::pow(values[2], 1.5);
  if (std::abs(skewness) < kMinSkewness)
    throw Error("the LV's two ends along its long axis are alike, so the apex cannot be told from the base: "
                "give the apex");
  return skewness > 0 ? -1.0 * axis : axis; // the longer tail is the tapering apex
}

/// The LV along the line apex + s axis: intervals [s0, s1] of myocardium, merged, in order.
std::vector<std::pair<double, double>> MyocardiumAlong(const TetMesh& lv, const Vec3& apex, const Vec3& axis)
{
  std::vector<std::pair<double, double>> pieces;
  for (const auto& t : lv.tets)
  {
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4 && lo < hi; ++k)
    {
      const Vec3& a = lv.points[t[(k + 1) % 4]];
      Vec3 n = Cross(lv.points[t[(k + 2) % 4]] - a, lv.points[t[(k + 3) % 4]] - a);
      if (Dot(n, lv.points[t[k]] - a) > 0) // outward: away from the opposite vertex
        n = -1.0 * n;
      const double d0 = Dot(n, apex - a), d1 = Dot(n, axis);
      if (d1 == 0.0)
      {
        if (d0 > 0)
          hi = lo; // parallel and outside
      }
      else if (d1 > 0)
        hi = std::min(hi, -d0 / d1);
      else
        lo = std::max(lo, -d0 / d1);
    }
    if (lo < hi)
      pieces.emplace_back(lo, hi);
  }
  std::sort(pieces.begin(), pieces.end());
  std::vector<std::pair<double, double>> merged;
  constexpr double kGapMm = 0.25; // slivers and rounding between neighbouring tets
  for (const auto& p : pieces)
    if (!merged.empty() && p.first <= merged.back().second + kGapMm)
      merged.back().second = std::max(merged.back().second, p.second);
    else
      merged.push_back(p);
  return merged;
}

void RequireInside(const Hull& hull, const std::optional<Vec3>& p, const char* name)
{
  if (!p)
    return;
  const double outside = hull.Outside(*p);
  if (outside > kLandmarkToleranceMm)
  {
    std::ostringstream msg;
    msg.precision(3);
    msg << "the " << name << " landmark " << Format(*p) << " lies " << outside
        << " mm outside the LV (more than 10 mm beyond its convex hull)";
    throw Error(msg.str());
  }
}

/// The LAD as FindAhaFrame's comment defines it, and the direction of its groove.
Vec3 LadDirection(const AxisForest& forest, AhaFrame& frame)
{
  const int n = forest.NodeCount();
  int lowest = -1;
  double lowestLevel = std::numeric_limits<double>::infinity();
  for (int g = 0; g < n; ++g)
  {
    const double s = Dot(forest.position[g] - frame.apex, frame.axis);
    if (s < lowestLevel)
      lowestLevel = s, lowest = g;
  }
  if (lowest < 0)
    throw Error("no artery to find the LAD by, which sets the anterior RV insertion: give the RV insertion");
  if (lowestLevel > 0.5 * frame.baseMm)
    throw Error("no artery reaches the apical half of the LV (the LAD, which sets the anterior RV insertion): "
                "give the RV insertion");
  std::vector<int> path;
  for (int g = lowest; g >= 0 && int(path.size()) <= n; g = forest.parent[g])
    path.push_back(g);
  std::reverse(path.begin(), path.end());
  Vec3 sum{0, 0, 0};
  for (std::size_t k = 1; k < path.size(); ++k)
  {
    const Vec3& p = forest.position[path[k]];
    const double s = Dot(p - frame.apex, frame.axis);
    if (s < kWindowLow * frame.baseMm || s > kWindowHigh * frame.baseMm)
      continue;
    const Vec3 radial = (p - frame.apex) - s * frame.axis;
    if (Norm(radial) > 1e-9)
      sum = sum + Distance(p, forest.position[path[k - 1]]) * Unit(radial);
  }
  if (!(Norm(sum) > 1e-9))
    throw Error("the LAD found has no course between 30 % and 80 % of the LV's length: give the RV insertion");
  frame.ladPath = path;
  return Unit(sum);
}

} // namespace

AhaFrame FindAhaFrame(const TetMesh& lv, const AxisForest& forest, const AhaLandmarks& landmarks)
{
  const Hull hull = ConvexHull(lv);
  RequireInside(hull, landmarks.apex, "apex");
  RequireInside(hull, landmarks.base, "base");
  RequireInside(hull, landmarks.rvInsertion, "RV insertion");

  AhaFrame frame;
  auto meshApex = [&](const Vec3& origin, const Vec3& axis) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec3& v : hull.vertices)
      lowest = std::min(lowest, Dot(v - origin, axis));
    return origin + lowest * axis;
  };
  auto twoPoints = [](const Vec3& from, const Vec3& to, const char* what) {
    if (!(Distance(from, to) >= 1.0))
      throw Error(std::string(what) + " " + Format(from) + " and " + Format(to) +
                  " are the same point: the long axis needs them at least 1 mm apart");
    return Unit(to - from);
  };
  if (landmarks.apex && landmarks.base)
  {
    frame.axis = twoPoints(*landmarks.apex, *landmarks.base, "the apex and the base");
    frame.apex = *landmarks.apex;
    frame.axisFrom = "landmarks";
  }
  else if (landmarks.apex)
  {
    frame.axis = twoPoints(*landmarks.apex, hull.centroid, "the apex and the LV's centroid");
    frame.apex = *landmarks.apex;
    frame.axisFrom = "apex landmark";
  }
  else if (landmarks.base)
  {
    const Vec3 apex = meshApex(hull.centroid, MeshAxis(hull));
    frame.axis = twoPoints(apex, *landmarks.base, "the apex and the base");
    frame.apex = meshApex(*landmarks.base, frame.axis);
    frame.axisFrom = "base landmark";
  }
  else
  {
    frame.axis = MeshAxis(hull);
    frame.apex = meshApex(hull.centroid, frame.axis);
    frame.axisFrom = "mesh";
  }

  double top = -std::numeric_limits<double>::infinity();
  for (const Vec3& v : hull.vertices)
    top = std::max(top, Dot(v - frame.apex, frame.axis));
  const auto myocardium = MyocardiumAlong(lv, frame.apex, frame.axis);
  if (myocardium.empty())
    throw Error("the LV's long axis does not cross its myocardium: give the apex and the base");
  frame.cavityTipMm = myocardium[0].second;
  if (myocardium.size() == 1 && frame.cavityTipMm >= top - 0.5)
    throw Error("the LV's long axis meets no cavity (the myocardium is solid along it): give the apex and the base");
  frame.baseMm = landmarks.base ? Dot(*landmarks.base - frame.apex, frame.axis)
                 : myocardium.size() > 1 ? myocardium[1].first
                                         : top;
  if (!(frame.baseMm > frame.cavityTipMm + 1.0))
    throw Error("the base plane lies at or below the end of the LV cavity: the base is not on the LV's long axis");

  if (landmarks.rvInsertion)
  {
    const Vec3 d = *landmarks.rvInsertion - frame.apex;
    const Vec3 radial = d - Dot(d, frame.axis) * frame.axis;
    if (!(Norm(radial) >= 1.0))
      throw Error("the RV insertion landmark " + Format(*landmarks.rvInsertion) +
                  " lies on the long axis (within 1 mm), so it sets no direction");
    frame.rvInsertion = Unit(radial);
    frame.rvFrom = "landmark";
  }
  else
  {
    frame.rvInsertion = LadDirection(forest, frame);
    frame.rvFrom = "LAD";
  }
  frame.septal = Cross(frame.rvInsertion, frame.axis);
  return frame;
}

int AhaSegmentAt(const AhaFrame& frame, const Vec3& p)
{
  const Vec3 d = p - frame.apex;
  const double s = Dot(d, frame.axis);
  if (s < frame.cavityTipMm)
    return 17;
  const double f = (frame.baseMm - s) / (frame.baseMm - frame.cavityTipMm); // 0 at the base, 1 at the cavity tip
  const int ring = f < 1.0 / 3.0 ? 0 : f < 2.0 / 3.0 ? 1 : 2;
  double phi = std::atan2(Dot(d, frame.septal), Dot(d, frame.rvInsertion)) * 180.0 / kPi;
  if (ring == 2)
  {
    const double psi = std::fmod(phi + 75.0 + 720.0, 360.0); // 13 spans -75 .. 15 degrees
    return 13 + std::min(3, int(psi / 90.0));
  }
  phi = std::fmod(phi + 720.0, 360.0);
  const int sector = std::min(5, int(phi / 60.0)); // 0: anteroseptal, ..., 5: anterior
  return 6 * ring + (sector + 1) % 6 + 1;
}

std::vector<int> AhaSegments(const TetMesh& lv, const AhaFrame& frame)
{
  std::vector<int> segment(lv.tets.size());
  for (std::size_t t = 0; t < lv.tets.size(); ++t)
    segment[t] = AhaSegmentAt(frame, TetCentroid(lv, int(t)));
  return segment;
}

const char* AhaSegmentName(int segment)
{
  static const char* kNames[] = {"",
                                 "basal anterior",     "basal anteroseptal", "basal inferoseptal",
                                 "basal inferior",     "basal inferolateral", "basal anterolateral",
                                 "mid anterior",       "mid anteroseptal",    "mid inferoseptal",
                                 "mid inferior",       "mid inferolateral",   "mid anterolateral",
                                 "apical anterior",    "apical septal",       "apical inferior",
                                 "apical lateral",     "apex"};
  return segment >= 1 && segment <= 17 ? kNames[segment] : "";
}

} // namespace medialabc
