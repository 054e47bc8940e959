// SPDX-License-Identifier: AGPL-3.0-or-later
// The MRML layer: the parameter node's WriteXML / ReadXMLAttributes / CopyContent over every property,
// its enum strings, and the Slicer scene folder on the phantom: what is saved loads back identically,
// and continuing from a saved scene with another delta_min gives the segments of a fresh run.
#include "HeartPipeline.h"
#include "MedialABCIO.h"
#include "PhantomTruth.h"
#include "ResultWriter.h"
#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkMRMLMedialABCParameterNode.h"
#include "vtkMRMLMedialABCScene.h"

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>
#include <fstream>
#include <sstream>

using namespace medialabc;
using Node = vtkMRMLMedialABCParameterNode;

namespace {

/// Every property and reference of a node set away from its default.
void SetEverything(Node* n)
{
  n->SetID("vtkMRMLScriptedModuleNode7");
  n->SetName("MedialABC \"test\" <&>");
  n->SetDeltaMinMode(Node::DeltaMinModeValue);
  n->SetDeltaMin(0.123456789012345);
  n->SetThetaMaxMode(Node::ThetaMaxModeDegrees);
  n->SetThetaMaxPercentile(97.5);
  n->SetThetaMaxDegrees(151.25);
  n->SetAssignment(Node::AssignmentPaper);
  n->PruneOff();
  n->RecenterOff();
  n->RepairOn();
  n->SetNoTerritorySegments({12, 3, 7, 3});
  n->AddNodeReferenceID(Node::ArteryModelRole(), "vtkMRMLModelNode1");
  n->AddNodeReferenceID(Node::ArteryModelRole(), "vtkMRMLModelNode2");
  n->AddNodeReferenceID(Node::ArteryRootsRole(), "vtkMRMLMarkupsFiducialNode1");
  n->AddNodeReferenceID(Node::ArteryRootsRole(), "vtkMRMLMarkupsFiducialNode2");
  n->SetNodeReferenceID(Node::LVModelRole(), "vtkMRMLModelNode3");
  n->SetNodeReferenceID(Node::ObstructionPointsRole(), "vtkMRMLMarkupsFiducialNode3");
  n->SetNodeReferenceID(Node::CenterlineModelRole(), "vtkMRMLModelNode4");
  n->SetNodeReferenceID(Node::ArteryTerritoriesModelRole(), "vtkMRMLModelNode5");
  n->SetNodeReferenceID(Node::LVTerritoriesModelRole(), "vtkMRMLModelNode6");
  n->AddNodeReferenceID(Node::AtRiskModelRole(), "vtkMRMLModelNode7");
  n->AddNodeReferenceID(Node::AtRiskModelRole(), "vtkMRMLModelNode8");
  n->SetNodeReferenceID(Node::SegmentTableRole(), "vtkMRMLTableNode1");
  n->SetNodeReferenceID(Node::AtRiskTableRole(), "vtkMRMLTableNode2");
  n->SetNodeReferenceID(Node::SegmentColorTableRole(), "vtkMRMLColorTableNode1");
}

std::vector<std::pair<std::string, std::vector<std::string>>> References(Node* n)
{
  std::vector<std::pair<std::string, std::vector<std::string>>> refs;
  for (const std::string& role : n->GetReferenceRoles())
  {
    refs.push_back({role, {}});
    for (int k = 0; k < n->GetNumberOfNodeReferences(role); ++k)
      refs.back().second.push_back(n->GetNthNodeReferenceID(role, k));
  }
  return refs;
}

void ExpectSameContent(Node* a, Node* b)
{
  EXPECT_EQ(a->GetDeltaMinMode(), b->GetDeltaMinMode());
  EXPECT_EQ(a->GetDeltaMin(), b->GetDeltaMin());
  EXPECT_EQ(a->GetThetaMaxMode(), b->GetThetaMaxMode());
  EXPECT_EQ(a->GetThetaMaxPercentile(), b->GetThetaMaxPercentile());
  EXPECT_EQ(a->GetThetaMaxDegrees(), b->GetThetaMaxDegrees());
  EXPECT_EQ(a->GetAssignment(), b->GetAssignment());
  EXPECT_EQ(a->GetPrune(), b->GetPrune());
  EXPECT_EQ(a->GetRecenter(), b->GetRecenter());
  EXPECT_EQ(a->GetRepair(), b->GetRepair());
  EXPECT_EQ(a->GetNoTerritorySegments(), b->GetNoTerritorySegments());
  EXPECT_EQ(References(a), References(b));
}

/// What a .mrml parser hands ReadXMLAttributes: the element's attributes, name, value, ..., nullptr.
void ReadBack(const std::string& xmlAttributes, Node* into)
{
  const std::string xml = "<ScriptedModule " + xmlAttributes + " />";
  vtkSmartPointer<vtkXMLDataElement> e;
  e.TakeReference(vtkXMLUtilities::ReadElementFromString(xml.c_str()));
  ASSERT_NE(e, nullptr) << xml;
  std::vector<std::string> strings;
  for (int i = 0; i < e->GetNumberOfAttributes(); ++i)
    strings.push_back(e->GetAttributeName(i)), strings.push_back(e->GetAttributeValue(i));
  std::vector<const char*> atts;
  for (const std::string& s : strings)
    atts.push_back(s.c_str());
  atts.push_back(nullptr);
  into->ReadXMLAttributes(atts.data());
}

std::string XML(Node* n)
{
  std::ostringstream s;
  n->WriteXML(s, 0);
  return s.str();
}

} // namespace

