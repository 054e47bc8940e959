// SPDX-License-Identifier: AGPL-3.0-or-later
// vtkSlicerMedialABCLogic against the core it delegates to: the same segments and territory volumes as a
// HeartPipeline run on the same phantom, the stage cache seen through the facade (a new delta_min re-runs
// from `shave`, a new theta_max from `straighten`), queries, the result folder, and bad input returning
// false with the core's one-line message.
#include "HeartPipeline.h"
#include "MedialABCIO.h"
#include "PhantomTruth.h"
#include "ResultReader.h"
#include "ResultWriter.h"
#include "vtkSlicerMedialABCLogic.h"

#include <gtest/gtest.h>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

using namespace medialabc;

namespace {

std::string PhantomDir(int seed)
{
  const char* base = std::getenv("MEDIALABC_PHANTOM_DIR");
  return std::string(base ? base : "phantoms") + "/seed" + std::to_string(seed);
}

vtkSmartPointer<vtkPolyData> ToPolyData(const SurfaceMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : mesh.points)
    points->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : mesh.triangles)
  {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

const phantom::Branch& Named(const phantom::ArteryTruth& artery, const std::string& name)
{
  for (const phantom::Branch& b : artery.branches)
    if (b.name == name)
      return b;
  throw std::runtime_error("no branch " + name);
}

/// The phantom run once through the core and once through the facade (files read by the facade).
class LogicFacade : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    dir = PhantomDir(1);
    truth = phantom::LoadTruth(dir + "/truth.json");
    core = std::make_unique<HeartPipeline>();
    for (const phantom::ArteryTruth& a : truth.arteries)
    {
      ArteryParameters p;
      p.rootPoints = {a.rootClick};
      core->AddArtery(a.name, dir + "/" + a.file, ReadSurfaceMesh(dir + "/" + a.file)).SetParameters(p);
    }
    core->SetLV(dir + "/" + truth.lv.file, ReadSurfaceMesh(dir + "/" + truth.lv.file));
    core->Update();

    logic = vtkSmartPointer<vtkSlicerMedialABCLogic>::New();
    for (const phantom::ArteryTruth& a : truth.arteries)
    {
      const int k = logic->AddArteryFromFile((dir + "/" + a.file).c_str());
      ASSERT_GE(k, 0) << logic->GetLastErrorMessage();
      ASSERT_TRUE(logic->AddRootPoint(k, a.rootClick[0], a.rootClick[1], a.rootClick[2]));
    }
    ASSERT_TRUE(logic->SetLVSurfaceFromFile((dir + "/" + truth.lv.file).c_str())) << logic->GetLastErrorMessage();
    ASSERT_TRUE(logic->Update()) << logic->GetLastErrorMessage();
  }
  static void TearDownTestSuite()
  {
    logic = nullptr;
    core.reset();
  }

  static void ExpectSameAsCore(vtkSlicerMedialABCLogic* l)
  {
    ASSERT_EQ(l->GetNumberOfArteries(), core->ArteryCount());
    for (int a = 0; a < core->ArteryCount(); ++a)
    {
      EXPECT_EQ(l->GetNumberOfSegments(a), core->Artery(a).Result().segments.Count());
      EXPECT_DOUBLE_EQ(l->GetDeltaMinUsed(a), core->Artery(a).Result().deltaMin);
      EXPECT_DOUBLE_EQ(l->GetThetaMaxUsed(a), core->Artery(a).Result().thetaMax);
    }
    const std::vector<SegmentRow> rows = BuildSegmentRows(*core);
    vtkTable* table = l->GetSegmentTable();
    ASSERT_NE(table, nullptr);
    ASSERT_EQ(table->GetNumberOfRows(), vtkIdType(rows.size()));
    EXPECT_EQ(table->GetNumberOfColumns(), 9);
    double fraction = 0;
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      const vtkIdType row = vtkIdType(i);
      EXPECT_EQ(table->GetValueByName(row, "SegmentId").ToInt(), rows[i].segmentId);
      EXPECT_EQ(table->GetValueByName(row, "ArteryId").ToInt(), rows[i].arteryId);
      EXPECT_EQ(table->GetValueByName(row, "ParentSegmentId").ToInt(), rows[i].parentSegmentId);
      EXPECT_NEAR(table->GetValueByName(row, "Length_mm").ToDouble(), rows[i].lengthMm, 1e-9);
      EXPECT_NEAR(table->GetValueByName(row, "TerritoryVolume_mm3").ToDouble(), rows[i].territoryVolumeMm3,
                  1e-9 * core->LV().volume);
      fraction += table->GetValueByName(row, "TerritoryFraction").ToDouble();
    }
    EXPECT_NEAR(fraction, 1.0, 1e-9);
    EXPECT_NEAR(l->GetLVVolume(), core->LV().volume, 1e-9 * core->LV().volume);
    ASSERT_NE(l->GetCenterline(), nullptr);
    EXPECT_EQ(l->GetCenterline()->GetNumberOfLines(), vtkIdType(rows.size()));
    EXPECT_EQ(l->GetLVTets()->GetNumberOfCells(), vtkIdType(core->LV().tets.tets.size()));
    EXPECT_NE(l->GetLVTets()->GetCellData()->GetArray("SegmentId"), nullptr);
    EXPECT_NE(l->GetArterySurfaces()->GetCellData()->GetArray("ArteryId"), nullptr);
    EXPECT_NE(l->GetLVSurface()->GetCellData()->GetArray("SegmentId"), nullptr);
  }

  static std::string dir;
  static phantom::Truth truth;
  static std::unique_ptr<HeartPipeline> core;
  static vtkSmartPointer<vtkSlicerMedialABCLogic> logic;
};

