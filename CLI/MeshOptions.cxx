// SPDX-License-Identifier: AGPL-3.0-or-later
#include "MeshOptions.h"

#include "Arguments.h"

#include <iostream>

namespace medialabc::cli {

Vec3 Scaled(const Vec3& p, const Vec3& scale) { return {p[0] * scale[0], p[1] * scale[1], p[2] * scale[2]}; }

SurfaceMesh Scaled(SurfaceMesh mesh, const Vec3& scale)
{
  for (Vec3& p : mesh.points)
    p = Scaled(p, scale);
  return mesh;
}

Vec3 ParseScale(const std::string& text)
{
  Vec3 s{};
  if (text.find(',') != std::string::npos)
    s = ParsePoint(text, "--scale");
  else
    s[0] = s[1] = s[2] = ParseNumber(text, "--scale");
  if (!(s[0] > 0 && s[1] > 0 && s[2] > 0))
    throw UsageError("--scale must be a positive factor S or SX,SY,SZ");
  return s;
}

void PrintNotes(const std::string& file, const MeshDiagnostics& d)
{
  for (const std::string& w : d.repairs)
    std::cerr << "medialabc: repaired " << file << ": " << w << "\n";
  for (const std::string& w : d.warnings)
    std::cerr << "medialabc: warning: " << file << ": " << w << "\n";
}

} // namespace medialabc::cli