TEST(MRMLParameterNode, EnumStrings)
{
  for (int v = 0; v < Node::DeltaMinMode_Last; ++v)
    EXPECT_EQ(Node::GetDeltaMinModeFromString(Node::GetDeltaMinModeAsString(v)), v);
  for (int v = 0; v < Node::ThetaMaxMode_Last; ++v)
    EXPECT_EQ(Node::GetThetaMaxModeFromString(Node::GetThetaMaxModeAsString(v)), v);
  for (int v = 0; v < Node::Assignment_Last; ++v)
    EXPECT_EQ(Node::GetAssignmentFromString(Node::GetAssignmentAsString(v)), v);
  EXPECT_STREQ(Node::GetDeltaMinModeAsString(Node::DeltaMinModeAuto), "Auto");
  EXPECT_STREQ(Node::GetDeltaMinModeAsString(Node::DeltaMinModeValue), "Value");
  EXPECT_STREQ(Node::GetThetaMaxModeAsString(Node::ThetaMaxModePercentile), "Percentile");
  EXPECT_STREQ(Node::GetThetaMaxModeAsString(Node::ThetaMaxModeDegrees), "Degrees");
  EXPECT_STREQ(Node::GetAssignmentAsString(Node::AssignmentNearest), "Nearest");
  EXPECT_STREQ(Node::GetAssignmentAsString(Node::AssignmentPaper), "Paper");
  EXPECT_EQ(Node::GetDeltaMinModeAsString(Node::DeltaMinMode_Last), nullptr);
  EXPECT_EQ(Node::GetThetaMaxModeAsString(-1), nullptr);
  EXPECT_EQ(Node::GetAssignmentAsString(Node::Assignment_Last), nullptr);
  EXPECT_EQ(Node::GetDeltaMinModeFromString("auto"), -1);
  EXPECT_EQ(Node::GetThetaMaxModeFromString(""), -1);
  EXPECT_EQ(Node::GetAssignmentFromString(nullptr), -1);
}

