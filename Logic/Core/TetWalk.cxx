// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TetWalk.h"

#include "Tetrahedralization.h"

#include <limits>

namespace medialabc {

WalkResult Walk(const TetMesh& mesh, int start, const Vec3& p, const Vec3& d, double length, int maxSteps)
{
  int t = start, from = -1;
  double s = 0.0;
  for (int step = 0; step < maxSteps; ++step)
  {
    const auto& v = mesh.tets[t];
    // The line leaves a convex tet through the face whose plane it crosses first among the faces
    // it moves towards. The face it came in through is skipped: rounding must not send it back.
    int exit = -1;
    double exitAt = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k)
    {
      if (mesh.neighbors[t][k] == from && from >= 0)
        continue;
      const Vec3& a = mesh.points[v[(k + 1) % 4]];
      Vec3 n = Cross(mesh.points[v[(k + 2) % 4]] - a, mesh.points[v[(k + 3) % 4]] - a);
      if (Dot(n, mesh.points[v[k]] - a) > 0)
        n = -1.0 * n;
      const double towards = Dot(n, d);
      if (!(towards > 0))
        continue;
      const double at = Dot(n, a - p) / towards;
      if (at < exitAt)
      {
        exitAt = at;
        exit = k;
      }
    }
    if (exit < 0)
      return {};
    s = std::max(s, exitAt);
    if (s >= length)
      return {t, length};
    const int next = mesh.neighbors[t][exit];
    if (next < 0)
      return {WalkResult::kLeft, s};
    from = t;
    t = next;
  }
  return {};
}

int LocateTet(const TetMesh& mesh, int hint, const Vec3& p)
{
  const Vec3 c = TetCentroid(mesh, hint);
  const double length = Distance(c, p);
  if (!(length > 0))
    return hint;
  return Walk(mesh, hint, c, (1.0 / length) * (p - c), length).tet;
}

int WalkSegment(const TetMesh& mesh, int start, const Vec3& a, const Vec3& b)
{
  const double length = Distance(a, b);
  if (!(length > 0))
    return start;
  return Walk(mesh, start, a, (1.0 / length) * (b - a), length).tet;
}

} // namespace medialabc