std::string LogicFacade::dir;
phantom::Truth LogicFacade::truth;
std::unique_ptr<HeartPipeline> LogicFacade::core;
vtkSmartPointer<vtkSlicerMedialABCLogic> LogicFacade::logic;

} // namespace

TEST_F(LogicFacade, SameSegmentsAndTerritoriesAsTheCore)
{
  ExpectSameAsCore(logic);
}

TEST_F(LogicFacade, PolyDataInputGivesTheSameAsFiles)
{
  vtkNew<vtkSlicerMedialABCLogic> fromPolyData;
  for (int a = 0; a < core->ArteryCount(); ++a)
  {
    const std::string file = dir + "/" + truth.arteries[a].file;
    const int k = fromPolyData->AddArtery(ToPolyData(ReadSurfaceMesh(file)), file.c_str());
    ASSERT_EQ(k, a) << fromPolyData->GetLastErrorMessage();
    const Vec3& root = truth.arteries[a].rootClick;
    fromPolyData->AddRootPoint(k, root[0], root[1], root[2]);
  }
  ASSERT_TRUE(fromPolyData->SetLVSurface(ToPolyData(ReadSurfaceMesh(dir + "/" + truth.lv.file))));
  ASSERT_TRUE(fromPolyData->Update()) << fromPolyData->GetLastErrorMessage();
  ExpectSameAsCore(fromPolyData);
}

TEST_F(LogicFacade, BulkArraysDescribeTheAxis)
{
  for (int a = 0; a < logic->GetNumberOfArteries(); ++a)
  {
    const ArteryResult& r = core->Artery(a).Result();
    vtkNew<vtkPoints> positions;
    vtkNew<vtkDoubleArray> radii;
    vtkNew<vtkIntArray> parents, segments, ids;
    ASSERT_TRUE(logic->GetAxisNodePositions(a, positions));
    ASSERT_TRUE(logic->GetAxisNodeRadii(a, radii));
    ASSERT_TRUE(logic->GetAxisNodeParents(a, parents));
    ASSERT_TRUE(logic->GetAxisNodeSegments(a, segments));
    ASSERT_TRUE(logic->GetAxisNodeIds(a, ids));
    ASSERT_EQ(positions->GetNumberOfPoints(), vtkIdType(r.axis.Size()));
    ASSERT_EQ(radii->GetNumberOfValues(), positions->GetNumberOfPoints());
    int roots = 0;
    for (vtkIdType i = 0; i < parents->GetNumberOfValues(); ++i)
    {
      const int n = ids->GetValue(i);
      EXPECT_DOUBLE_EQ(radii->GetValue(i), r.radius[n]);
      const int p = parents->GetValue(i);
      roots += p < 0;
      if (p >= 0)
      {
        EXPECT_EQ(ids->GetValue(p), r.axis.parent[n]);
      }
      EXPECT_GE(segments->GetValue(i), logic->GetFirstSegmentId(a));
      EXPECT_LT(segments->GetValue(i), logic->GetFirstSegmentId(a) + logic->GetNumberOfSegments(a));
    }
    EXPECT_EQ(roots, 1);
    vtkNew<vtkDoubleArray> deltas, angles;
    ASSERT_TRUE(logic->GetDeltaProfile(a, deltas));
    ASSERT_TRUE(logic->GetNodalAngles(a, angles));
    EXPECT_EQ(deltas->GetNumberOfValues(), vtkIdType(r.contributions.delta.size()));
    EXPECT_EQ(angles->GetNumberOfValues(), vtkIdType(r.nodalAngles.degrees.size()));
    EXPECT_GT(angles->GetNumberOfValues(), 0);
  }
  vtkNew<vtkDoubleArray> none;
  EXPECT_FALSE(logic->GetAxisNodeRadii(7, none));
}

