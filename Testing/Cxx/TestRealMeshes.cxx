// SPDX-License-Identifier: AGPL-3.0-or-later
// The medial axis on real CT / angiography meshes from ../shared/data (skipped where absent).
// narco119 is scored against its VMTK reference centerlines; dfem-lca has none and must run clean.
#include "ArteryPipeline.h"
#include "DelaunayLV.h"
#include "HeartPipeline.h"
#include "MedialABCIO.h"
#include "MeshCheck.h"
#include "NodeLocator.h"
#include "ResultWriter.h"
#include "Tetrahedralization.h"
#include "TreeUtils.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

using namespace medialabc;

namespace {

std::string DataDir()
{
  const char* d = std::getenv("MEDIALABC_SHARED_DATA");
  return d ? d : MEDIALABC_DEFAULT_SHARED_DATA;
}

#define REQUIRE_DATA(path)                                                                                   \
  if (!std::filesystem::exists(path))                                                                        \
  GTEST_SKIP() << "real mesh " << path << " is absent (../shared/data is not beside this checkout)"

/// A VMTK centerline: each cell a path from the aortic inlet to one outlet, point data radius.
struct Reference
{
  std::vector<std::vector<Vec3>> paths;
  std::vector<std::vector<double>> radii;
};

Reference ReadReference(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  vtkDataArray* radius = pd->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  Reference ref;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    pd->GetCellPoints(c, ids);
    ref.paths.emplace_back();
    ref.radii.emplace_back();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      Vec3 p;
      pd->GetPoint(ids->GetId(k), p.data());
      ref.paths.back().push_back(p);
      ref.radii.back().push_back(radius->GetTuple1(ids->GetId(k)));
    }
  }
  return ref;
}

/// First point of the first path where the vessel narrows below 3 mm: the coronary ostium.
std::size_t OstiumIndex(const Reference& ref)
{
  const auto& r = ref.radii[0];
  return std::size_t(std::find_if(r.begin(), r.end(), [](double v) { return v < 3.0; }) - r.begin());
}

double DistanceToAxis(const ArteryResult& r, const Vec3& q)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < r.axis.parent.size(); ++n)
  {
    if (r.axis.parent[n] < 0)
      continue;
    const Vec3 a = r.axisPosition[r.axis.parent[n]], b = r.axisPosition[n], ab = b - a;
    const double len2 = Dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(Dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, Distance(q, a + t * ab));
  }
  return best;
}

struct ReferenceScore
{
  double mean = 0, p95 = 0;
  int samples = 0, branchesFound = 0, branches = 0;
};

/// Reference points past the ostium (plus 2 mm) and short of each outlet by (radius + 1 mm), each
/// counted once; d/r = distance to our axis over the reference radius. An outlet is found when our
/// axis passes within its radius + 0.5 mm of the reference point where scoring stops.
ReferenceScore Score(const ArteryResult& r, const Reference& ref, std::size_t ostium)
{
  std::set<std::array<long, 3>> seen;
  std::vector<double> ratios;
  ReferenceScore s;
  for (std::size_t c = 0; c < ref.paths.size(); ++c)
  {
    const auto& path = ref.paths[c];
    std::vector<double> arc(path.size(), 0.0);
    for (std::size_t k = 1; k < path.size(); ++k)
      arc[k] = arc[k - 1] + Distance(path[k - 1], path[k]);
    const double startArc = arc[std::min(ostium, path.size() - 1)] + 2.0;
    const double endArc = arc.back() - ref.radii[c].back() - 1.0;
    std::size_t last = 0;
    for (std::size_t k = 0; k < path.size(); ++k)
    {
      if (arc[k] < startArc || arc[k] > endArc)
        continue;
      last = k;
      const std::array<long, 3> key{std::lround(path[k][0] * 20), std::lround(path[k][1] * 20),
                                    std::lround(path[k][2] * 20)};
      if (seen.insert(key).second)
        ratios.push_back(DistanceToAxis(r, path[k]) / ref.radii[c][k]);
    }
    ++s.branches;
    s.branchesFound += DistanceToAxis(r, path[last]) <= ref.radii[c][last] + 0.5;
  }
  std::sort(ratios.begin(), ratios.end());
  s.samples = int(ratios.size());
  for (double v : ratios)
    s.mean += v / double(ratios.size());
  s.p95 = ratios.empty() ? 0 : ratios[std::size_t(0.95 * double(ratios.size() - 1))];
  return s;
}