TEST(MRMLParameterNode, WriteReadCopyEveryProperty)
{
  vtkNew<Node> original;
  SetEverything(original);
  vtkNew<Node> fresh;
  // Every property differs from a fresh node's, so equality below means it travelled.
  EXPECT_NE(fresh->GetDeltaMinMode(), original->GetDeltaMinMode());
  EXPECT_NE(fresh->GetDeltaMin(), original->GetDeltaMin());
  EXPECT_NE(fresh->GetThetaMaxMode(), original->GetThetaMaxMode());
  EXPECT_NE(fresh->GetThetaMaxPercentile(), original->GetThetaMaxPercentile());
  EXPECT_NE(fresh->GetThetaMaxDegrees(), original->GetThetaMaxDegrees());
  EXPECT_NE(fresh->GetAssignment(), original->GetAssignment());
  EXPECT_NE(fresh->GetPrune(), original->GetPrune());
  EXPECT_NE(fresh->GetRecenter(), original->GetRecenter());
  EXPECT_NE(fresh->GetRepair(), original->GetRepair());
  EXPECT_NE(fresh->GetNoTerritorySegments(), original->GetNoTerritorySegments());
  EXPECT_NE(References(fresh), References(original));
  EXPECT_EQ(original->GetNoTerritorySegments(), (std::vector<int>{3, 7, 12}));
  EXPECT_EQ(original->GetNumberOfNodeReferences(Node::ArteryModelRole()), 2);
  EXPECT_EQ(original->GetNthNodeReferenceID(Node::ArteryRootsRole(), 1), "vtkMRMLMarkupsFiducialNode2");

  const std::string xml = XML(original);
  EXPECT_NE(xml.find("ModuleName=\"MedialABC\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("references=\"arteryModel:vtkMRMLModelNode1 vtkMRMLModelNode2;"), std::string::npos) << xml;
  ReadBack(xml, fresh);
  ExpectSameContent(original, fresh);
  EXPECT_EQ(fresh->GetID(), original->GetID());
  EXPECT_EQ(fresh->GetName(), original->GetName());
  EXPECT_EQ(XML(fresh), xml);

  vtkNew<Node> copy;
  copy->CopyContent(original);
  ExpectSameContent(original, copy);
  EXPECT_NE(copy->GetID(), original->GetID()); // CopyContent leaves the identity alone

  // Back to the defaults: a node written with them reads back as a default node.
  vtkNew<Node> defaults;
  ReadBack(XML(defaults), original);
  ExpectSameContent(defaults, original);
}

TEST(MRMLParameterNode, References)
{
  vtkNew<Node> n;
  n->AddNodeReferenceID("arteryModel", "a");
  n->AddNodeReferenceID("arteryModel", "b");
  n->SetNthNodeReferenceID("arteryModel", 0, "c");
  EXPECT_EQ(n->GetNthNodeReferenceID("arteryModel", 0), "c");
  EXPECT_EQ(n->GetNthNodeReferenceID("arteryModel", 1), "b");
  EXPECT_EQ(n->GetNthNodeReferenceID("arteryModel", 2), "");
  n->SetNthNodeReferenceID("arteryModel", 0, "");
  EXPECT_EQ(n->GetNumberOfNodeReferences("arteryModel"), 1);
  EXPECT_EQ(n->GetNodeReferenceID("arteryModel"), "b");
  n->RemoveNodeReferenceIDs("arteryModel");
  EXPECT_TRUE(n->GetReferenceRoles().empty());
}

TEST(MRMLParameterNode, BadValuesAreRefused)
{
  for (const char* bad : {"parameter0=\"DeltaMin abc\"", "parameter0=\"DeltaMinMode Sometimes\"",
                          "parameter0=\"ThetaMaxMode percentile\"", "parameter0=\"Assignment Best\"",
                          "parameter0=\"Prune maybe\"", "parameter0=\"NoTerritorySegments 1 -2\"",
                          "parameter0=\"ThetaMaxDegrees nan\"", "parameter0=\"ThetaMaxDegrees 0\"",
                          "parameter0=\"ThetaMaxPercentile 100\"", "parameter0=\"DeltaMin -1\""})
  {
    vtkNew<Node> n;
    EXPECT_THROW(ReadBack(bad, n), Error) << bad;
  }
}