TEST_F(LogicFacade, QueryAnswersLikeTheTerritoryIndexAndTheResultFolder)
{
  const phantom::Branch& lad = Named(truth.arteries[0], "LAD");
  const Vec3 proximal = lad.points[lad.points.size() * 3 / 10], distal = lad.points[lad.points.size() * 7 / 10];
  vtkNew<vtkPoints> one;
  one->InsertNextPoint(proximal.data());
  ASSERT_TRUE(logic->Query(one)) << logic->GetLastErrorMessage();
  const AtRisk expected = core->Index().Query(proximal);
  EXPECT_NEAR(logic->GetAtRiskVolume(), expected.volumeMm3, 1e-9 * expected.volumeMm3);
  EXPECT_NEAR(logic->GetAtRiskFraction(), expected.fraction, 1e-12);
  EXPECT_EQ(logic->GetObstructionSegment(0), expected.segments[0]);
  vtkNew<vtkIntArray> downstream;
  ASSERT_TRUE(logic->GetAtRiskSegments(downstream));
  EXPECT_EQ(downstream->GetNumberOfValues(), vtkIdType(expected.downstreamSegments.size()));

  // The surface and the tets mark the same myocardium; the tets' volume is the answer.
  vtkPolyData* surface = logic->GetAtRiskSurface();
  ASSERT_NE(surface, nullptr);
  vtkDataArray* faceRisk = surface->GetCellData()->GetArray("AtRisk");
  ASSERT_NE(faceRisk, nullptr);
  EXPECT_EQ(faceRisk->GetNumberOfTuples(), surface->GetNumberOfCells());
  EXPECT_GT(faceRisk->GetRange()[1], 0.5);
  vtkUnstructuredGrid* tets = logic->GetAtRiskTets();
  ASSERT_NE(tets, nullptr);
  vtkDataArray* tetRisk = tets->GetCellData()->GetArray("AtRisk");
  ASSERT_NE(tetRisk, nullptr);
  double volume = 0;
  for (vtkIdType t = 0; t < tets->GetNumberOfCells(); ++t)
    volume += tetRisk->GetTuple1(t) > 0.5 ? core->LV().tetVolume[t] : 0.0;
  EXPECT_NEAR(volume, expected.volumeMm3, 1e-9 * expected.volumeMm3);

  // Proximal and distal together: the union is the proximal answer; the distal alone is smaller.
  vtkNew<vtkPoints> two;
  two->InsertNextPoint(proximal.data());
  two->InsertNextPoint(distal.data());
  ASSERT_TRUE(logic->Query(two));
  EXPECT_EQ(logic->GetNumberOfObstructions(), 2);
  EXPECT_DOUBLE_EQ(logic->GetAtRiskVolume(), expected.volumeMm3);
  EXPECT_LT(logic->GetObstructionAtRiskVolume(1), logic->GetObstructionAtRiskVolume(0));

  // The result folder is the one `medialabc run` writes, and answers the same.
  const std::string out = ::testing::TempDir() + "/medialabc-facade-result";
  std::filesystem::remove_all(out);
  ASSERT_TRUE(logic->WriteResults(out.c_str())) << logic->GetLastErrorMessage();
  for (const char* f : {"centerline.vtp", "arteries.vtp", "lv_territories.vtu", "lv_territories.vtp", "segments.tsv",
                        "segments.schema.tsv", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  const SavedResult saved = ReadSavedResult(out);
  EXPECT_NEAR(saved.index->Query(proximal).volumeMm3, expected.volumeMm3, 1e-9 * expected.volumeMm3);
  std::filesystem::remove_all(out);
}

TEST_F(LogicFacade, ThresholdChangesRunOnlyTheLaterStages)
{
  vtkNew<vtkSlicerMedialABCLogic> l;
  for (const phantom::ArteryTruth& a : truth.arteries)
  {
    const int k = l->AddArteryFromFile((dir + "/" + a.file).c_str());
    l->AddRootPoint(k, a.rootClick[0], a.rootClick[1], a.rootClick[2]);
  }
  l->SetLVSurfaceFromFile((dir + "/" + truth.lv.file).c_str());
  ASSERT_TRUE(l->Update()) << l->GetLastErrorMessage();
  const int arteries = l->GetNumberOfArteries();
  std::vector<int> segmentsBefore;
  std::vector<long long> straightenedBefore;
  for (int a = 0; a < arteries; ++a)
  {
    EXPECT_TRUE(l->GetStageRecomputed(a, "cdt"));
    segmentsBefore.push_back(l->GetNumberOfSegments(a));
    straightenedBefore.push_back(l->GetStageSize(a, "straighten"));
  }
  EXPECT_TRUE(l->GetStageRecomputed(-1, "tets-lv"));

  // A larger delta_min: from `shave` on, and never more segments.
  double larger = 0;
  for (int a = 0; a < arteries; ++a)
    larger = std::max(larger, 2 * l->GetDeltaMinUsed(a));
  l->SetDeltaMin(larger);
  ASSERT_TRUE(l->Update()) << l->GetLastErrorMessage();
  for (int a = 0; a < arteries; ++a)
  {
    for (int s = 0; s < vtkSlicerMedialABCLogic::GetNumberOfStages(); ++s)
    {
      const std::string stage = vtkSlicerMedialABCLogic::GetStageName(s);
      const bool later = s >= int(Stage::Shave);
      EXPECT_EQ(l->GetStageRecomputed(a, stage.c_str()), later) << "artery " << a << " stage " << stage;
    }
    EXPECT_DOUBLE_EQ(l->GetDeltaMinUsed(a), larger);
    EXPECT_LE(l->GetNumberOfSegments(a), segmentsBefore[a]);
  }
  EXPECT_FALSE(l->GetStageRecomputed(-1, "check"));
  EXPECT_FALSE(l->GetStageRecomputed(-1, "tets-lv"));
  EXPECT_TRUE(l->GetStageRecomputed(-1, "segment-lv"));

  // Back to auto delta_min, then a smaller theta_max: from `straighten` on, never more nodes kept.
  l->SetDeltaMinAuto();
  ASSERT_TRUE(l->Update());
  l->SetThetaMaxPercentile(60);
  ASSERT_TRUE(l->Update()) << l->GetLastErrorMessage();
  for (int a = 0; a < arteries; ++a)
  {
    EXPECT_FALSE(l->GetStageRecomputed(a, "shave"));
    EXPECT_FALSE(l->GetStageRecomputed(a, "graph"));
    EXPECT_TRUE(l->GetStageRecomputed(a, "straighten"));
    EXPECT_TRUE(l->GetStageRecomputed(a, "segment-artery"));
    EXPECT_LE(l->GetStageSize(a, "straighten"), straightenedBefore[a]);
  }
  // Unchanged parameters: nothing runs.
  ASSERT_TRUE(l->Update());
  for (int a = 0; a < arteries; ++a)
    for (int s = 0; s < vtkSlicerMedialABCLogic::GetNumberOfStages(); ++s)
      EXPECT_FALSE(l->GetStageRecomputed(a, vtkSlicerMedialABCLogic::GetStageName(s)));
  EXPECT_EQ(l->GetStageMilliseconds(0, "no-such-stage"), -1.0);
}

TEST_F(LogicFacade, UpdateReportsEachStageAndCancelResumes)
{
  // The entry point every caller uses: Update() names each stage before it runs, Cancel() stops it
  // there, and the next Update() goes on to the same result as an uninterrupted run.
  vtkNew<vtkSlicerMedialABCLogic> l;
  for (const phantom::ArteryTruth& a : truth.arteries)
  {
    const int k = l->AddArteryFromFile((dir + "/" + a.file).c_str());
    l->AddRootPoint(k, a.rootClick[0], a.rootClick[1], a.rootClick[2]);
  }
  l->SetLVSurfaceFromFile((dir + "/" + truth.lv.file).c_str());
  std::mutex mutex;
  std::vector<std::pair<int, std::string>> heard;
  vtkSlicerMedialABCLogic* self = l;
  l->SetProgressFunction([&](int artery, const char* stage) {
    std::lock_guard<std::mutex> lock(mutex);
    heard.emplace_back(artery, stage);
    if (artery == 0 && std::string(stage) == "shave")
      self->Cancel();
  });
  EXPECT_FALSE(l->Update());
  EXPECT_TRUE(l->GetLastUpdateCancelled());
  EXPECT_FALSE(l->HasResults());
  EXPECT_EQ(l->GetCenterline(), nullptr);
  for (const char* stage : {"check", "cdt", "graph", "forward", "backward", "outrageous", "shave"})
    EXPECT_NE(std::find(heard.begin(), heard.end(), std::make_pair(0, std::string(stage))), heard.end()) << stage;

  heard.clear();
  l->SetProgressFunction({});
  ASSERT_TRUE(l->Update()) << l->GetLastErrorMessage();
  EXPECT_FALSE(l->GetLastUpdateCancelled());
  EXPECT_TRUE(heard.empty());
  EXPECT_FALSE(l->GetStageRecomputed(0, "cdt")); // kept from the cancelled run
  ExpectSameAsCore(l);
}

TEST_F(LogicFacade, ProgressEventsComeOnTheCallingThreadAndAnObserverCanCancel)
{
  // VTK observers (and so Python callbacks) hear every stage on the thread that called Update(), though
  // the LV's stages run on a thread of their own; cancelling from one stops the run before the stage it
  // announced, which the next Update() then runs first.
  vtkNew<vtkSlicerMedialABCLogic> l;
  for (const phantom::ArteryTruth& a : truth.arteries)
  {
    const int k = l->AddArteryFromFile((dir + "/" + a.file).c_str());
    l->AddRootPoint(k, a.rootClick[0], a.rootClick[1], a.rootClick[2]);
  }
  l->SetLVSurfaceFromFile((dir + "/" + truth.lv.file).c_str());
  struct Heard
  {
    std::vector<std::pair<int, std::string>> stages;
    std::vector<double> fractions;
    bool otherThread = false;
    std::thread::id caller = std::this_thread::get_id();
    std::pair<int, std::string> cancelAt{-2, ""};
  } heard;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&heard);
  observer->SetCallback([](vtkObject* caller, unsigned long, void* client, void* call) {
    auto* h = static_cast<Heard*>(client);
    auto* logic = static_cast<vtkSlicerMedialABCLogic*>(caller);
    h->otherThread = h->otherThread || std::this_thread::get_id() != h->caller;
    h->stages.emplace_back(logic->GetProgressArtery(), logic->GetProgressStage());
    h->fractions.push_back(*static_cast<double*>(call));
    EXPECT_EQ(*static_cast<double*>(call), logic->GetProgress());
    if (h->stages.back() == h->cancelAt)
      logic->Cancel();
  });
  l->AddObserver(vtkCommand::ProgressEvent, observer);

  heard.cancelAt = {1, "shave"};
  EXPECT_FALSE(l->Update());
  EXPECT_TRUE(l->GetLastUpdateCancelled());
  EXPECT_FALSE(heard.otherThread);
  EXPECT_EQ(heard.stages.back(), heard.cancelAt);
  for (const char* stage : {"check", "tets-lv"})
    EXPECT_NE(std::find(heard.stages.begin(), heard.stages.end(), std::make_pair(-1, std::string(stage))),
              heard.stages.end()) << stage;
  for (int s = 0; s < vtkSlicerMedialABCLogic::GetNumberOfStages(); ++s)
    EXPECT_NE(std::find(heard.stages.begin(), heard.stages.end(),
                        std::make_pair(0, std::string(vtkSlicerMedialABCLogic::GetStageName(s)))),
              heard.stages.end()) << s;
  EXPECT_TRUE(std::is_sorted(heard.fractions.begin(), heard.fractions.end()));
  EXPECT_GE(heard.fractions.front(), 0.0);
  EXPECT_LT(heard.fractions.back(), 1.0);
  EXPECT_EQ(l->GetProgressArtery(), -1); // outside Update()
  EXPECT_STREQ(l->GetProgressStage(), "");

  heard = Heard();
  ASSERT_TRUE(l->Update()) << l->GetLastErrorMessage();
  ASSERT_FALSE(heard.stages.empty());
  EXPECT_EQ(heard.stages.front(), std::make_pair(1, std::string("shave"))); // the stage cancelled before it ran
  EXPECT_EQ(heard.stages.back(), std::make_pair(-1, std::string("segment-lv")));
  EXPECT_FALSE(heard.otherThread);
  ExpectSameAsCore(l);
}

TEST_F(LogicFacade, UpdateFromAnObserverIsRefused)
{
  vtkNew<vtkSlicerMedialABCLogic> l;
  const phantom::ArteryTruth& a = truth.arteries.front();
  const int k = l->AddArteryFromFile((dir + "/" + a.file).c_str());
  l->AddRootPoint(k, a.rootClick[0], a.rootClick[1], a.rootClick[2]);
  std::string inner;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&inner);
  observer->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* logic = static_cast<vtkSlicerMedialABCLogic*>(caller);
    if (static_cast<std::string*>(client)->empty() && !logic->Update())
      *static_cast<std::string*>(client) = logic->GetLastErrorMessage();
  });
  l->AddObserver(vtkCommand::ProgressEvent, observer);
  EXPECT_TRUE(l->Update()) << l->GetLastErrorMessage();
  EXPECT_EQ(inner, "Update() is already running");
}

