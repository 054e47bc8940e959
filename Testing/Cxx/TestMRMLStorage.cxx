// SPDX-License-Identifier: AGPL-3.0-or-later
// The MRML storages one by one, on small hand-made nodes: each format writes what it reads back, and
// a malformed file is refused with one line naming it (a medialabc::Error).
#include "vtkMRMLMedialABCColorTableStorage.h"
#include "vtkMRMLMedialABCMarkupsJsonStorage.h"
#include "vtkMRMLMedialABCModelStorage.h"
#include "vtkMRMLMedialABCSceneStorage.h"
#include "vtkMRMLMedialABCStorageText.h"
#include "vtkMRMLMedialABCTableStorage.h"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <functional>
#include <unistd.h>

using namespace medialabc;
using namespace medialabc::mrml;
namespace fs = std::filesystem;

namespace {

/// A fresh folder per test and process (CTest runs each test of this suite as its own process).
class MRMLStorage : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = (fs::temp_directory_path() / ("medialabc-storage-" + test + "-" + std::to_string(getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_;
};

/// `read` throws a medialabc::Error of one line that holds `expected` (the file's name, the problem).
void ExpectRefused(const std::function<void()>& read, const std::string& expected)
{
  try
  {
    read();
    ADD_FAILURE() << "no error; expected one with '" << expected << "'";
  }
  catch (const Error& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find(expected), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

/// Two triangles in RAS with an active cell array SegmentId and a stale SPACE tag of the caller's.
MRMLModel TwoTriangles()
{
  vtkNew<vtkPoints> points;
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{1.25, 1.5, -0.125}})
    points->InsertNextPoint(p[0], p[1], p[2]);
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = {0, 1, 2}, b[3] = {1, 3, 2};
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  vtkNew<vtkIntArray> segment;
  segment->SetName("SegmentId");
  segment->InsertNextValue(4);
  segment->InsertNextValue(7);
  vtkNew<vtkStringArray> space;
  space->SetName("SPACE");
  space->InsertNextValue("LPS");
  MRMLModel m;
  m.polyData = vtkSmartPointer<vtkPolyData>::New();
  m.polyData->SetPoints(points);
  m.polyData->SetPolys(polys);
  m.polyData->GetCellData()->SetScalars(segment);
  m.polyData->GetFieldData()->AddArray(space);
  m.coordinateSystem = "RAS";
  return m;
}

} // namespace

TEST_F(MRMLStorage, TextFilesRoundTripAndMissingOnesAreNamed)
{
  const std::string text = "a\tb\r\nno final newline \xc3\xa9";
  WriteText(Path("t.txt"), text);
  EXPECT_EQ(ReadText(Path("t.txt")), text);
  ExpectRefused([&] { ReadText(Path("missing.txt")); }, Path("missing.txt") + ": no such file");
  ExpectRefused([&] { ReadText(dir_); }, dir_ + ": is not a regular file");
  ExpectRefused([&] { WriteText(Path("no-folder/t.txt"), text); }, Path("no-folder/t.txt") + ": could not be written");
}

TEST_F(MRMLStorage, ModelRoundTripKeepsFrameAndScalarsAndLeavesTheCallersData)
{
  const MRMLModel m = TwoTriangles();
  WriteModelFile(m, Path("m.vtp"));
  // the caller's SPACE array is its own: still there, still LPS
  auto* own = vtkStringArray::SafeDownCast(m.polyData->GetFieldData()->GetAbstractArray("SPACE"));
  ASSERT_NE(own, nullptr);
  EXPECT_EQ(own->GetValue(0), "LPS");

  const MRMLModel back = ReadModelFile(Path("m.vtp"), "LPS");
  EXPECT_EQ(back.coordinateSystem, "RAS"); // from the file's tag, not the default
  EXPECT_EQ(back.polyData->GetFieldData()->GetAbstractArray("SPACE"), nullptr);
  ASSERT_EQ(back.polyData->GetNumberOfPoints(), 4);
  ASSERT_EQ(back.polyData->GetNumberOfPolys(), 2);
  for (vtkIdType p = 0; p < 4; ++p)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(back.polyData->GetPoint(p)[c], m.polyData->GetPoint(p)[c]);
  vtkDataArray* scalars = back.polyData->GetCellData()->GetScalars();
  ASSERT_NE(scalars, nullptr);
  EXPECT_STREQ(scalars->GetName(), "SegmentId");
  EXPECT_EQ(scalars->GetTuple1(1), 7);
  EXPECT_TRUE(back.id.empty() && back.name.empty());
}

TEST_F(MRMLStorage, ModelWithoutATagTakesTheStorageNodesFrame)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(TwoTriangles().polyData);
  writer->GetInput()->GetFieldData()->RemoveArray("SPACE");
  writer->SetFileName(Path("plain.vtp").c_str());
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_EQ(ReadModelFile(Path("plain.vtp"), "RAS").coordinateSystem, "RAS");
  EXPECT_EQ(ReadModelFile(Path("plain.vtp"), "LPS").coordinateSystem, "LPS");
}

TEST_F(MRMLStorage, MalformedModelsAreRefused)
{
  ExpectRefused([&] { ReadModelFile(Path("missing.vtp"), "LPS"); }, Path("missing.vtp") + ": no such file");
  WriteText(Path("text.vtp"), "solid not a vtp\n");
  ExpectRefused([&] { ReadModelFile(Path("text.vtp"), "LPS"); }, Path("text.vtp") + ": not a VTK XML PolyData file");
  MRMLModel m = TwoTriangles();
  m.coordinateSystem = "IJK";
  WriteModelFile(m, Path("ijk.vtp"));
  ExpectRefused([&] { ReadModelFile(Path("ijk.vtp"), "LPS"); }, Path("ijk.vtp") + ": SPACE must be LPS or RAS, got 'IJK'");
  // without a tag the storage node's frame is checked the same way
  m.polyData->GetFieldData()->RemoveArray("SPACE");
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(m.polyData);
  writer->SetFileName(Path("plain.vtp").c_str());
  ASSERT_EQ(writer->Write(), 1);
  ExpectRefused([&] { ReadModelFile(Path("plain.vtp"), "XYZ"); }, Path("plain.vtp") + ": SPACE must be LPS or RAS, got 'XYZ'");
}

TEST_F(MRMLStorage, MarkupsRoundTrip)
{
  MRMLMarkups m;
  m.name = "Roots";
  m.points = {{1.5, -2.25, 3.0}, {0.1, 0.2, 0.30000000000000004}};
  m.labels = {"LCA root"}; // the second point gets Slicer's NAME-K
  m.coordinateSystem = "RAS";
  m.locked = true;
  m.display.visibility = false;
  m.display.opacity = 0.25;
  m.display.color = {0.1, 0.2, 0.3};
  m.display.selectedColor = {0.9, 0.8, 0.7};
  m.glyphScale = 1.75;
  WriteMarkupsJsonFile(m, Path("r.mrk.json"));
  const std::string text = ReadText(Path("r.mrk.json"));
  EXPECT_EQ(text.rfind("{\n    \"@schema\": \"https://raw.githubusercontent.com/slicer/slicer/", 0), 0u) << text.substr(0, 80);
  EXPECT_EQ(text.back(), '\n');

  const MRMLMarkups back = ReadMarkupsJsonFile(Path("r.mrk.json"));
  EXPECT_EQ(back.points, m.points);
  EXPECT_EQ(back.labels, (std::vector<std::string>{"LCA root", "Roots-2"}));
  EXPECT_EQ(back.coordinateSystem, "RAS");
  EXPECT_TRUE(back.locked);
  EXPECT_FALSE(back.display.visibility);
  EXPECT_EQ(back.display.opacity, 0.25);
  EXPECT_EQ(back.display.color, m.display.color);
  EXPECT_EQ(back.display.selectedColor, m.display.selectedColor);
  EXPECT_EQ(back.glyphScale, 1.75);
  EXPECT_TRUE(back.id.empty() && back.name.empty());
}

TEST_F(MRMLStorage, MalformedMarkupsAreRefused)
{
  WriteText(Path("cut.mrk.json"), "{\"markups\": [{\"type\": \"Fiducial\", ");
  ExpectRefused([&] { ReadMarkupsJsonFile(Path("cut.mrk.json")); }, Path("cut.mrk.json") + ": not a markups file");
  WriteText(Path("line.mrk.json"), R"({"markups": [{"type": "Line", "controlPoints": []}]})");
  ExpectRefused([&] { ReadMarkupsJsonFile(Path("line.mrk.json")); }, Path("line.mrk.json") + ": not a fiducial list");
  WriteText(Path("ijk.mrk.json"), R"({"markups": [{"type": "Fiducial", "coordinateSystem": "IJK"}]})");
  ExpectRefused([&] { ReadMarkupsJsonFile(Path("ijk.mrk.json")); },
                Path("ijk.mrk.json") + ": coordinateSystem must be LPS or RAS");
  WriteText(Path("short.mrk.json"), R"({"markups": [{"type": "Fiducial", "controlPoints": [{"position": [1, 2]}]}]})");
  ExpectRefused([&] { ReadMarkupsJsonFile(Path("short.mrk.json")); }, Path("short.mrk.json") + ": not a markups file");
}

TEST_F(MRMLStorage, TableRoundTripKeepsTypesUnitsAndDescriptions)
{
  MRMLTable t;
  t.table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkIntArray> id;
  id->SetName("SegmentId");
  vtkNew<vtkDoubleArray> length;
  length->SetName("Length_mm");
  vtkNew<vtkStringArray> artery;
  artery->SetName("Artery");
  for (int r = 0; r < 3; ++r)
  {
    id->InsertNextValue(r - 1);
    length->InsertNextValue(0.1 * (r + 1) + 1e-17);
    artery->InsertNextValue(r ? "RCA" : "LCA main");
  }
  t.table->AddColumn(id);
  t.table->AddColumn(length);
  t.table->AddColumn(artery);
  t.columns = {{"Length_mm", "mm", "centreline length"}, {"SegmentId", "", "-1 for none"}};
  WriteTableFiles(t, Path("t.tsv"), Path("t.schema.tsv"));
  EXPECT_EQ(ReadText(Path("t.schema.tsv")),
            "columnName\ttype\tunitLabel\tdescription\tcomponentNames\n"
            "SegmentId\tint\t\t-1 for none\t\nLength_mm\tdouble\tmm\tcentreline length\t\nArtery\tstring\t\t\t\n");

  const MRMLTable back = ReadTableFiles(Path("t.tsv"), Path("t.schema.tsv"));
  ASSERT_EQ(back.table->GetNumberOfColumns(), 3);
  ASSERT_EQ(back.table->GetNumberOfRows(), 3);
  for (vtkIdType c = 0; c < 3; ++c)
  {
    EXPECT_STREQ(back.table->GetColumnName(c), t.table->GetColumnName(c));
    EXPECT_STREQ(back.table->GetColumn(c)->GetClassName(), t.table->GetColumn(c)->GetClassName());
    for (vtkIdType r = 0; r < 3; ++r)
      EXPECT_EQ(back.table->GetValue(r, c), t.table->GetValue(r, c)) << "row " << r << " column " << c;
  }
  ASSERT_EQ(back.columns.size(), 3u);
  EXPECT_EQ(back.columns[1].unit, "mm");
  EXPECT_EQ(back.columns[1].description, "centreline length");
  EXPECT_EQ(back.columns[0].description, "-1 for none");
  // Without a schema every column is a string column.
  EXPECT_STREQ(ReadTableFiles(Path("t.tsv"), "").table->GetColumn(0)->GetClassName(), "vtkStringArray");
}

TEST_F(MRMLStorage, MalformedTablesAreRefused)
{
  WriteText(Path("t.tsv"), "Count\tName\n1.5\tx\n");
  WriteText(Path("t.schema.tsv"), "columnName\ttype\nCount\tint\n");
  ExpectRefused([&] { ReadTableFiles(Path("t.tsv"), Path("t.schema.tsv")); },
                Path("t.tsv") + ": row 1, column Count: '1.5' is not an int");
  WriteText(Path("n.tsv"), "Count\nmany\n");
  ExpectRefused([&] { ReadTableFiles(Path("n.tsv"), Path("t.schema.tsv")); },
                Path("n.tsv") + ": row 1, column Count: 'many' is not a number");
  WriteText(Path("empty.tsv"), "\n\n");
  ExpectRefused([&] { ReadTableFiles(Path("empty.tsv"), ""); }, Path("empty.tsv") + ": empty table");
  WriteText(Path("bad.schema.tsv"), "name\ttype\nCount\tint\n");
  ExpectRefused([&] { ReadTableFiles(Path("t.tsv"), Path("bad.schema.tsv")); },
                Path("bad.schema.tsv") + ": no columnName column");
}

TEST_F(MRMLStorage, ColorTableRoundTrip)
{
  MRMLColorTable c;
  c.entries = {{0, "Background", {0, 0, 0, 0}}, {1, "LAD proximal", {255, 128, 0, 255}}, {4, "RCA", {1, 2, 3, 4}}};
  WriteColorTableFile(c, Path("c.ctbl"), "Data/c.ctbl");
  EXPECT_EQ(ReadText(Path("c.ctbl")),
            "# Color table file Data/c.ctbl\n# 5 values\n0 Background 0 0 0 0\n1 LAD_proximal 255 128 0 255\n4 RCA 1 2 3 4\n");
  const MRMLColorTable back = ReadColorTableFile(Path("c.ctbl"));
  ASSERT_EQ(back.entries.size(), 3u);
  EXPECT_EQ(back.NumberOfColors(), 5);
  EXPECT_EQ(back.entries[1].name, "LAD_proximal");
  for (std::size_t k = 0; k < 3; ++k)
  {
    EXPECT_EQ(back.entries[k].index, c.entries[k].index);
    EXPECT_EQ(back.entries[k].rgba, c.entries[k].rgba);
  }
  // Slicer's components need not be integers.
  WriteText(Path("slicer.ctbl"), "0 Zero 127.5 0 0 255\n");
  EXPECT_EQ(ReadColorTableFile(Path("slicer.ctbl")).entries[0].rgba[0], 128);
}

TEST_F(MRMLStorage, MalformedColorTablesAreRefused)
{
  WriteText(Path("down.ctbl"), "# header\n2 Two 0 0 0 255\n1 One 0 0 0 255\n");
  ExpectRefused([&] { ReadColorTableFile(Path("down.ctbl")); }, Path("down.ctbl") + ": line 3 is not 'index name r g b a'");
  WriteText(Path("bright.ctbl"), "0 Zero 0 256 0 255\n");
  ExpectRefused([&] { ReadColorTableFile(Path("bright.ctbl")); }, Path("bright.ctbl") + ": line 1");
  WriteText(Path("short.ctbl"), "0 Zero 0 0 0\n");
  ExpectRefused([&] { ReadColorTableFile(Path("short.ctbl")); }, Path("short.ctbl") + ": line 1");
}

TEST_F(MRMLStorage, SceneRoundTripWithEveryNodeClass)
{
  vtkNew<vtkMRMLMedialABCParameterNode> parameters;
  parameters->SetID("vtkMRMLScriptedModuleNode1");
  parameters->SetDeltaMin(1.5);
  parameters->SetDeltaMinMode(vtkMRMLMedialABCParameterNode::DeltaMinModeValue);
  parameters->AddNodeReferenceID(vtkMRMLMedialABCParameterNode::ArteryModelRole(), "vtkMRMLModelNode1");
  parameters->AddNodeReferenceID(vtkMRMLMedialABCParameterNode::ArteryRootsRole(), "vtkMRMLMarkupsFiducialNode1");
  parameters->SetNodeReferenceID(vtkMRMLMedialABCParameterNode::SegmentTableRole(), "vtkMRMLTableNode1");
  parameters->SetNodeReferenceID(vtkMRMLMedialABCParameterNode::SegmentColorTableRole(), "vtkMRMLColorTableNode1");

  MRMLColorTable colors;
  colors.id = "vtkMRMLColorTableNode1", colors.name = "Colours";
  colors.entries = {{0, "None", {0, 0, 0, 0}}, {1, "One", {10, 20, 30, 255}}};
  MRMLModel model = TwoTriangles();
  model.id = "vtkMRMLModelNode1", model.name = "My artery"; // a space: the file is My_artery.vtp
  model.display.color = {0.25, 0.5, 0.75};
  model.display.scalarVisibility = true;
  model.display.activeScalarName = "SegmentId";
  model.display.activeAttributeLocation = "cell";
  model.display.colorNodeID = colors.id;
  model.display.scalarRangeFlag = "UseColorNode";
  model.display.scalarRange = {0, 1};
  MRMLModel twin = TwoTriangles();
  twin.id = "vtkMRMLModelNode2", twin.name = "My_artery"; // same file stem: My_artery_1.vtp
  twin.coordinateSystem = "LPS";
  MRMLMarkups roots;
  roots.id = "vtkMRMLMarkupsFiducialNode1", roots.name = "Roots";
  roots.points = {{1, 2, 3}};
  roots.display.visibility2D = false;
  MRMLTable table;
  table.id = "vtkMRMLTableNode1", table.name = "Segments";
  table.table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkIntArray> column;
  column->SetName("SegmentId");
  column->InsertNextValue(3);
  table.table->AddColumn(column);

  SceneWriter writer(dir_);
  writer.Add(colors);
  writer.Add(model);
  writer.Add(twin);
  writer.Add(roots);
  writer.Add(table);
  writer.Commit(parameters);
  for (const char* file : {"Scene.mrml", "Data/Colours.ctbl", "Data/My_artery.vtp", "Data/My_artery_1.vtp",
                           "Data/Roots.mrk.json", "Data/Segments.tsv", "Data/Segments.schema.tsv"})
    EXPECT_TRUE(fs::is_regular_file(Path(file))) << file;

  vtkNew<vtkMRMLMedialABCParameterNode> readParameters;
  const SceneNodes nodes = ReadScene(dir_, readParameters);
  ASSERT_EQ(nodes.models.size(), 2u);
  ASSERT_EQ(nodes.markups.size(), 1u);
  ASSERT_EQ(nodes.tables.size(), 1u);
  ASSERT_EQ(nodes.colorTables.size(), 1u);
  const MRMLModel& m = nodes.models[0];
  EXPECT_EQ(m.id, model.id);
  EXPECT_EQ(m.name, "My artery");
  EXPECT_EQ(m.coordinateSystem, "RAS");
  EXPECT_EQ(nodes.models[1].coordinateSystem, "LPS");
  EXPECT_EQ(m.display.color, model.display.color);
  EXPECT_TRUE(m.display.scalarVisibility);
  EXPECT_EQ(m.display.activeScalarName, "SegmentId");
  EXPECT_EQ(m.display.activeAttributeLocation, "cell");
  EXPECT_EQ(m.display.colorNodeID, colors.id);
  EXPECT_EQ(m.display.scalarRangeFlag, "UseColorNode");
  EXPECT_EQ(m.display.scalarRange, model.display.scalarRange);
  EXPECT_EQ(m.polyData->GetNumberOfPolys(), 2);
  EXPECT_EQ(nodes.markups[0].points, roots.points);
  EXPECT_FALSE(nodes.markups[0].display.visibility2D); // from Scene.mrml's display node, not the JSON
  EXPECT_EQ(nodes.tables[0].name, "Segments");
  EXPECT_EQ(nodes.tables[0].table->GetValue(0, 0).ToInt(), 3);
  EXPECT_STREQ(nodes.tables[0].table->GetColumn(0)->GetClassName(), "vtkIntArray");
  EXPECT_EQ(nodes.colorTables[0].entries[1].rgba, colors.entries[1].rgba);
  EXPECT_EQ(readParameters->GetDeltaMin(), 1.5);
  EXPECT_EQ(readParameters->GetNodeReferenceID(vtkMRMLMedialABCParameterNode::SegmentTableRole()), "vtkMRMLTableNode1");

  // The same nodes written again give the same Scene.mrml.
  const std::string first = ReadText(Path("Scene.mrml"));
  fs::create_directories(Path("again"));
  SceneWriter again(Path("again"));
  again.Add(nodes.colorTables[0]);
  again.Add(nodes.models[0]);
  again.Add(nodes.models[1]);
  again.Add(nodes.markups[0]);
  again.Add(nodes.tables[0]);
  again.Commit(readParameters);
  EXPECT_EQ(ReadText(Path("again/Scene.mrml")), first);
}

TEST_F(MRMLStorage, MalformedScenesAreRefused)
{
  const std::string scene = Path("Scene.mrml");
  vtkNew<vtkMRMLMedialABCParameterNode> parameters;
  ExpectRefused([&] { ReadScene(dir_, parameters); }, scene + ": no such scene file");
  WriteText(scene, "<MRML><Model id=\"x\""); // cut short
  ExpectRefused([&] { ReadScene(dir_, parameters); }, scene + ": not a MRML scene file");
  WriteText(scene, "<Scene></Scene>");
  ExpectRefused([&] { ReadScene(scene, parameters); }, scene + ": not a MRML scene file");
  WriteText(scene, "<MRML><Model id=\"vtkMRMLModelNode1\" name=\"m\"></Model></MRML>");
  ExpectRefused([&] { ReadScene(dir_, parameters); }, scene + ": node vtkMRMLModelNode1: model without a storage file");
  WriteText(scene, "<MRML></MRML>");
  ExpectRefused([&] { ReadScene(dir_, parameters); }, scene + ": no MedialABC parameter node");
  WriteText(scene, "<MRML><ScriptedModule id=\"s1\" ModuleName=\"MedialABC\"></ScriptedModule>"
                   "<ScriptedModule id=\"s2\" ModuleName=\"MedialABC\"></ScriptedModule></MRML>");
  ExpectRefused([&] { ReadScene(dir_, parameters); }, scene + ": more than one MedialABC parameter node");
  WriteText(scene, "<MRML><ScriptedModule id=\"s1\" ModuleName=\"MedialABC\" references=\"lvModel:vtkMRMLModelNode9;\">"
                   "</ScriptedModule></MRML>");
  ExpectRefused([&] { ReadScene(dir_, parameters); }, "reference names no node of the scene (vtkMRMLModelNode9)");
}