namespace {

std::string PhantomDir()
{
  const char* base = std::getenv("MEDIALABC_PHANTOM_DIR");
  return std::string(base ? base : "phantoms") + "/seed1";
}

std::string WorkDir(const std::string& name)
{
  // Per process: CTest runs each test of this suite as its own process, several at a time.
  const std::string dir =
    (std::filesystem::temp_directory_path() / ("medialabc-mrml-" + name + "-" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The phantom's inputs as the CLI reads them: STL meshes, each artery's root click, an LAD obstruction.
RunInputs PhantomInputs()
{
  const std::string dir = PhantomDir();
  const phantom::Truth truth = phantom::LoadTruth(dir + "/truth.json");
  RunInputs in;
  for (const phantom::ArteryTruth& a : truth.arteries)
    in.arteries.push_back({a.name, dir + "/" + a.file, ReadSurfaceMesh(dir + "/" + a.file), {a.rootClick}});
  in.hasLV = true;
  in.lvFile = dir + "/" + truth.lv.file;
  in.lv = ReadSurfaceMesh(in.lvFile);
  for (const phantom::Branch& b : truth.arteries[0].branches)
    if (b.name == "LAD")
      in.obstructions.push_back(b.points[b.points.size() / 3]);
  return in;
}

std::unique_ptr<HeartPipeline> RunPipeline(const RunInputs& in)
{
  auto heart = std::make_unique<HeartPipeline>();
  SetPipelineInputs(*heart, in);
  heart->Update();
  return heart;
}

void ExpectSameArrays(vtkFieldData* a, vtkFieldData* b, const std::string& what)
{
  ASSERT_EQ(a->GetNumberOfArrays(), b->GetNumberOfArrays()) << what;
  for (int i = 0; i < a->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* x = a->GetArray(i);
    ASSERT_NE(x, nullptr) << what;
    vtkDataArray* y = b->GetArray(x->GetName());
    ASSERT_NE(y, nullptr) << what << " " << x->GetName();
    ASSERT_EQ(x->GetNumberOfTuples(), y->GetNumberOfTuples()) << what << " " << x->GetName();
    ASSERT_EQ(x->GetNumberOfComponents(), y->GetNumberOfComponents());
    for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
        ASSERT_EQ(x->GetComponent(t, c), y->GetComponent(t, c)) << what << " " << x->GetName() << " tuple " << t;
  }
}

void ExpectSameDisplay(const MRMLDisplay& a, const MRMLDisplay& b, const std::string& what)
{
  EXPECT_EQ(a.color, b.color) << what;
  EXPECT_EQ(a.selectedColor, b.selectedColor) << what;
  EXPECT_EQ(a.opacity, b.opacity) << what;
  EXPECT_EQ(a.visibility, b.visibility) << what;
  EXPECT_EQ(a.visibility2D, b.visibility2D) << what;
  EXPECT_EQ(a.lineWidth, b.lineWidth) << what;
  EXPECT_EQ(a.scalarVisibility, b.scalarVisibility) << what;
  EXPECT_EQ(a.activeScalarName, b.activeScalarName) << what;
  EXPECT_EQ(a.activeAttributeLocation, b.activeAttributeLocation) << what;
  EXPECT_EQ(a.colorNodeID, b.colorNodeID) << what;
  EXPECT_EQ(a.scalarRangeFlag, b.scalarRangeFlag) << what;
  EXPECT_EQ(a.scalarRange, b.scalarRange) << what;
}

void ExpectSameScene(vtkMRMLMedialABCScene* a, vtkMRMLMedialABCScene* b)
{
  ASSERT_EQ(a->GetModels().size(), b->GetModels().size());
  for (std::size_t i = 0; i < a->GetModels().size(); ++i)
  {
    const MRMLModel &x = a->GetModels()[i], &y = b->GetModels()[i];
    const std::string what = "model " + x.id;
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.coordinateSystem, y.coordinateSystem) << what;
    ASSERT_EQ(x.polyData->GetNumberOfPoints(), y.polyData->GetNumberOfPoints()) << what;
    ASSERT_EQ(x.polyData->GetNumberOfCells(), y.polyData->GetNumberOfCells()) << what;
    EXPECT_EQ(x.polyData->GetNumberOfPolys(), y.polyData->GetNumberOfPolys()) << what;
    EXPECT_EQ(x.polyData->GetNumberOfLines(), y.polyData->GetNumberOfLines()) << what;
    for (vtkIdType p = 0; p < x.polyData->GetNumberOfPoints(); p += 97)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(x.polyData->GetPoint(p)[c], y.polyData->GetPoint(p)[c]) << what << " point " << p;
    ExpectSameArrays(x.polyData->GetPointData(), y.polyData->GetPointData(), what + " point data");
    ExpectSameArrays(x.polyData->GetCellData(), y.polyData->GetCellData(), what + " cell data");
    const char* ax = x.polyData->GetCellData()->GetScalars() ? x.polyData->GetCellData()->GetScalars()->GetName() : "";
    const char* ay = y.polyData->GetCellData()->GetScalars() ? y.polyData->GetCellData()->GetScalars()->GetName() : "";
    EXPECT_STREQ(ax, ay) << what << " active cell scalars";
    ExpectSameDisplay(x.display, y.display, what);
  }
  ASSERT_EQ(a->GetMarkupsNodes().size(), b->GetMarkupsNodes().size());
  for (std::size_t i = 0; i < a->GetMarkupsNodes().size(); ++i)
  {
    const MRMLMarkups &x = a->GetMarkupsNodes()[i], &y = b->GetMarkupsNodes()[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.points, y.points) << x.id;
    EXPECT_EQ(x.labels, y.labels) << x.id;
    EXPECT_EQ(x.coordinateSystem, y.coordinateSystem);
    EXPECT_EQ(x.locked, y.locked);
    EXPECT_EQ(x.glyphScale, y.glyphScale);
    ExpectSameDisplay(x.display, y.display, "markups " + x.id);
  }
  ASSERT_EQ(a->GetTables().size(), b->GetTables().size());
  for (std::size_t i = 0; i < a->GetTables().size(); ++i)
  {
    const MRMLTable &x = a->GetTables()[i], &y = b->GetTables()[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.name, y.name);
    ASSERT_EQ(x.table->GetNumberOfColumns(), y.table->GetNumberOfColumns()) << x.id;
    ASSERT_EQ(x.table->GetNumberOfRows(), y.table->GetNumberOfRows()) << x.id;
    for (vtkIdType c = 0; c < x.table->GetNumberOfColumns(); ++c)
    {
      EXPECT_STREQ(x.table->GetColumnName(c), y.table->GetColumnName(c));
      EXPECT_STREQ(x.table->GetColumn(c)->GetClassName(), y.table->GetColumn(c)->GetClassName());
      for (vtkIdType r = 0; r < x.table->GetNumberOfRows(); ++r)
        EXPECT_EQ(x.table->GetValue(r, c), y.table->GetValue(r, c)) << x.id << " " << x.table->GetColumnName(c) << " row " << r;
      for (const MRMLTable::Column& k : x.columns)
        if (k.name == x.table->GetColumnName(c))
        {
          const auto it = std::find_if(y.columns.begin(), y.columns.end(), [&](const auto& q) { return q.name == k.name; });
          ASSERT_NE(it, y.columns.end());
          EXPECT_EQ(it->unit, k.unit);
          EXPECT_EQ(it->description, k.description);
        }
    }
  }
  ASSERT_EQ(a->GetColorTables().size(), b->GetColorTables().size());
  for (std::size_t i = 0; i < a->GetColorTables().size(); ++i)
  {
    const MRMLColorTable &x = a->GetColorTables()[i], &y = b->GetColorTables()[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.name, y.name);
    ASSERT_EQ(x.entries.size(), y.entries.size());
    for (std::size_t k = 0; k < x.entries.size(); ++k)
    {
      EXPECT_EQ(x.entries[k].index, y.entries[k].index);
      EXPECT_EQ(x.entries[k].name, y.entries[k].name);
      EXPECT_EQ(x.entries[k].rgba, y.entries[k].rgba);
    }
  }
  ExpectSameContent(a->GetParameterNode(), b->GetParameterNode());
}

void ExpectSameSegments(const HeartPipeline& a, const HeartPipeline& b)
{
  const std::vector<SegmentRow> x = BuildSegmentRows(a), y = BuildSegmentRows(b);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t s = 0; s < x.size(); ++s)
  {
    EXPECT_EQ(x[s].segmentId, y[s].segmentId);
    EXPECT_EQ(x[s].arteryId, y[s].arteryId);
    EXPECT_EQ(x[s].parentSegmentId, y[s].parentSegmentId);
    EXPECT_EQ(x[s].lengthMm, y[s].lengthMm) << "segment " << s;
    EXPECT_EQ(x[s].meanRadiusMm, y[s].meanRadiusMm) << "segment " << s;
    EXPECT_EQ(x[s].arteryVolumeMm3, y[s].arteryVolumeMm3) << "segment " << s;
    EXPECT_EQ(x[s].territoryVolumeMm3, y[s].territoryVolumeMm3) << "segment " << s;
  }
}

class MRMLScene : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    inputs_ = new RunInputs(PhantomInputs());
    heart_ = RunPipeline(*inputs_).release();
    dir_ = new std::string(WorkDir("scene"));
    scene_ = vtkMRMLMedialABCScene::New();
    SetSceneInputs(scene_, *inputs_);
    SetSceneResults(scene_, *heart_, inputs_->obstructions);
    scene_->Write(*dir_);
  }
  static void TearDownTestSuite()
  {
    scene_->Delete();
    delete heart_;
    delete inputs_;
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static RunInputs* inputs_;
  static HeartPipeline* heart_;
  static std::string* dir_;
  static vtkMRMLMedialABCScene* scene_;
};
RunInputs* MRMLScene::inputs_ = nullptr;
HeartPipeline* MRMLScene::heart_ = nullptr;
std::string* MRMLScene::dir_ = nullptr;
vtkMRMLMedialABCScene* MRMLScene::scene_ = nullptr;

} // namespace

