// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 16's acceptance test. The fixture (Testing/Cxx/CMakeLists.txt) writes phantoms as labelmaps with
// `medialabc-phantom --labelmap` (labels 1 LCA, 2 RCA, 3 LV, 4 aortic root; ITK's writers; oblique,
// anisotropic grids; NIfTI in RAS, NRRD, .seg.nrrd and MetaImage in LPS). Per case:
// - every format reads to the same labels and the geometry labelmap.json gives (a flipped or transposed
//   axis in a reader fails here);
// - each label's surface lies within half a voxel of the phantom's mesh (99 % of its vertices; all within
//   0.75 of a voxel: smoothing rounds the 0.5 mm tips and the LV's base rim);
// - the pipeline run from one format (another per case), the arteries rooted automatically at the aorta:
//   roots within 2 mm of the true ostia, centerlines within 0.10 r mean and 0.30 r p95 of the truth
//   with every branch, the LV volume within 3 % and the territories within 2 % of the mesh-input run.
#include "HeartPipeline.h"
#include "IO/LabelmapReader.h"
#include "LabelmapSurface.h"
#include "PhantomTruth.h"
#include "vtkSlicerMedialABCLogic.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkStaticCellLocator.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

using namespace medialabc;

namespace {

struct Case
{
  std::string dir;    // under MEDIALABC_PHANTOM_DIR, made by the fixture
  std::string format; // the file the pipeline runs from
  double meanBound;   // on the centerline's mean distance to the truth, in radii
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.dir << "/" << c.format; }

std::string CaseDir(const Case& c)
{
  const char* base = std::getenv("MEDIALABC_PHANTOM_DIR");
  return std::string(base ? base : "phantoms") + "/" + c.dir;
}

nlohmann::json ReadJson(const std::string& path)
{
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// The centerline of one artery of `heart` as the scorer's polylines.
std::vector<std::vector<phantom::Point>> Polylines(const HeartPipeline& heart, int artery)
{
  const ArteryResult& r = heart.Artery(artery).Result();
  std::vector<std::vector<phantom::Point>> lines;
  for (const auto& nodes : r.segments.nodes)
  {
    lines.emplace_back();
    for (int n : nodes)
      lines.back().push_back(r.axisPosition[n]);
  }
  return lines;
}

/// Per true branch (artery * 1000 + branch id): the fraction of the LV volume whose axis node lies
/// nearest to that branch's true centerline.
std::map<int, double> TerritoryFractions(const HeartPipeline& heart, const phantom::Truth& truth)
{
  std::vector<phantom::Point> points;
  std::vector<int> key;
  for (std::size_t a = 0; a < truth.arteries.size(); ++a)
    for (const phantom::Branch& b : truth.arteries[a].branches)
      for (const phantom::Point& p : b.points)
        points.push_back(p), key.push_back(int(a) * 1000 + b.id);
  const LVResult& lv = heart.LV();
  const AxisForest& forest = heart.Forest();
  std::map<int, double> fraction;
  for (std::size_t g = 0; g < lv.nodeVolume.size(); ++g)
  {
    if (lv.nodeVolume[g] == 0)
      continue;
    double best = std::numeric_limits<double>::infinity();
    int nearest = -1;
    for (std::size_t s = 0; s < points.size(); ++s)
    {
      const double d = std::pow(points[s][0] - forest.position[g][0], 2) + std::pow(points[s][1] - forest.position[g][1], 2) +
                       std::pow(points[s][2] - forest.position[g][2], 2);
      if (d < best)
        best = d, nearest = int(s);
    }
    fraction[key[nearest]] += lv.nodeVolume[g] / lv.volume;
  }
  return fraction;
}

double Distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

class LabelmapPhantom : public ::testing::TestWithParam<Case>
{
protected:
  void SetUp() override
  {
    dir = CaseDir(GetParam());
    described = ReadJson(dir + "/labelmap.json");
    truth = phantom::LoadTruth(dir + "/truth.json");
  }
  std::string dir;
  nlohmann::json described;
  phantom::Truth truth;
};

TEST_P(LabelmapPhantom, EveryFormatReadsTheSameLabelsAndGeometry)
{
  const auto spacing = described.at("spacing_mm").get<std::array<double, 3>>();
  const auto origin = described.at("origin_lps").get<std::array<double, 3>>();
  const auto direction = described.at("direction_lps").get<std::array<std::array<double, 3>, 3>>();
  const auto dims = described.at("dims").get<std::array<int, 3>>();
  std::vector<std::int32_t> first; // the first file's labels
  for (const std::string file : described.at("files"))
  {
    SCOPED_TRACE(file);
    const Labelmap map = ReadLabelmap(dir + "/" + file);
    ASSERT_EQ(map.dims, dims);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c) // NIfTI holds its matrix in float32
        EXPECT_NEAR(map.indexToLPS[4 * r + c], direction[r][c] * spacing[c], 1e-5) << "row " << r << " column " << c;
      EXPECT_NEAR(map.indexToLPS[4 * r + 3], origin[r], 1e-4) << "origin row " << r;
    }
    std::vector<std::int32_t> labels(map.Size());
    for (std::size_t v = 0; v < labels.size(); ++v)
      labels[v] = map.Value(v);
    ASSERT_EQ(labels.size(), std::size_t(dims[0]) * dims[1] * dims[2]);
    EXPECT_EQ(*std::max_element(labels.begin(), labels.end()), 4); // LCA 1, RCA 2, LV 3, aorta 4
    if (first.empty())
      first = labels;
    else
      EXPECT_TRUE(labels == first) << "the labels differ from " << described.at("files")[0];
    if (file.size() > 9 && file.compare(file.size() - 9, 9, ".seg.nrrd") == 0)
    {
      for (const auto& [name, value] : described.at("labels").items())
        EXPECT_EQ(ResolveLabel(map, name, file).label, value.get<int>()) << name;
    }
  }
}

