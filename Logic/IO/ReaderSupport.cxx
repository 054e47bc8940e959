// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/ReaderSupport.h"

#include <cmath>
#include <fstream>

namespace medialabc::io {
namespace {

/// Throws unless every id is an integer naming an existing vertex of `out`.
void RequireVertexIds(const std::vector<double>& ids, const SurfaceMesh& out, const std::string& path)
{
  for (double id : ids)
    if (!(id >= 0 && id < double(out.points.size())) || id != std::floor(id))
      throw Error(path + ": a face names a vertex that does not exist");
}

} // namespace

std::string ReadPrefix(const std::string& path, std::uintmax_t bytes)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(std::size_t(bytes), '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  return head;
}

SurfaceMesh Checked(SurfaceMesh mesh, const std::string& path)
{
  for (const Vec3& p : mesh.points)
    for (double c : p)
      if (!std::isfinite(c))
        throw Error(path + ": non-finite (NaN or infinite) vertex coordinates");
  if (mesh.triangles.empty())
    throw Error(path + ": not a mesh (no triangles)");
  return mesh;
}

void AddPolygon(const std::vector<double>& ids, SurfaceMesh& out, const std::string& path)
{
  if (ids.size() < 3)
    throw Error(path + ": a face with fewer than 3 vertices");
  RequireVertexIds(ids, out, path);
  for (std::size_t j = 1; j + 1 < ids.size(); ++j)
    out.triangles.push_back({int(ids[0]), int(ids[j]), int(ids[j + 1])});
}

void AddStrip(const std::vector<double>& ids, SurfaceMesh& out, const std::string& path)
{
  RequireVertexIds(ids, out, path);
  for (std::size_t j = 0; j + 2 < ids.size(); ++j)
    if (j % 2 == 0)
      out.triangles.push_back({int(ids[j]), int(ids[j + 1]), int(ids[j + 2])});
    else
      out.triangles.push_back({int(ids[j + 1]), int(ids[j]), int(ids[j + 2])});
}

} // namespace medialabc::io