TEST_F(MRMLScene, HoldsInputsAndOutputs)
{
  Node* n = scene_->GetParameterNode();
  EXPECT_EQ(n->GetNumberOfNodeReferences(Node::ArteryModelRole()), 2);
  EXPECT_EQ(n->GetNumberOfNodeReferences(Node::ArteryRootsRole()), 2);
  EXPECT_EQ(n->GetNumberOfNodeReferences(Node::AtRiskModelRole()), 2);
  for (const char* role : {Node::LVModelRole(), Node::ObstructionPointsRole(), Node::CenterlineModelRole(),
                           Node::ArteryTerritoriesModelRole(), Node::LVTerritoriesModelRole(), Node::SegmentTableRole(),
                           Node::AtRiskTableRole(), Node::SegmentColorTableRole()})
    EXPECT_EQ(n->GetNumberOfNodeReferences(role), 1) << role;
  const MRMLModel* centerline = scene_->GetModel(n->GetNodeReferenceID(Node::CenterlineModelRole()));
  ASSERT_NE(centerline, nullptr);
  EXPECT_EQ(centerline->polyData->GetNumberOfLines(), vtkIdType(heart_->Forest().segmentEnd.size()));
  const MRMLColorTable* colors = scene_->GetColorTable(n->GetNodeReferenceID(Node::SegmentColorTableRole()));
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->NumberOfColors(), 2 * int(heart_->Forest().segmentEnd.size()) + 2);
  EXPECT_EQ(centerline->display.colorNodeID, colors->id);

  // The at-risk table's union row is the index's answer, and the myocardium model marks exactly the
  // LV faces whose tets lie downstream.
  const MRMLTable* risk = scene_->GetTable(n->GetNodeReferenceID(Node::AtRiskTableRole()));
  ASSERT_NE(risk, nullptr);
  const AtRisk q = heart_->Index().Query(inputs_->obstructions[0]);
  const vtkIdType last = risk->table->GetNumberOfRows() - 1;
  EXPECT_EQ(risk->table->GetValueByName(last, "AtRiskVolume_mm3").ToDouble(), q.volumeMm3);
  EXPECT_GT(q.fraction, 0.01);
  const MRMLModel* myocardium = scene_->GetModel(n->GetNthNodeReferenceID(Node::AtRiskModelRole(), 0));
  ASSERT_NE(myocardium, nullptr);
  vtkDataArray* flag = myocardium->polyData->GetCellData()->GetArray("AtRisk");
  ASSERT_NE(flag, nullptr);
  const LVResult& lv = heart_->LV();
  ASSERT_EQ(flag->GetNumberOfTuples(), vtkIdType(lv.surface.triangles.size()));
  double area = 0, total = 0;
  int wrong = 0;
  for (vtkIdType f = 0; f < flag->GetNumberOfTuples(); ++f)
  {
    const auto& t = lv.surface.triangles[f];
    const auto& P = lv.surface.points;
    const double a = 0.5 * Norm(Cross(P[t[1]] - P[t[0]], P[t[2]] - P[t[0]]));
    total += a;
    area += flag->GetTuple1(f) * a;
    // downstream: the face's tet belongs to a node below the obstruction's node (the index's own test)
    const int tet = lv.faceTet[f];
    bool below = false;
    for (int v : q.nodes)
      below = below || (tet >= 0 && heart_->Index().Below(v, lv.tetNode[tet]));
    wrong += (flag->GetTuple1(f) != 0) != below;
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(area, 0.0);
  EXPECT_LT(area, total);
}

