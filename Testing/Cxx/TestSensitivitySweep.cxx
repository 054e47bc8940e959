// SPDX-License-Identifier: AGPL-3.0-or-later
// SweepSensitivity (Logic/SensitivitySweep) on the phantom of seed 1: each row equals a fresh core run at
// that setting, the grid is as documented, and the logic holds its own results afterwards.
#include "HeartPipeline.h"
#include "MedialABCIO.h"
#include "PhantomTruth.h"
#include "SensitivitySweep.h"
#include "vtkSlicerMedialABCLogic.h"

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkTable.h>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace medialabc;

namespace {

std::string Seed1()
{
  const char* base = std::getenv("MEDIALABC_PHANTOM_DIR");
  return std::string(base ? base : "phantoms") + "/seed1";
}

/// The logic run on seed 1's arteries (rooted at their root clicks) and LV.
void RunSeed1(vtkSlicerMedialABCLogic* logic, const phantom::Truth& truth)
{
  const std::string dir = Seed1();
  for (const phantom::ArteryTruth& a : truth.arteries)
  {
    const int k = logic->AddArteryFromFile((dir + "/" + a.file).c_str());
    ASSERT_GE(k, 0) << logic->GetLastErrorMessage();
    logic->AddRootPoint(k, a.rootClick[0], a.rootClick[1], a.rootClick[2]);
  }
  ASSERT_TRUE(logic->SetLVSurfaceFromFile((dir + "/" + truth.lv.file).c_str()));
  ASSERT_TRUE(logic->Update()) << logic->GetLastErrorMessage();
}

/// Two obstructions: 30 % along the LAD and 50 % along the RCA trunk.
std::vector<Vec3> Obstructions(const phantom::Truth& truth)
{
  std::vector<Vec3> points;
  for (const auto& [artery, name, at] : {std::tuple{0, "LAD", 0.3}, std::tuple{1, "RCA", 0.5}})
    for (const phantom::Branch& b : truth.arteries[artery].branches)
      if (b.name == name)
        points.push_back(b.points[std::size_t(at * double(b.points.size() - 1))]);
  return points;
}

TEST(SensitivitySweep, EachSettingEqualsAFreshRunAndTheLogicKeepsItsOwn)
{
  const std::string dir = Seed1();
  const phantom::Truth truth = phantom::LoadTruth(Seed1() + "/truth.json");
  vtkNew<vtkSlicerMedialABCLogic> logic;
  ASSERT_NO_FATAL_FAILURE(RunSeed1(logic, truth));
  const std::vector<Vec3> obstructions = Obstructions(truth);
  ASSERT_EQ(obstructions.size(), 2u);
  const AtRiskSummary before = logic->GetPipeline().Index().QueryAll(obstructions);
  const double ownDelta0 = logic->GetDeltaMinUsed(0), ownTheta1 = logic->GetThetaMaxUsed(1);

  SensitivityGrid grid;
  grid.deltaMinScales = {0.5, 1.0}; // the run's own (1, 95) is in the grid: not repeated
  grid.thetaMaxPercentiles = {95, 99};
  const std::vector<SensitivitySetting> settings = SweepSensitivity(*logic, obstructions, grid);
  ASSERT_EQ(settings.size(), 4u); // the run's own first, then the 2 x 2 grid without it
  EXPECT_TRUE(settings[0].chosen);
  EXPECT_EQ(settings[0].deltaMinScale, 1.0);
  EXPECT_EQ(settings[0].thetaMaxPercentile, 95.0);
  for (int k = 0; k < 2; ++k)
    EXPECT_DOUBLE_EQ(settings[0].atRiskMm3[k], before.single[k].volumeMm3);

  // The logic holds its own results again.
  EXPECT_DOUBLE_EQ(logic->GetDeltaMinUsed(0), ownDelta0);
  EXPECT_DOUBLE_EQ(logic->GetThetaMaxUsed(1), ownTheta1);
  const AtRiskSummary after = logic->GetPipeline().Index().QueryAll(obstructions);
  EXPECT_DOUBLE_EQ(after.single[0].volumeMm3, before.single[0].volumeMm3);
  EXPECT_DOUBLE_EQ(after.single[1].volumeMm3, before.single[1].volumeMm3);

  // Every other row against a fresh core run with each artery's delta_min given explicitly.
  double lastTheta = 0;
  for (std::size_t r = 1; r < settings.size(); ++r)
  {
    const SensitivitySetting& s = settings[r];
    SCOPED_TRACE("delta_min x " + std::to_string(s.deltaMinScale) + ", percentile " + std::to_string(s.thetaMaxPercentile));
    EXPECT_FALSE(s.chosen);
    EXPECT_FALSE(s.deltaMinScale == 1.0 && s.thetaMaxPercentile == 95.0);
    HeartPipeline fresh;
    for (std::size_t a = 0; a < truth.arteries.size(); ++a)
    {
      const phantom::ArteryTruth& t = truth.arteries[a];
      EXPECT_DOUBLE_EQ(s.deltaMinMm[a], s.deltaMinScale * settings[0].deltaMinMm[a]);
      ArteryParameters p;
      p.rootPoints = {t.rootClick};
      p.deltaMin = s.deltaMinMm[a];
      p.thetaMaxPercentile = s.thetaMaxPercentile;
      fresh.AddArtery(t.name, dir + "/" + t.file, ReadSurfaceMesh(dir + "/" + t.file)).SetParameters(p);
    }
    fresh.SetLV(dir + "/" + truth.lv.file, ReadSurfaceMesh(dir + "/" + truth.lv.file));
    fresh.Update();
    EXPECT_EQ(s.segments, int(fresh.Forest().segmentEnd.size()));
    const AtRiskSummary q = fresh.Index().QueryAll(obstructions);
    for (int k = 0; k < 2; ++k)
    {
      EXPECT_NEAR(s.atRiskMm3[k], q.single[k].volumeMm3, 1e-6 * fresh.LV().volume) << "obstruction " << k;
      EXPECT_NEAR(s.atRiskFraction[k], q.single[k].fraction, 1e-9) << "obstruction " << k;
    }
    if (r > 1 && settings[r - 1].deltaMinScale == s.deltaMinScale) // within one scale, theta_max grows with its percentile
    {
      EXPECT_GT(s.thetaMaxDegrees[0], lastTheta);
    }
    lastTheta = s.thetaMaxDegrees[0];
  }

  const std::string range = SensitivityRange(settings, 0);
  EXPECT_EQ(range.find(" mL, "), 4u) << range;
  vtkSmartPointer<vtkTable> table = SensitivityTable(settings);
  EXPECT_EQ(table->GetNumberOfRows(), 4);
  EXPECT_EQ(table->GetNumberOfColumns(), 3 + 2 * 2 + 1 + 2 * 2);
  EXPECT_EQ(table->GetValueByName(0, "Chosen").ToInt(), 1);
  EXPECT_DOUBLE_EQ(table->GetValueByName(3, "AtRisk_mm3_2").ToDouble(), settings[3].atRiskMm3[1]);
}

// The logic keeps its last sweep until the next Update(): GetSensitivityRange() and WriteResults() give it
// (summary.json's "sensitivity" and sensitivity.tsv, as `run --sensitivity` writes them).
TEST(SensitivitySweep, TheLogicWritesItsLastSweepUntilTheNextUpdate)
{
  const phantom::Truth truth = phantom::LoadTruth(Seed1() + "/truth.json");
  vtkNew<vtkSlicerMedialABCLogic> logic;
  ASSERT_NO_FATAL_FAILURE(RunSeed1(logic, truth));
  EXPECT_STREQ(logic->GetSensitivityRange(0), "");
  const std::vector<Vec3> obstructions = Obstructions(truth);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : obstructions)
    points->InsertNextPoint(p.data());
  vtkTable* table = logic->ComputeSensitivity(points);
  ASSERT_NE(table, nullptr) << logic->GetLastErrorMessage();
  ASSERT_EQ(logic->GetSensitivitySweep().size(), std::size_t(table->GetNumberOfRows()));
  EXPECT_EQ(std::string(logic->GetSensitivityRange(1)), SensitivityRange(logic->GetSensitivitySweep(), 1));
  EXPECT_STREQ(logic->GetSensitivityRange(2), ""); // no third point

  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("medialabc-sweep-" + std::to_string(getpid()));
  std::filesystem::remove_all(out);
  ASSERT_TRUE(logic->WriteResults((out / "swept").c_str())) << logic->GetLastErrorMessage();
  std::ifstream in(out / "swept" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_TRUE(summary.contains("sensitivity"));
  EXPECT_EQ(summary["sensitivity"]["settings"].get<int>(), int(table->GetNumberOfRows()));
  EXPECT_EQ(summary["sensitivity"]["at_risk"][1].get<std::string>(), logic->GetSensitivityRange(1));
  EXPECT_EQ(summary["sensitivity"]["obstructions_lps"][0][2].get<double>(), obstructions[0][2]);
  EXPECT_TRUE(std::filesystem::exists(out / "swept" / "sensitivity.tsv"));

  logic->SetDeltaMin(logic->GetDeltaMinUsed(0) * 1.2); // new results: the sweep was of the old ones
  ASSERT_TRUE(logic->Update()) << logic->GetLastErrorMessage();
  EXPECT_STREQ(logic->GetSensitivityRange(0), "");
  EXPECT_TRUE(logic->GetSensitivitySweep().empty());
  ASSERT_TRUE(logic->WriteResults((out / "later").c_str())) << logic->GetLastErrorMessage();
  std::ifstream later(out / "later" / "summary.json");
  EXPECT_FALSE(nlohmann::json::parse(later).contains("sensitivity"));
  EXPECT_FALSE(std::filesystem::exists(out / "later" / "sensitivity.tsv"));
  std::filesystem::remove_all(out);
}

TEST(SensitivitySweep, RefusesWithoutObstructionsOrResults)
{
  vtkNew<vtkSlicerMedialABCLogic> logic;
  vtkNew<vtkPoints> none;
  EXPECT_EQ(logic->ComputeSensitivity(none), nullptr);
  EXPECT_NE(std::string(logic->GetLastErrorMessage()).find("no results"), std::string::npos) << logic->GetLastErrorMessage();
}

} // namespace