int EndPoints(const Tree& axis)
{
  const Children c = BuildChildren(axis);
  int ends = 0;
  for (int v = 0; v < int(axis.parent.size()); ++v)
    ends += axis.Contains(v) && Degree(axis, c, v) == 1;
  return ends;
}

} // namespace

TEST(RealMeshes, Narco119RootsAtBothOstia)
{
  const std::string dir = DataDir() + "/narco119";
  REQUIRE_DATA(dir + "/NARCO_119.stl");
  const Reference lca = ReadReference(dir + "/lca_cl.vtp"), rca = ReadReference(dir + "/rca_cl.vtp");
  const std::size_t lcaOstium = OstiumIndex(lca), rcaOstium = OstiumIndex(rca);
  ArteryPipeline p("narco119", dir + "/NARCO_119.stl", ReadSurfaceMesh(dir + "/NARCO_119.stl"));
  ArteryParameters params;
  params.rootPoints = {lca.paths[0][lcaOstium], rca.paths[0][rcaOstium]};
  p.SetParameters(params);
  p.Update();
  const ArteryResult& r = p.Result();
  ASSERT_EQ(r.rootNodes.size(), 2u);
  for (const auto& [name, ref, ostium] : {std::tuple{"LCA", &lca, lcaOstium}, std::tuple{"RCA", &rca, rcaOstium}})
  {
    const ReferenceScore s = Score(r, *ref, ostium);
    std::cout << "narco119 " << name << " vs VMTK: mean d/r " << s.mean << ", p95 d/r " << s.p95 << " over "
              << s.samples << " points; outlets reached " << s.branchesFound << "/" << s.branches << std::endl;
    // Known miss: one distal RCA twig (reference cell 2) ends about 4 mm short, shaved by the default
    // delta_min (the mean delta, here 67 mm, inflated by the hairs of the aortic root on this surface).
    EXPECT_GE(s.branchesFound, s.branches - (std::string(name) == "RCA" ? 1 : 0)) << name;
    EXPECT_LE(s.mean, 0.15) << name;
    EXPECT_LE(s.p95, 0.5) << name;
  }
  std::cout << "narco119: " << r.segments.Count() << " segments, " << EndPoints(r.axis) << " end points, "
            << r.axis.Size() << " axis nodes" << std::endl;
  for (int v = 0; v < int(r.axis.parent.size()); ++v)
  {
    if (r.axis.Contains(v))
    {
      ASSERT_TRUE(p.Surface().Inside(r.axisPosition[v]));
    }
  }
}

/// A solid ball of "myocardium" (narco119 comes without an LV; no public set has both of one patient).
SurfaceMesh Ball(const Vec3& centre, double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(centre[0], centre[1], centre[2]);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->Update();
  return FromPolyData(sphere->GetOutput(), "ball");
}