TEST_F(MRMLScene, SavedSceneLoadsBackIdentically)
{
  vtkNew<vtkMRMLMedialABCScene> loaded;
  loaded->Read(*dir_);
  ExpectSameScene(scene_, loaded);
  // The loaded inputs are the inputs.
  const RunInputs in = GetSceneInputs(loaded);
  ASSERT_EQ(in.arteries.size(), inputs_->arteries.size());
  for (std::size_t a = 0; a < in.arteries.size(); ++a)
  {
    EXPECT_EQ(in.arteries[a].mesh.points, inputs_->arteries[a].mesh.points);
    EXPECT_EQ(in.arteries[a].mesh.triangles, inputs_->arteries[a].mesh.triangles);
    EXPECT_EQ(in.arteries[a].roots, inputs_->arteries[a].roots);
  }
  EXPECT_EQ(in.lv.points, inputs_->lv.points);
  EXPECT_EQ(in.lv.triangles, inputs_->lv.triangles);
  EXPECT_EQ(in.obstructions, inputs_->obstructions);
  // Saving the loaded scene again writes the same Scene.mrml.
  const std::string again = WorkDir("scene-again");
  loaded->Write(again);
  std::ifstream f1(*dir_ + "/Scene.mrml"), f2(again + "/Scene.mrml");
  std::stringstream s1, s2;
  s1 << f1.rdbuf(), s2 << f2.rdbuf();
  EXPECT_EQ(s1.str(), s2.str());
  std::filesystem::remove_all(again);
}