TEST_F(LogicFacade, AProgressFunctionThatThrowsStopsTheRunWithItsMessage)
{
  vtkNew<vtkSlicerMedialABCLogic> l;
  const phantom::ArteryTruth& a = truth.arteries.front();
  const int k = l->AddArteryFromFile((dir + "/" + a.file).c_str());
  l->AddRootPoint(k, a.rootClick[0], a.rootClick[1], a.rootClick[2]);
  std::vector<std::string> heard;
  l->SetProgressFunction([&](int, const char* stage) {
    heard.emplace_back(stage);
    if (heard.back() == "graph")
      throw Error("the progress display failed");
  });
  EXPECT_FALSE(l->Update());
  EXPECT_STREQ(l->GetLastErrorMessage(), "the progress display failed");
  EXPECT_FALSE(l->GetLastUpdateCancelled());
  EXPECT_EQ(heard, (std::vector<std::string>{"check", "cdt", "graph"})); // nothing ran after it
  EXPECT_FALSE(l->GetStageRecomputed(k, "graph"));
  l->SetProgressFunction({});
  ASSERT_TRUE(l->Update()) << l->GetLastErrorMessage();
  EXPECT_TRUE(l->GetStageRecomputed(k, "graph"));
  EXPECT_FALSE(l->GetStageRecomputed(k, "cdt")); // kept
}