TEST(RealMeshes, Narco119OneRootInTheAorta)
{
  const std::string dir = DataDir() + "/narco119";
  REQUIRE_DATA(dir + "/NARCO_119.stl");
  const Reference lca = ReadReference(dir + "/lca_cl.vtp"), rca = ReadReference(dir + "/rca_cl.vtp");
  // The LV stand-in lies between the aortic inlet and the coronary outlets, so the aorta is the axis
  // nearest to part of it.
  Vec3 centre{0, 0, 0};
  int outlets = 0;
  for (const Reference* ref : {&lca, &rca})
    for (const auto& path : ref->paths)
    {
      centre = centre + path.back();
      ++outlets;
    }
  centre = 0.5 * ((1.0 / outlets) * centre + lca.paths[0][0]);

  // One root at the aortic inlet (where every VMTK path starts); the trees hang off the aorta.
  auto run = [&](const std::vector<int>& noTerritory, HeartPipeline& heart) {
    ArteryParameters params;
    params.rootPoints = {lca.paths[0][0]};
    heart.AddArtery("narco119", dir + "/NARCO_119.stl", ReadSurfaceMesh(dir + "/NARCO_119.stl")).SetParameters(params);
    heart.SetLV("ball", Ball(centre, 30.0));
    HeartParameters hp;
    hp.noTerritorySegments = noTerritory;
    heart.SetParameters(hp);
    heart.Update();
  };
  HeartPipeline first;
  run({}, first);
  const ArteryResult& r = first.Artery(0).Result();
  ASSERT_EQ(r.rootNodes.size(), 1u);
  for (const auto& [name, ref] : {std::pair{"LCA", &lca}, std::pair{"RCA", &rca}})
  {
    const ReferenceScore s = Score(r, *ref, OstiumIndex(*ref));
    std::cout << "narco119 aortic root, " << name << " vs VMTK: mean d/r " << s.mean << ", p95 d/r " << s.p95
              << "; outlets reached " << s.branchesFound << "/" << s.branches << std::endl;
    EXPECT_GE(s.branchesFound, s.branches - 1) << name;
    EXPECT_LE(s.mean, 0.2) << name;
  }
  // The aortic segments are the wide ones (the aorta's radius is over 10 mm, a coronary's under 3).
  std::vector<int> aortic;
  double unmarkedAorticVolume = 0;
  for (const SegmentRow& row : BuildSegmentRows(first))
    if (row.meanRadiusMm > 5.0)
    {
      aortic.push_back(row.segmentId);
      unmarkedAorticVolume += row.territoryVolumeMm3;
    }
  // Unmarked, the aorta is the nearest axis to part of the ball: the marking has something to move.
  EXPECT_GT(unmarkedAorticVolume, 0.0);
  std::cout << "narco119 aortic root: " << r.segments.Count() << " segments, " << aortic.size() << " aortic, "
            << EndPoints(r.axis) << " end points; unmarked, the aorta would supply "
            << unmarkedAorticVolume / first.LV().volume * 100 << " % of the LV" << std::endl;
  ASSERT_FALSE(aortic.empty());
  ASSERT_LT(aortic.size(), std::size_t(r.segments.Count()));

  HeartPipeline marked;
  run(aortic, marked);
  double total = 0, aorticVolume = 0;
  for (const SegmentRow& row : BuildSegmentRows(marked))
  {
    total += row.territoryVolumeMm3;
    if (std::find(aortic.begin(), aortic.end(), row.segmentId) != aortic.end())
      aorticVolume += row.territoryVolumeMm3;
  }
  EXPECT_EQ(aorticVolume, 0.0);
  EXPECT_NEAR(total / marked.LV().volume, 1.0, 1e-9); // the aorta's share went to the coronaries
}

TEST(RealMeshes, DfemLcaRunsClean)
{
  const std::string file = DataDir() + "/dfem-lca/m1_fluid.stl";
  REQUIRE_DATA(file);
  ArteryPipeline p("dfem-lca", file, ReadSurfaceMesh(file));
  ArteryParameters params;
  params.rootPoints = {{27.695, -40.429, 101.09}}; // centre of the inlet cap, where a user clicks
  p.SetParameters(params);
  p.Update();
  const ArteryResult& r = p.Result();
  EXPECT_EQ(r.diagnostics.genus, 0);
  const int ends = EndPoints(r.axis);
  std::cout << "dfem-lca: " << r.segments.Count() << " segments, " << ends << " end points (inlet + 6 outlets = 7)"
            << std::endl;
  EXPECT_EQ(ends, 7);
  for (int v = 0; v < int(r.axis.parent.size()); ++v)
  {
    if (r.axis.Contains(v))
    {
      ASSERT_TRUE(p.Surface().Inside(r.axisPosition[v]));
    }
  }
}