TEST_F(MRMLScene, ModelsCarrySpaceAndActiveScalarsForSlicer)
{
  std::ifstream mrml(*dir_ + "/Scene.mrml");
  std::stringstream text;
  text << mrml.rdbuf();
  for (const char* tag : {"<Model\n", "<ModelDisplay\n", "<ModelStorage\n", "<MarkupsFiducial\n", "<MarkupsJsonStorage\n",
                          "<Table\n", "<TableStorage\n", "<ColorTable\n", "<ColorTableStorage\n", "<ScriptedModule\n"})
    EXPECT_NE(text.str().find(tag), std::string::npos) << tag;
  // The file itself says its frame and which array to colour by.
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((*dir_ + "/Data/MedialABC_artery_territories.vtp").c_str());
  reader->Update();
  auto* space = vtkStringArray::SafeDownCast(reader->GetOutput()->GetFieldData()->GetAbstractArray("SPACE"));
  ASSERT_NE(space, nullptr);
  EXPECT_EQ(space->GetValue(0), "LPS");
  ASSERT_NE(reader->GetOutput()->GetCellData()->GetScalars(), nullptr);
  EXPECT_STREQ(reader->GetOutput()->GetCellData()->GetScalars()->GetName(), "SegmentId");
  vtkNew<vtkMRMLMedialABCScene> loaded;
  loaded->Read(*dir_);
  const std::string territories = loaded->GetParameterNode()->GetNodeReferenceID(Node::ArteryTerritoriesModelRole());
  const MRMLModel* m = loaded->GetModel(territories);
  ASSERT_NE(m, nullptr);
  ASSERT_NE(m->polyData->GetCellData()->GetScalars(), nullptr);
  EXPECT_STREQ(m->polyData->GetCellData()->GetScalars()->GetName(), "SegmentId");
  EXPECT_EQ(m->display.activeScalarName, "SegmentId");
  EXPECT_EQ(m->display.activeAttributeLocation, "cell");
  EXPECT_EQ(m->display.scalarRangeFlag, "UseColorNode");
}