TEST_P(LabelmapPhantom, SurfacesLieWithinHalfAVoxelOfThePhantomMeshes)
{
  const Labelmap map = ReadLabelmap(dir + "/" + GetParam().format);
  const auto spacing = described.at("spacing_mm").get<std::array<double, 3>>();
  const double halfVoxel = 0.5 * *std::max_element(spacing.begin(), spacing.end());
  const std::vector<std::pair<std::string, std::string>> labels{{"1", "lca.stl"}, {"2", "rca.stl"}, {"3", "lv.stl"}};
  for (const auto& [label, file] : labels)
  {
    const LabelSurface surface = ExtractLabelSurface(map, ResolveLabel(map, label, "map"), label);
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName((dir + "/" + file).c_str());
    reader->Update();
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(reader->GetOutput());
    locator->BuildLocator();
    std::vector<double> d;
    for (vtkIdType p = 0; p < surface.surface->GetNumberOfPoints(); ++p)
    {
      double x[3], closest[3], d2 = 0;
      vtkIdType cell = 0;
      int sub = 0;
      surface.surface->GetPoint(p, x);
      locator->FindClosestPoint(x, closest, cell, sub, d2);
      d.push_back(std::sqrt(d2));
    }
    std::sort(d.begin(), d.end());
    const double p99 = d[std::size_t(0.99 * double(d.size() - 1))], worst = d.back();
    std::cout << GetParam().dir << " label " << label << " (" << file << "): " << d.size() << " vertices, distance to the mesh p99 "
              << p99 << " mm, max " << worst << " mm (half a voxel " << halfVoxel << " mm)" << std::endl;
    EXPECT_LE(p99, halfVoxel) << file;
    EXPECT_LE(worst, 1.5 * halfVoxel) << file; // the few farthest: 0.5 mm tips and the LV base rim, rounded
  }
}