TEST(RealMeshes, XrayPhantomRefusedOpenThenRepaired)
{
  const std::string dir = DataDir() + "/xray-phantom";
  REQUIRE_DATA(dir + "/phantom_tri3_coarse.stl");
  const std::string file = dir + "/phantom_tri3_coarse.stl";
  const Vec3 inlet{36.997, 94.531, -583.089}; // first point of the reference centerline, in the inlet
  ArteryParameters params;
  params.rootPoints = {inlet};
  {
    ArteryPipeline open("xray", file, ReadSurfaceMesh(file));
    open.SetParameters(params);
    try
    {
      open.Update();
      FAIL() << "the open phantom was accepted without --repair";
    }
    catch (const Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("not watertight: 112 boundary edges in 7 holes"), std::string::npos) << e.what();
    }
  }
  ArteryPipeline p("xray", file, ReadSurfaceMesh(file));
  params.repair = true;
  p.SetParameters(params);
  p.Update();
  const ArteryResult& r = p.Result();
  int filled = 0;
  for (const std::string& line : r.diagnostics.repairs)
    filled += line.rfind("filled a hole", 0) == 0;
  EXPECT_EQ(filled, 7);

  // The reference: 11 polylines without radii; its 6 outlets are the ends no other polyline starts near.
  vtkNew<vtkUnstructuredGridReader> reader;
  reader->SetFileName((dir + "/phantom_centerlines.vtk").c_str());
  reader->Update();
  vtkUnstructuredGrid* ref = reader->GetOutput();
  std::vector<double> d;
  for (vtkIdType i = 0; i < ref->GetNumberOfPoints(); ++i)
  {
    Vec3 q;
    ref->GetPoint(i, q.data());
    d.push_back(DistanceToAxis(r, q));
  }
  std::sort(d.begin(), d.end());
  double mean = 0;
  for (double v : d)
    mean += v / double(d.size());
  int outlets = 0, reached = 0;
  vtkNew<vtkIdList> ids, other;
  for (vtkIdType c = 0; c < ref->GetNumberOfCells(); ++c)
  {
    ref->GetCellPoints(c, ids);
    Vec3 end;
    ref->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), end.data());
    bool junction = false;
    for (vtkIdType o = 0; o < ref->GetNumberOfCells(); ++o)
    {
      ref->GetCellPoints(o, other);
      Vec3 start;
      ref->GetPoint(other->GetId(0), start.data());
      junction = junction || (o != c && Distance(start, end) < 7.0); // its gaps at junctions reach 6 mm
    }
    if (junction)
      continue;
    ++outlets;
    reached += DistanceToAxis(r, end) < 1.0;
  }
  const int ends = EndPoints(r.axis);
  std::cout << "xray-phantom (repaired): mean distance to the reference " << mean << " mm, p95 "
            << d[std::size_t(0.95 * double(d.size() - 1))] << " mm; outlets reached " << reached << "/" << outlets
            << "; " << r.segments.Count() << " segments, " << ends << " end points" << std::endl;
  EXPECT_EQ(outlets, 6);
  EXPECT_EQ(reached, outlets);
  EXPECT_EQ(ends, outlets + 1);
  EXPECT_LE(mean, 0.6);
}

TEST(RealMeshes, HdnLvRunsTheLvStages)
{
  const std::string lvFile = DataDir() + "/hdn-lv/wh_lv_myo.obj";
  const std::string arteryFile = DataDir() + "/dfem-lca/m1_fluid.stl";
  REQUIRE_DATA(lvFile);
  REQUIRE_DATA(arteryFile);
  SurfaceMesh lv = ReadSurfaceMesh(lvFile);
  for (Vec3& p : lv.points) // normalised to the image box, about 250 x 250 x 155 mm (its README)
    p = {p[0] * 250.0, p[1] * 250.0, p[2] * 155.0};
  HeartPipeline heart;
  ArteryParameters params;
  params.rootPoints = {{27.695, -40.429, 101.09}};
  heart.AddArtery("dfem-lca", arteryFile, ReadSurfaceMesh(arteryFile)).SetParameters(params);
  heart.SetLV(lvFile, lv);
  heart.Update();
  const LVResult& r = heart.LV();
  EXPECT_EQ(r.diagnostics.genus, 0);
  EXPECT_NEAR(r.volume / r.diagnostics.volume, 1.0, 0.005);
  double assigned = 0;
  for (double v : r.nodeVolume)
    assigned += v;
  EXPECT_NEAR(assigned / r.volume, 1.0, 1e-12);
  // The two sources share no frame: the LV lies far from this artery, which must be said.
  bool warned = false;
  for (const std::string& w : r.diagnostics.warnings)
    warned = warned || w.find("from the nearest artery") != std::string::npos;
  std::cout << "hdn-lv: " << r.tets.tets.size() << " tets, " << r.volume / 1000 << " mL, tets-lv "
            << heart.LVRecord("tets-lv").milliseconds << " ms, segment-lv " << heart.LVRecord("segment-lv").milliseconds
            << " ms" << std::endl;
  EXPECT_TRUE(warned);
  EXPECT_EQ(r.tetsMethod, LVTets::Delaunay);
}

