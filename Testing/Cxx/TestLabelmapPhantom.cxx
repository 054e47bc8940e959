// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 16's acceptance test: the phantom of seed 1 rasterized (VTK's polydata stencil, an inside test
// independent of the labelmap reader) into one labelmap, labels 1 = LCA, 2 = RCA, 3 = LV, 0.4 mm voxels
// on a grid turned 25 degrees about (1, 1, 1), written as NRRD (LPS) and as NIfTI (RAS); then the
// pipeline run from it through the logic's labelmap inputs, against truth.json and the mesh-input run.
// Voxels inside an artery and the LV are the artery's (the arteries lie on the LV's surface).
#include "HeartPipeline.h"
#include "PhantomTruth.h"
#include "vtkSlicerMedialABCLogic.h"

#include <gtest/gtest.h>
#include <vtkImageStencilData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataToImageStencil.h>
#include <vtkSTLReader.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

using namespace medialabc;

namespace {

constexpr double kVoxel = 0.4; // mm

std::string PhantomDir()
{
  const char* base = std::getenv("MEDIALABC_PHANTOM_DIR");
  return std::string(base ? base : "phantoms") + "/seed1";
}

using Matrix = std::array<std::array<double, 3>, 3>;

/// The rotation by `degrees` about the unit vector (1, 1, 1) / sqrt(3) (Rodrigues).
Matrix Rotation(double degrees)
{
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a), u = 1 / std::sqrt(3.0);
  const std::array<double, 3> n{u, u, u};
  Matrix r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = (i == j ? c : 0) + (1 - c) * n[i] * n[j];
  r[0][1] -= s * n[2], r[0][2] += s * n[1];
  r[1][0] += s * n[2], r[1][2] -= s * n[0];
  r[2][0] -= s * n[1], r[2][1] += s * n[0];
  return r;
}

/// The phantom as one labelmap: voxel (i, j, k) is centred at LPS origin + R (kVoxel (i, j, k)).
struct Raster
{
  std::array<int, 3> dims{};
  std::array<double, 3> origin{}; // LPS mm
  Matrix rotation{};
  std::vector<std::uint8_t> labels; // i fastest
};

/// `mesh` in the grid's frame (R^T p).
vtkSmartPointer<vtkPolyData> InGridFrame(vtkPolyData* mesh, const Matrix& r)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(mesh);
  vtkPoints* points = out->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3], q[3];
    points->GetPoint(p, x);
    for (int i = 0; i < 3; ++i)
      q[i] = r[0][i] * x[0] + r[1][i] * x[1] + r[2][i] * x[2];
    points->SetPoint(p, q);
  }
  return out;
}

Raster Rasterize(const std::string& dir, double degrees)
{
  Raster raster;
  raster.rotation = Rotation(degrees);
  const Matrix& r = raster.rotation;
  std::vector<vtkSmartPointer<vtkPolyData>> meshes; // lca, rca, lv = labels 1, 2, 3
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const char* name : {"lca.stl", "rca.stl", "lv.stl"})
  {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName((dir + "/" + name).c_str());
    reader->Update();
    meshes.push_back(InGridFrame(reader->GetOutput(), r));
    double b[6];
    meshes.back()->GetBounds(b);
    for (int i = 0; i < 3; ++i)
      lo[i] = std::min(lo[i], b[2 * i]), hi[i] = std::max(hi[i], b[2 * i + 1]);
  }
  double start[3]; // the first voxel centre in the grid's frame, 3 voxels of background around
  for (int i = 0; i < 3; ++i)
  {
    start[i] = std::floor(lo[i] / kVoxel) * kVoxel - 3 * kVoxel;
    raster.dims[i] = int(std::ceil((hi[i] - start[i]) / kVoxel)) + 4;
  }
  for (int i = 0; i < 3; ++i)
    raster.origin[i] = r[i][0] * start[0] + r[i][1] * start[1] + r[i][2] * start[2];
  const std::array<int, 3>& n = raster.dims;
  raster.labels.assign(std::size_t(n[0]) * n[1] * n[2], 0);
  for (int m : {2, 0, 1}) // the LV first: an artery's voxels stay the artery's
  {
    vtkNew<vtkPolyDataToImageStencil> stencil;
    stencil->SetInputData(meshes[m]);
    stencil->SetOutputOrigin(start);
    stencil->SetOutputSpacing(kVoxel, kVoxel, kVoxel);
    stencil->SetOutputWholeExtent(0, n[0] - 1, 0, n[1] - 1, 0, n[2] - 1);
    stencil->Update();
    vtkImageStencilData* data = stencil->GetOutput();
    const std::uint8_t label = std::uint8_t(m + 1);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
      {
        int iter = 0, r1 = 0, r2 = 0;
        while (data->GetNextExtent(r1, r2, 0, n[0] - 1, j, k, iter))
          for (int i = r1; i <= r2; ++i)
            raster.labels[(std::size_t(k) * n[1] + j) * n[0] + i] = label;
      }
  }
  return raster;
}