TEST_P(LabelmapPhantom, RunRootedAtTheAortaMatchesTruthAndTheMeshRun)
{
  const std::string file = dir + "/" + GetParam().format;
  vtkNew<vtkSlicerMedialABCLogic> logic;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(logic->SetAortaFromLabelmap(file.c_str(), "4")) << logic->GetLastErrorMessage();
  for (std::size_t a = 0; a < truth.arteries.size(); ++a)
  {
    const int k = logic->AddArteryFromLabelmap(file.c_str(), std::to_string(a + 1).c_str());
    ASSERT_EQ(k, int(a)) << logic->GetLastErrorMessage();
    std::array<double, 3> root{};
    ASSERT_TRUE(logic->GetAutomaticRoot(k, root.data())) << truth.arteries[a].name;
    const double off = Distance(root, truth.arteries[a].ostium);
    std::cout << GetParam().dir << " " << truth.arteries[a].name << ": automatic root " << off << " mm from the true ostium"
              << std::endl;
    EXPECT_LE(off, 2.0) << truth.arteries[a].name;
  }
  ASSERT_TRUE(logic->SetLVSurfaceFromLabelmap(file.c_str(), "3")) << logic->GetLastErrorMessage();
  const double meshing = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(logic->Update()) << logic->GetLastErrorMessage();
  std::cout << file << ": meshes in " << meshing << " s, run in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s" << std::endl;

  vtkNew<vtkSlicerMedialABCLogic> meshRun;
  for (const phantom::ArteryTruth& a : truth.arteries)
  {
    const int k = meshRun->AddArteryFromFile((dir + "/" + a.file).c_str());
    ASSERT_GE(k, 0) << meshRun->GetLastErrorMessage();
    meshRun->AddRootPoint(k, a.rootClick[0], a.rootClick[1], a.rootClick[2]);
  }
  ASSERT_TRUE(meshRun->SetLVSurfaceFromFile((dir + "/" + truth.lv.file).c_str()));
  ASSERT_TRUE(meshRun->Update()) << meshRun->GetLastErrorMessage();

  const HeartPipeline& heart = logic->GetPipeline();
  const HeartPipeline& mesh = meshRun->GetPipeline();
  for (std::size_t a = 0; a < truth.arteries.size(); ++a)
  {
    const phantom::CenterlineScore s = phantom::ScoreCenterline(truth.arteries[a], Polylines(heart, int(a)));
    const phantom::CenterlineScore m = phantom::ScoreCenterline(truth.arteries[a], Polylines(mesh, int(a)));
    std::cout << GetParam().dir << " " << truth.arteries[a].name << ": mean d/r " << s.meanOverRadius << ", p95 d/r "
              << s.p95OverRadius << ", branches " << s.branchesFound << "/" << s.branchesTotal << " (mesh input: mean "
              << m.meanOverRadius << ", p95 " << m.p95OverRadius << ")" << std::endl;
    EXPECT_LE(s.meanOverRadius, GetParam().meanBound) << truth.arteries[a].name;
    EXPECT_LE(s.p95OverRadius, 0.30) << truth.arteries[a].name;
    EXPECT_EQ(s.branchesFound, s.branchesTotal) << truth.arteries[a].name;
  }
  const double lvRatio = heart.LV().volume / mesh.LV().volume;
  std::cout << GetParam().dir << ": LV volume " << heart.LV().volume << " mm3, mesh input " << mesh.LV().volume << " mm3 ("
            << 100 * (lvRatio - 1) << " %)" << std::endl;
  EXPECT_NEAR(lvRatio, 1.0, 0.03);
  const std::map<int, double> ours = TerritoryFractions(heart, truth), theirs = TerritoryFractions(mesh, truth);
  std::map<int, double> keys = ours;
  keys.insert(theirs.begin(), theirs.end());
  double worst = 0;
  for (const auto& [key, unused] : keys)
  {
    const double a = ours.count(key) ? ours.at(key) : 0.0, b = theirs.count(key) ? theirs.at(key) : 0.0;
    worst = std::max(worst, std::abs(a - b));
  }
  std::cout << GetParam().dir << ": territories per true branch differ from the mesh run's by at most " << 100 * worst
            << " % of the LV volume" << std::endl;
  EXPECT_LE(worst, 0.02);
}

// The cases and their grids are set in Testing/Cxx/CMakeLists.txt (the fixture phantom.labelmap.*).
INSTANTIATE_TEST_SUITE_P(Phantoms, LabelmapPhantom,
                         // The 0.10 r mean on every tree, the varied one too (side branches at 15-70
                         // degrees, pairs, 0.5 mm branches on 0.3 x 0.3 x 0.45 mm voxels), with the default 10
                         // smoothing iterations (with 20 its LCA was 0.12 r).
                         ::testing::Values(Case{"labelmap-seed1", "seg.nii.gz", 0.10}, Case{"labelmap-seed2", "seg.seg.nrrd", 0.10},
                                           Case{"labelmap-seed4", "seg.mha", 0.10}, Case{"labelmap-varied3", "seg.nrrd", 0.10}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.dir.substr(9) + "_" + info.param.format.substr(4);
                           std::replace(name.begin(), name.end(), '.', '_');
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

} // namespace