TEST(RealMeshes, HdnLvDelaunayTetsAgreeWithTheCdt)
{
  // The default LV tets against TetGen's CDT on the real myocardium (70k faces): the volume within
  // 0.5 % of the surface's, and the territories of an axis laid through the LV (stand-in nodes on a
  // line, the artery of this data set lying in another frame) within 1 %.
  const std::string lvFile = DataDir() + "/hdn-lv/wh_lv_myo.obj";
  REQUIRE_DATA(lvFile);
  SurfaceMesh raw = ReadSurfaceMesh(lvFile);
  for (Vec3& p : raw.points)
    p = {p[0] * 250.0, p[1] * 250.0, p[2] * 155.0};
  MeshDiagnostics diagnostics;
  const SurfaceMesh lv = CheckedSurface(raw, lvFile, false, diagnostics);
  InteriorDelaunayStats stats;
  const TetMesh delaunay = InteriorDelaunay(lv, lvFile, &stats);
  const TetMesh cdt = ConstrainedDelaunay(lv, lvFile);
  EXPECT_FALSE(stats.fellBack);
  Vec3 lo = lv.points[0], hi = lv.points[0];
  for (const Vec3& p : lv.points)
    for (int k = 0; k < 3; ++k)
      lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  std::vector<Vec3> nodes; // 12 nodes on the box's diagonal, each its own "segment"
  std::vector<int> ids;
  for (int i = 0; i < 12; ++i)
  {
    nodes.push_back(lo + ((i + 0.5) / 12.0) * (hi - lo));
    ids.push_back(i);
  }
  auto territories = [&](const TetMesh& m, double& volume) {
    std::vector<Vec3> centres(m.tets.size());
    for (std::size_t t = 0; t < centres.size(); ++t)
      centres[t] = TetCentroid(m, int(t));
    const std::vector<int> nearest = NodeLocator(nodes, ids).Nearest(centres);
    std::vector<double> v(nodes.size(), 0.0);
    volume = 0;
    for (std::size_t t = 0; t < centres.size(); ++t)
    {
      const double tv = TetVolume(m, int(t));
      v[nearest[t]] += tv;
      volume += tv;
    }
    return v;
  };
  double dv = 0, cv = 0;
  const std::vector<double> dt = territories(delaunay, dv), ct = territories(cdt, cv);
  EXPECT_NEAR(dv / diagnostics.volume, 1.0, 0.005);
  double worst = 0;
  for (std::size_t s = 0; s < ct.size(); ++s)
  {
    EXPECT_NEAR(dt[s], ct[s], 0.01 * ct[s]) << "node " << s;
    if (ct[s] > 0)
      worst = std::max(worst, std::abs(dt[s] / ct[s] - 1.0));
  }
  std::cout << "hdn-lv: delaunay " << delaunay.tets.size() << " tets of " << stats.cells << " cells, "
            << stats.missingFacets << " of " << lv.triangles.size() << " triangles no Delaunay facet, "
            << stats.exactTests << " cells tested exactly; volume delaunay/surface - 1 = " << dv / diagnostics.volume - 1
            << ", cdt/surface - 1 = " << cv / diagnostics.volume - 1 << "; worst territory difference " << 100 * worst
            << " %" << std::endl;
}