void WriteNrrd(const Raster& raster, const std::string& path)
{
  const Matrix& r = raster.rotation;
  std::ofstream out(path, std::ios::binary);
  out.precision(17);
  out << "NRRD0004\ntype: uint8\ndimension: 3\nspace: left-posterior-superior\nsizes: " << raster.dims[0] << " "
      << raster.dims[1] << " " << raster.dims[2] << "\nspace directions:";
  for (int c = 0; c < 3; ++c)
    out << " (" << kVoxel * r[0][c] << "," << kVoxel * r[1][c] << "," << kVoxel * r[2][c] << ")";
  out << "\nkinds: domain domain domain\nendian: little\nencoding: raw\nspace origin: (" << raster.origin[0] << ","
      << raster.origin[1] << "," << raster.origin[2] << ")\n\n";
  out.write(reinterpret_cast<const char*>(raster.labels.data()), std::streamsize(raster.labels.size()));
}

/// NIfTI-1 (.nii), sform only, in RAS: the LPS matrix with its first two rows negated.
void WriteNifti(const Raster& raster, const std::string& path)
{
  const Matrix& r = raster.rotation;
  char h[352] = {};
  auto put = [&](int offset, auto value) { std::memcpy(h + offset, &value, sizeof(value)); };
  put(0, std::int32_t(348));
  const std::int16_t dim[8] = {3, std::int16_t(raster.dims[0]), std::int16_t(raster.dims[1]), std::int16_t(raster.dims[2]), 1, 1, 1, 1};
  std::memcpy(h + 40, dim, sizeof(dim));
  put(70, std::int16_t(2)); // uint8
  put(72, std::int16_t(8));
  const float pixdim[8] = {1, float(kVoxel), float(kVoxel), float(kVoxel), 1, 1, 1, 1};
  std::memcpy(h + 76, pixdim, sizeof(pixdim));
  put(108, 352.0f);
  put(112, 1.0f); // scl_slope
  put(254, std::int16_t(1)); // sform_code: scanner
  for (int row = 0; row < 3; ++row)
  {
    const double sign = row < 2 ? -1 : 1;
    float srow[4];
    for (int c = 0; c < 3; ++c)
      srow[c] = float(sign * kVoxel * r[row][c]);
    srow[3] = float(sign * raster.origin[row]);
    std::memcpy(h + 280 + 16 * row, srow, sizeof(srow));
  }
  std::memcpy(h + 344, "n+1\0", 4);
  std::ofstream out(path, std::ios::binary);
  out.write(h, sizeof(h));
  out.write(reinterpret_cast<const char*>(raster.labels.data()), std::streamsize(raster.labels.size()));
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

class LabelmapPhantom : public ::testing::TestWithParam<std::string>
{
protected:
  static void SetUpTestSuite()
  {
    dir = PhantomDir();
    truth = phantom::LoadTruth(dir + "/truth.json");
    work = std::filesystem::absolute("labelmap-phantom").string();
    std::filesystem::create_directories(work);
    const auto t0 = std::chrono::steady_clock::now();
    const Raster raster = Rasterize(dir, 25.0);
    WriteNrrd(raster, work + "/seed1.nrrd");
    WriteNifti(raster, work + "/seed1.nii");
    std::cout << "rasterized seed 1: " << raster.dims[0] << " x " << raster.dims[1] << " x " << raster.dims[2]
              << " voxels of " << kVoxel << " mm in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s" << std::endl;
    meshRun = vtkSmartPointer<vtkSlicerMedialABCLogic>::New();
    for (const phantom::ArteryTruth& a : truth.arteries)
    {
      const int k = meshRun->AddArteryFromFile((dir + "/" + a.file).c_str());
      ASSERT_GE(k, 0) << meshRun->GetLastErrorMessage();
      meshRun->AddRootPoint(k, a.rootClick[0], a.rootClick[1], a.rootClick[2]);
    }
    ASSERT_TRUE(meshRun->SetLVSurfaceFromFile((dir + "/" + truth.lv.file).c_str()));
    ASSERT_TRUE(meshRun->Update()) << meshRun->GetLastErrorMessage();
  }
  static void TearDownTestSuite() { meshRun = nullptr; }

  static std::string dir, work;
  static phantom::Truth truth;
  static vtkSmartPointer<vtkSlicerMedialABCLogic> meshRun;
};

std::string LabelmapPhantom::dir, LabelmapPhantom::work;
phantom::Truth LabelmapPhantom::truth;
vtkSmartPointer<vtkSlicerMedialABCLogic> LabelmapPhantom::meshRun;

TEST_P(LabelmapPhantom, MatchesTruthAndTheMeshRun)
{
  const std::string file = work + "/" + GetParam();
  vtkNew<vtkSlicerMedialABCLogic> logic;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t a = 0; a < truth.arteries.size(); ++a)
  {
    const int k = logic->AddArteryFromLabelmap(file.c_str(), std::to_string(a + 1).c_str());
    ASSERT_EQ(k, int(a)) << logic->GetLastErrorMessage();
    const phantom::Point& root = truth.arteries[a].rootClick;
    ASSERT_TRUE(logic->AddRootPoint(k, root[0], root[1], root[2]));
  }
  ASSERT_TRUE(logic->SetLVSurfaceFromLabelmap(file.c_str(), "3")) << logic->GetLastErrorMessage();
  const double meshing = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(logic->Update()) << logic->GetLastErrorMessage();
  std::cout << GetParam() << ": meshes in " << meshing << " s, run in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s" << std::endl;

  const HeartPipeline& heart = logic->GetPipeline();
  const HeartPipeline& mesh = meshRun->GetPipeline();
  for (std::size_t a = 0; a < truth.arteries.size(); ++a)
  {
    const phantom::CenterlineScore s = phantom::ScoreCenterline(truth.arteries[a], Polylines(heart, int(a)));
    const phantom::CenterlineScore m = phantom::ScoreCenterline(truth.arteries[a], Polylines(mesh, int(a)));
    std::cout << GetParam() << " " << truth.arteries[a].name << ": mean d/r " << s.meanOverRadius << ", p95 d/r "
              << s.p95OverRadius << ", branches " << s.branchesFound << "/" << s.branchesTotal << " (mesh input: mean "
              << m.meanOverRadius << ", p95 " << m.p95OverRadius << ")" << std::endl;
    EXPECT_LE(s.meanOverRadius, 0.10) << truth.arteries[a].name;
    EXPECT_LE(s.p95OverRadius, 0.30) << truth.arteries[a].name;
    EXPECT_EQ(s.branchesFound, s.branchesTotal) << truth.arteries[a].name;
  }
  const double lvRatio = heart.LV().volume / mesh.LV().volume;
  std::cout << GetParam() << ": LV volume " << heart.LV().volume << " mm3, mesh input " << mesh.LV().volume << " mm3 ("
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
  std::cout << GetParam() << ": territories per true branch differ from the mesh run's by at most " << 100 * worst
            << " % of the LV volume" << std::endl;
  EXPECT_LE(worst, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Formats, LabelmapPhantom, ::testing::Values("seed1.nrrd", "seed1.nii"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param == "seed1.nrrd" ? std::string("NrrdLPS") : std::string("NiftiRAS");
                         });

} // namespace
