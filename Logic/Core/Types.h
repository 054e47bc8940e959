// SPDX-License-Identifier: AGPL-3.0-or-later
// Plain data shared by the Medial-ABC stages: flat arrays indexed by integer ids.
#pragma once

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace medialabc {

using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double Dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double Norm(const Vec3& a) { return std::sqrt(Dot(a, a)); }
inline double Distance(const Vec3& a, const Vec3& b) { return Norm(a - b); }

/// A triangle surface in mm: `points` holds one Vec3 per vertex, `triangles` three vertex ids per face.
struct SurfaceMesh
{
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
};

/// A tetrahedral mesh: `neighbors[t][k]` is the tet across the face opposite vertex k, or -1 on the boundary.
struct TetMesh
{
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
  std::vector<std::array<int, 4>> neighbors;
};

/// A rooted forest over graph node ids: parent[n] is the parent id, kRoot for a root, kAbsent when n is not in the tree.
struct Tree
{
  static constexpr int kRoot = -1;
  static constexpr int kAbsent = -2;
  std::vector<int> parent;

  bool Contains(int n) const { return parent[n] != kAbsent; }
  std::size_t Size() const
  {
    std::size_t count = 0;
    for (int p : parent)
      count += (p != kAbsent);
    return count;
  }
};

/// How tets are assigned to axis nodes (§5.2, §5.3): the exact nearest node, or the paper's
/// seed-propagate-resolve heuristic.
enum class Assignment
{
  Nearest,
  Paper
};
inline const char* AssignmentAsString(Assignment a) { return a == Assignment::Paper ? "paper" : "nearest"; }

/// How stage `tets-lv` makes the LV's tets: the Delaunay cells of its surface vertices that lie inside
/// it (InteriorDelaunay, the default: the LV's tets carry only a volume and a nearest node), or
/// TetGen's constrained Delaunay tetrahedralization (ConstrainedDelaunay).
enum class LVTets
{
  Delaunay,
  Cdt
};
inline const char* LVTetsAsString(LVTets m) { return m == LVTets::Cdt ? "cdt" : "delaunay"; }

/// Every failure the user must hear about: one clear line, naming the file where one is involved.
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// An update stopped on request (the progress callback said no); what ran is kept, the rest stays stale.
class Cancelled : public Error
{
public:
  using Error::Error;
};

/// Coordinates beyond this (mm) are no anatomy: a wrong unit or a corrupt value. Refusing them keeps
/// every geometric predicate exact (CGAL's exact arithmetic fails on values near the double range).
constexpr double kCoordinateLimitMm = 1e5;

/// True for a point whose coordinates are finite and within ±kCoordinateLimitMm.
inline bool SaneCoordinates(const Vec3& p)
{
  for (double c : p)
    if (!(std::abs(c) <= kCoordinateLimitMm)) // NaN fails too
      return false;
  return true;
}

/// Throws Error "`what` (x, y, z): ..." unless SaneCoordinates(p).
inline void RequireSaneCoordinates(const Vec3& p, const std::string& what)
{
  if (SaneCoordinates(p))
    return;
  std::ostringstream msg;
  msg.precision(6);
  msg << what << " (" << p[0] << ", " << p[1] << ", " << p[2]
      << "): coordinates must be finite and within +-100000 mm";
  throw Error(msg.str());
}

} // namespace medialabc