TEST_F(LogicFacade, BadInputReturnsFalseWithTheCoreMessage)
{
  const std::string lca = dir + "/" + truth.arteries[0].file;
  {
    vtkNew<vtkSlicerMedialABCLogic> l;
    EXPECT_FALSE(l->Update());
    EXPECT_STREQ(l->GetLastErrorMessage(), "no artery surface given");
    EXPECT_EQ(l->AddArteryFromFile((dir + "/missing.stl").c_str()), -1);
    EXPECT_NE(std::string(l->GetLastErrorMessage()).find("missing.stl"), std::string::npos) << l->GetLastErrorMessage();
    EXPECT_EQ(l->AddArtery(nullptr, "empty"), -1);
    EXPECT_STREQ(l->GetLastErrorMessage(), "empty: not a mesh (no polygons)");
    EXPECT_FALSE(l->AddRootPoint(3, 0, 0, 0));
  }
  {
    // A root far away: the core's message, naming the file; no outputs.
    vtkNew<vtkSlicerMedialABCLogic> l;
    const int k = l->AddArteryFromFile(lca.c_str());
    ASSERT_EQ(k, 0);
    l->AddRootPoint(k, 500, 500, 500);
    EXPECT_FALSE(l->Update());
    const std::string message = l->GetLastErrorMessage();
    EXPECT_EQ(message.rfind(lca + ": root point (500, 500, 500) is ", 0), 0u) << message;
    EXPECT_NE(message.find("mm from the artery"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_FALSE(l->HasResults());
    EXPECT_EQ(l->GetCenterline(), nullptr);
    EXPECT_EQ(l->GetSegmentTable(), nullptr);
    EXPECT_FALSE(l->WriteResults((::testing::TempDir() + "/medialabc-facade-none").c_str()));
    EXPECT_FALSE(std::filesystem::exists(::testing::TempDir() + "/medialabc-facade-none"));
    // Fixing the root recovers.
    l->RemoveAllRootPoints(k);
    const Vec3& root = truth.arteries[0].rootClick;
    l->AddRootPoint(k, root[0], root[1], root[2]);
    EXPECT_TRUE(l->Update()) << l->GetLastErrorMessage();
    EXPECT_STREQ(l->GetLastErrorMessage(), "");
    // No LV: no query.
    vtkNew<vtkPoints> p;
    p->InsertNextPoint(root.data());
    EXPECT_FALSE(l->Query(p));
    EXPECT_STREQ(l->GetLastErrorMessage(), "obstruction queries need an LV surface");
    // Thresholds out of range.
    l->SetDeltaMin(-1);
    EXPECT_FALSE(l->Update());
    EXPECT_STREQ(l->GetLastErrorMessage(), "delta_min must be auto or a length >= 0 mm, got -1");
    l->SetDeltaMinAuto();
    l->SetThetaMaxDegrees(200);
    EXPECT_FALSE(l->Update());
    EXPECT_STREQ(l->GetLastErrorMessage(), "theta_max must lie in (0, 180] degrees, got 200");
  }
  {
    // An open surface: one triangle is not watertight.
    vtkNew<vtkSlicerMedialABCLogic> l;
    SurfaceMesh triangle;
    triangle.points = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
    triangle.triangles = {{0, 1, 2}};
    const int k = l->AddArtery(ToPolyData(triangle), "triangle.vtp");
    ASSERT_EQ(k, 0);
    l->AddRootPoint(k, 1, 1, 0);
    EXPECT_FALSE(l->Update());
    EXPECT_EQ(std::string(l->GetLastErrorMessage()).rfind("triangle.vtp: ", 0), 0u) << l->GetLastErrorMessage();
  }
  {
    // An obstruction far from every artery.
    vtkNew<vtkPoints> far;
    far->InsertNextPoint(500, 500, 500);
    EXPECT_FALSE(logic->Query(far));
    EXPECT_NE(std::string(logic->GetLastErrorMessage()).find("mm"), std::string::npos) << logic->GetLastErrorMessage();
    EXPECT_EQ(logic->GetAtRiskSurface(), nullptr);
  }
  EXPECT_EQ(vtkSlicerMedialABCLogic::GetAssignmentFromString("paper"), vtkSlicerMedialABCLogic::AssignmentPaper);
  EXPECT_EQ(vtkSlicerMedialABCLogic::GetAssignmentFromString("nearest"), vtkSlicerMedialABCLogic::AssignmentNearest);
  EXPECT_EQ(vtkSlicerMedialABCLogic::GetAssignmentFromString("closest"), -1);
  EXPECT_STREQ(vtkSlicerMedialABCLogic::GetAssignmentAsString(vtkSlicerMedialABCLogic::AssignmentPaper), "paper");
}

TEST_F(LogicFacade, StaticMedialAxisOnRawVTKData)
{
  const std::string lca = dir + "/" + truth.arteries[0].file;
  vtkNew<vtkPoints> roots;
  roots->InsertNextPoint(truth.arteries[0].rootClick.data());
  vtkNew<vtkPolyData> centerline;
  ASSERT_TRUE(vtkSlicerMedialABCLogic::ComputeMedialAxis(ToPolyData(ReadSurfaceMesh(lca)), roots, centerline));
  EXPECT_EQ(centerline->GetNumberOfLines(), vtkIdType(core->Artery(0).Result().segments.Count()));
  EXPECT_NE(centerline->GetPointData()->GetArray("Radius"), nullptr);
}
