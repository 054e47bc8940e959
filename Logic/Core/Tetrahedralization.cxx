// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Tetrahedralization.h"

#include "SpatialOrder.h"

#include <tetgen.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <unistd.h>

namespace medialabc {
namespace {

/// TetGen prints progress and warnings on stdout even with `Q`; the CLI's stdout carries JSON. Held
/// only inside ConstrainedDelaunay's lock, so one at a time: stdout goes to /dev/null and comes back.
class SilenceStdout
{
public:
  SilenceStdout()
  {
    std::fflush(stdout);
    saved_ = dup(STDOUT_FILENO);
    std::FILE* null = std::fopen("/dev/null", "w");
    if (null)
    {
      dup2(fileno(null), STDOUT_FILENO);
      std::fclose(null);
    }
  }
  ~SilenceStdout()
  {
    std::fflush(stdout);
    if (saved_ >= 0)
    {
      dup2(saved_, STDOUT_FILENO);
      close(saved_);
    }
  }
  SilenceStdout(const SilenceStdout&) = delete;
  SilenceStdout& operator=(const SilenceStdout&) = delete;

private:
  int saved_ = -1;
};

} // namespace

TetMesh ConstrainedDelaunay(const SurfaceMesh& surface, const std::string& file)
{
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(surface.points.size());
  in.pointlist = new REAL[3 * surface.points.size()];
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      in.pointlist[3 * i + k] = surface.points[i][k];
  in.numberoffacets = int(surface.triangles.size());
  in.facetlist = new tetgenio::facet[surface.triangles.size()];
  in.facetmarkerlist = nullptr;
  for (std::size_t f = 0; f < surface.triangles.size(); ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
      facet.polygonlist[0].vertexlist[k] = surface.triangles[f][k];
  }

  // p: the surface is a PLC; Y: no Steiner points on it; n: neighbours out; Q: quiet; F: no faces or
  // edges out (unused here, and their lists cost allocations).
  char switches[] = "pYnQF";
  try
  {
    // One CDT at a time in the process: TetGen's predicates keep their static filters in globals that
    // each call sets from its own mesh's bounding box (exactinit), so two at once (the arteries on a
    // thread each, or an artery beside the LV) could use each other's bounds and give different tets.
    static std::mutex tetgen;
    const std::lock_guard<std::mutex> one(tetgen);
    SilenceStdout quiet;
    tetrahedralize(switches, &in, &out);
  }
  catch (...)
  {
    throw Error(file + ": TetGen could not tetrahedralize the surface (self-intersections or degenerate faces)");
  }
  if (out.numberoftetrahedra <= 0 || out.numberofcorners != 4)
    throw Error(file + ": TetGen produced no tetrahedra");

  TetMesh mesh;
  mesh.points.resize(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
    mesh.points[i] = {out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]};
  mesh.tets.resize(out.numberoftetrahedra);
  mesh.neighbors.resize(out.numberoftetrahedra);
  for (int t = 0; t < out.numberoftetrahedra; ++t)
    for (int k = 0; k < 4; ++k)
    {
      mesh.tets[t][k] = out.tetrahedronlist[4 * t + k];
      mesh.neighbors[t][k] = out.neighborlist[4 * t + k] < 0 ? -1 : out.neighborlist[4 * t + k];
    }
  SortTetsSpatially(mesh);
  return mesh;
}

double TetVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return std::abs(Dot(b - a, Cross(c - a, d - a))) / 6.0;
}

double TetVolume(const TetMesh& mesh, int t)
{
  const auto& v = mesh.tets[t];
  return TetVolume(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
}

Vec3 TetCentroid(const TetMesh& mesh, int t)
{
  const auto& v = mesh.tets[t];
  return 0.25 * (mesh.points[v[0]] + mesh.points[v[1]] + mesh.points[v[2]] + mesh.points[v[3]]);
}

Vec3 TetCircumcentre(const TetMesh& mesh, int t)
{
  const auto& v = mesh.tets[t];
  const Vec3& o = mesh.points[v[0]];
  const Vec3 a = mesh.points[v[1]] - o, b = mesh.points[v[2]] - o, c = mesh.points[v[3]] - o;
  const double det = 2.0 * Dot(a, Cross(b, c));
  const double scale = std::max({Dot(a, a), Dot(b, b), Dot(c, c)});
  if (std::abs(det) < 1e-12 * scale * std::sqrt(scale))
    return TetCentroid(mesh, t);
  const Vec3 num = Dot(a, a) * Cross(b, c) + Dot(b, b) * Cross(c, a) + Dot(c, c) * Cross(a, b);
  return o + (1.0 / det) * num;
}

} // namespace medialabc