TEST_F(MRMLScene, ContinuingWithAnotherDeltaMinEqualsAFreshRun)
{
  vtkNew<vtkMRMLMedialABCScene> loaded;
  loaded->Read(*dir_);
  const double deltaMin = 2.0; // mm; the saved run used auto (the mean delta_i, ~55 mm on this phantom)
  ASSERT_NE(heart_->Artery(0).Result().deltaMin, deltaMin);
  RunInputs continued = GetSceneInputs(loaded);
  continued.common.deltaMin = deltaMin;
  RunInputs fresh = *inputs_;
  fresh.common.deltaMin = deltaMin;
  const std::unique_ptr<HeartPipeline> a = RunPipeline(continued), b = RunPipeline(fresh);
  EXPECT_EQ(a->Artery(0).Result().deltaMin, deltaMin);
  ExpectSameSegments(*a, *b);
  for (int k = 0; k < a->ArteryCount(); ++k)
    EXPECT_EQ(a->Artery(k).Result().axis.parent, b->Artery(k).Result().axis.parent) << "artery " << k;
  // and the threshold did change the axis (hair shaving kept more nodes)
  EXPECT_GT(a->Artery(0).Result().axis.Size(), heart_->Artery(0).Result().axis.Size());
}

TEST_F(MRMLScene, BrokenScenesAreRefusedWithOneLine)
{
  const std::string dir = WorkDir("broken");
  vtkNew<vtkMRMLMedialABCScene> s;
  EXPECT_THROW(s->Read(dir), Error); // no Scene.mrml
  std::filesystem::copy(*dir_, dir, std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(dir + "/Data/MedialABC_centerline.vtp");
  try
  {
    s->Read(dir);
    ADD_FAILURE() << "a scene with a missing file loaded";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("MedialABC_centerline.vtp"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/Scene.mrml") << "<MRML><Model id=\"x\"";
  EXPECT_THROW(s->Read(dir), Error);
  std::filesystem::remove_all(dir);
}
