// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCNodeAdapters.h"

#include "AhaReport.h"
#include "MedialABCIO.h"
#include "vtkSlicerMedialABCLogic.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

namespace medialabc {
namespace {

using Node = vtkMRMLMedialABCParameterNode;

/// Removes the nodes `role` references from the scene and the references themselves.
void RemoveReferenced(vtkMRMLMedialABCScene* scene, const std::string& role)
{
  Node* node = scene->GetParameterNode();
  for (int n = 0; n < node->GetNumberOfNodeReferences(role); ++n)
    scene->RemoveNode(node->GetNthNodeReferenceID(role, n));
  node->RemoveNodeReferenceIDs(role);
}

MRMLDisplay SegmentDisplay(const std::string& colorNodeID, int colors, const std::string& scalars)
{
  MRMLDisplay d;
  d.scalarVisibility = true;
  d.activeScalarName = scalars;
  d.activeAttributeLocation = "cell";
  d.colorNodeID = colorNodeID;
  d.scalarRangeFlag = "UseColorNode";
  d.scalarRange = {0.0, double(std::max(colors - 1, 1))};
  return d;
}

vtkSmartPointer<vtkIntArray> IntColumn(const char* name, vtkIdType size)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(size);
  return a;
}

vtkSmartPointer<vtkDoubleArray> DoubleColumn(const char* name, vtkIdType size)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(size);
  return a;
}

/// Fig. 20's labelling: cell data AtRisk (0/1) and SegmentOrAtRisk, the active scalars: the colour-table
/// index `atRiskIndex` where at risk, elsewhere the SegmentId plus `segmentOffset`.
void AddAtRisk(vtkPolyData* poly, const std::vector<int>& atRisk, int atRiskIndex, int segmentOffset)
{
  auto* segment = vtkIntArray::SafeDownCast(poly->GetCellData()->GetArray("SegmentId"));
  auto risk = IntColumn("AtRisk", vtkIdType(atRisk.size()));
  auto label = IntColumn("SegmentOrAtRisk", vtkIdType(atRisk.size()));
  for (std::size_t f = 0; f < atRisk.size(); ++f)
  {
    risk->SetValue(vtkIdType(f), atRisk[f]);
    label->SetValue(vtkIdType(f), atRisk[f] ? atRiskIndex : segmentOffset + segment->GetValue(vtkIdType(f)));
  }
  poly->GetCellData()->AddArray(risk);
  poly->GetCellData()->AddArray(label);
  poly->GetCellData()->SetActiveScalars("SegmentOrAtRisk");
}

std::string Join(const std::vector<int>& values)
{
  std::string s;
  for (int v : values)
    s += (s.empty() ? "" : " ") + std::to_string(v);
  return s;
}

} // namespace

SurfaceMesh SurfaceFromModel(const MRMLModel& model)
{
  SurfaceMesh mesh = FromPolyData(model.polyData, "model '" + model.name + "'");
  if (model.coordinateSystem == "RAS")
    for (Vec3& p : mesh.points)
      p = FlipRasLps(p);
  return mesh;
}

MRMLModel ModelFromSurface(const SurfaceMesh& mesh, const std::string& name)
{
  MRMLModel m;
  m.name = name;
  m.polyData = PolyDataFromSurface(mesh);
  return m;
}

std::vector<Vec3> PointsFromMarkups(const MRMLMarkups& markups)
{
  std::vector<Vec3> points = markups.points;
  if (markups.coordinateSystem == "RAS")
    for (Vec3& p : points)
      p = FlipRasLps(p);
  return points;
}

MRMLMarkups MarkupsFromPoints(const std::vector<Vec3>& points, const std::string& name, const std::string& labelPrefix)
{
  MRMLMarkups m;
  m.name = name;
  m.points = points;
  for (std::size_t i = 0; i < points.size(); ++i)
    m.labels.push_back(labelPrefix + "-" + std::to_string(i + 1));
  return m;
}

void SetParameterNode(Node* node, const ArteryParameters& artery, const HeartParameters& heart)
{
  node->SetDeltaMinMode(artery.deltaMin ? Node::DeltaMinModeValue : Node::DeltaMinModeAuto);
  if (artery.deltaMin)
    node->SetDeltaMin(*artery.deltaMin);
  node->SetThetaMaxMode(artery.thetaMaxDegrees ? Node::ThetaMaxModeDegrees : Node::ThetaMaxModePercentile);
  node->SetThetaMaxPercentile(artery.thetaMaxPercentile);
  if (artery.thetaMaxDegrees)
    node->SetThetaMaxDegrees(*artery.thetaMaxDegrees);
  node->SetAssignment(int(artery.assignment));
  node->SetPrune(artery.prune);
  node->SetRecenter(artery.recenter);
  node->SetRepair(artery.repair || heart.repairLV);
  node->SetNoTerritorySegments(heart.noTerritorySegments);
}

ArteryParameters GetArteryParameters(Node* node)
{
  ArteryParameters p;
  if (node->GetDeltaMinMode() == Node::DeltaMinModeValue)
    p.deltaMin = node->GetDeltaMin();
  p.thetaMaxPercentile = node->GetThetaMaxPercentile();
  if (node->GetThetaMaxMode() == Node::ThetaMaxModeDegrees)
    p.thetaMaxDegrees = node->GetThetaMaxDegrees();
  p.assignment = Assignment(node->GetAssignment());
  p.prune = node->GetPrune();
  p.recenter = node->GetRecenter();
  p.repair = node->GetRepair();
  return p;
}

HeartParameters GetHeartParameters(Node* node)
{
  HeartParameters h;
  h.lvAssignment = Assignment(node->GetAssignment());
  h.noTerritorySegments = node->GetNoTerritorySegments();
  h.repairLV = node->GetRepair();
  return h;
}

void SetSceneInputs(vtkMRMLMedialABCScene* scene, const RunInputs& inputs)
{
  Node* node = scene->GetParameterNode();
  for (const char* role : {Node::ArteryModelRole(), Node::ArteryRootsRole(), Node::LVModelRole(), Node::ObstructionPointsRole()})
    RemoveReferenced(scene, role);
  for (const RunInputs::Artery& a : inputs.arteries)
  {
    MRMLModel model = ModelFromSurface(a.mesh, a.name);
    model.display.color = {0.85, 0.33, 0.27};
    node->AddNodeReferenceID(Node::ArteryModelRole(), scene->AddModel(std::move(model)));
    MRMLMarkups roots = MarkupsFromPoints(a.roots, a.name + " roots", a.name + "-root");
    roots.display.color = {1.0, 0.85, 0.0};
    node->AddNodeReferenceID(Node::ArteryRootsRole(), scene->AddMarkups(std::move(roots)));
  }
  if (inputs.hasLV)
  {
    MRMLModel lv = ModelFromSurface(inputs.lv, inputs.lvName);
    lv.display.color = {0.9, 0.72, 0.62};
    node->SetNodeReferenceID(Node::LVModelRole(), scene->AddModel(std::move(lv)));
  }
  if (!inputs.obstructions.empty())
  {
    MRMLMarkups o = MarkupsFromPoints(inputs.obstructions, "Obstructions", "obstruction");
    o.display.color = {1.0, 0.0, 1.0};
    node->SetNodeReferenceID(Node::ObstructionPointsRole(), scene->AddMarkups(std::move(o)));
  }
  SetParameterNode(node, inputs.common, inputs.heart);
}

RunInputs GetSceneInputs(vtkMRMLMedialABCScene* scene)
{
  Node* node = scene->GetParameterNode();
  auto model = [&](const std::string& role, int n) -> MRMLModel& {
    const std::string id = node->GetNthNodeReferenceID(role, n);
    MRMLModel* m = scene->GetModel(id);
    if (!m)
      throw Error("parameter node: " + role + " reference " + std::to_string(n) + " names no model node ('" + id + "')");
    return *m;
  };
  auto markups = [&](const std::string& role, int n) -> MRMLMarkups& {
    const std::string id = node->GetNthNodeReferenceID(role, n);
    MRMLMarkups* m = scene->GetMarkups(id);
    if (!m)
      throw Error("parameter node: " + role + " reference " + std::to_string(n) + " names no markups node ('" + id + "')");
    return *m;
  };
  RunInputs in;
  const int arteries = node->GetNumberOfNodeReferences(Node::ArteryModelRole());
  if (arteries == 0)
    throw Error("parameter node: no arteryModel reference (the scene has no input artery)");
  for (int a = 0; a < arteries; ++a)
  {
    const MRMLModel& m = model(Node::ArteryModelRole(), a);
    in.arteries.push_back({m.name, "model '" + m.name + "' of the scene", SurfaceFromModel(m),
                           PointsFromMarkups(markups(Node::ArteryRootsRole(), a))});
    if (in.arteries.back().roots.empty())
      throw Error("parameter node: the root list of artery '" + m.name + "' has no point");
  }
  if (node->GetNumberOfNodeReferences(Node::LVModelRole()) > 0)
  {
    const MRMLModel& lv = model(Node::LVModelRole(), 0);
    in.hasLV = true;
    in.lvName = lv.name;
    in.lvFile = "model '" + lv.name + "' of the scene";
    in.lv = SurfaceFromModel(lv);
  }
  if (node->GetNumberOfNodeReferences(Node::ObstructionPointsRole()) > 0)
    in.obstructions = PointsFromMarkups(markups(Node::ObstructionPointsRole(), 0));
  in.common = GetArteryParameters(node);
  in.heart = GetHeartParameters(node);
  return in;
}

void SetPipelineInputs(HeartPipeline& heart, const RunInputs& inputs)
{
  for (std::size_t k = 0; k < inputs.arteries.size(); ++k)
  {
    const RunInputs::Artery& a = inputs.arteries[k];
    ArteryParameters p = inputs.common;
    p.rootPoints = a.roots;
    heart.AddArtery("artery" + std::to_string(k), a.file, a.mesh).SetParameters(p);
  }
  if (inputs.hasLV)
    heart.SetLV(inputs.lvFile, inputs.lv);
  heart.SetParameters(inputs.heart);
}

MRMLColorTable SegmentColorTable(int segments)
{
  // CSS colours Red, Green, Blue, Orange, Magenta, Cyan, Gold, Purple, Brown, Lime, Pink, Teal, Navy,
  // Olive, Maroon, Coral, Turquoise, Violet, Salmon, Khaki, as scripts/render_result.py draws segments.
  static const std::array<int, 3> palette[] = {
    {255, 0, 0},   {0, 128, 0},     {0, 0, 255},     {255, 165, 0},   {255, 0, 255},   {0, 255, 255}, {255, 215, 0},
    {128, 0, 128}, {165, 42, 42},   {0, 255, 0},     {255, 192, 203}, {0, 128, 128},   {0, 0, 128},   {128, 128, 0},
    {128, 0, 0},   {255, 127, 80},  {64, 224, 208},  {238, 130, 238}, {250, 128, 114}, {240, 230, 140}};
  MRMLColorTable c;
  c.name = "MedialABC segment colors";
  for (int s = 0; s < segments; ++s)
  {
    const auto& rgb = palette[s % (sizeof(palette) / sizeof(palette[0]))];
    c.entries.push_back({s, "Segment_" + std::to_string(s), {rgb[0], rgb[1], rgb[2], 255}});
  }
  c.entries.push_back({segments, "Myocardium_at_risk", {0, 100, 0, 255}});
  c.entries.push_back({segments + 1, "Artery_at_risk", {215, 215, 215, 255}});
  for (int s = 0; s < segments; ++s) // pastel territories around the myocardium at risk, as in Fig. 20
  {
    const auto& rgba = c.entries[s].rgba;
    c.entries.push_back({segments + 2 + s, "Segment_" + std::to_string(s) + "_pastel",
                         {150 + 105 * rgba[0] / 255, 150 + 105 * rgba[1] / 255, 150 + 105 * rgba[2] / 255, 255}});
  }
  return c;
}

MRMLTable SegmentTable(const std::vector<SegmentRow>& rows, bool withLV)
{
  MRMLTable t;
  t.name = "MedialABC segments";
  t.table = SegmentVtkTable(rows, withLV);
  for (const SegmentColumn& c : SegmentColumns(withLV))
    t.columns.push_back({c.name, c.unit, c.description});
  return t;
}

namespace {

/// The parameter node's reference to the AHA table (`medialabc report`'s aha17.tsv as a table node).
const char* const kAhaTableRole = "ahaTable";

/// The AHA 17-segment table, with the share at risk when there are obstructions; none when the LV's
/// frame cannot be found from the anatomy (the report says why).
void AddAhaTable(vtkMRMLMedialABCScene* scene, const HeartPipeline& heart, const std::vector<Vec3>& obstructions,
                 AhaTable* out, std::string* error)
{
  AhaTable aha;
  try
  {
    aha = BuildAhaTable(heart, obstructions);
  }
  catch (const Error& e)
  {
    if (error)
      *error = e.what();
    return;
  }
  if (out)
    *out = aha;
  MRMLTable t;
  t.name = "MedialABC AHA segments";
  t.table = AhaVtkTable(aha);
  for (const AhaColumn& c : AhaColumns(aha))
    t.columns.push_back({c.name, c.unit, c.description});
  scene->GetParameterNode()->SetNodeReferenceID(kAhaTableRole, scene->AddTable(std::move(t)));
}

} // namespace

void SetSceneResults(vtkMRMLMedialABCScene* scene, const HeartPipeline& heart, const std::vector<Vec3>& obstructions,
                     AhaTable* aha, std::string* ahaError)
{
  Node* node = scene->GetParameterNode();
  RemoveReferenced(scene, kAhaTableRole);
  for (const char* role : {Node::CenterlineModelRole(), Node::ArteryTerritoriesModelRole(), Node::LVTerritoriesModelRole(),
                           Node::AtRiskModelRole(), Node::SegmentTableRole(), Node::AtRiskTableRole(),
                           Node::SegmentColorTableRole()})
    RemoveReferenced(scene, role);
  if (!obstructions.empty() && !heart.HasLV())
    throw Error("obstruction points need an LV (the myocardium at risk is measured on it)");

  const std::vector<const ArteryPipeline*> arteries = heart.Arteries();
  const int segments = int(heart.Forest().segmentEnd.size());
  const MRMLColorTable colors = SegmentColorTable(segments);
  const int colorCount = colors.NumberOfColors();
  const std::string colorID = scene->AddColorTable(colors);
  node->SetNodeReferenceID(Node::SegmentColorTableRole(), colorID);

  // The inputs are drawn again, by territory, by the outputs.
  for (const char* role : {Node::ArteryModelRole(), Node::LVModelRole()})
    for (int n = 0; n < node->GetNumberOfNodeReferences(role); ++n)
      if (MRMLModel* m = scene->GetModel(node->GetNthNodeReferenceID(role, n)))
        m->display.visibility = false;

  auto addModel = [&](vtkSmartPointer<vtkPolyData> poly, const std::string& name, const char* role,
                      const std::string& scalars, bool visible) {
    MRMLModel m;
    m.name = name;
    m.polyData = poly;
    m.display = SegmentDisplay(colorID, colorCount, scalars);
    m.display.visibility = visible;
    node->AddNodeReferenceID(role, scene->AddModel(std::move(m)));
    return scene->GetModel(node->GetNthNodeReferenceID(role, node->GetNumberOfNodeReferences(role) - 1));
  };
  const bool atRisk = !obstructions.empty();
  vtkSmartPointer<vtkPolyData> centerline = CenterlinePolyData(arteries);
  centerline->GetCellData()->SetActiveScalars("SegmentId"); // the point data's stay Radius
  addModel(centerline, "MedialABC centerline", Node::CenterlineModelRole(), "SegmentId", true)->display.lineWidth = 3.0;
  addModel(ArterySurfacesPolyData(arteries), "MedialABC artery territories", Node::ArteryTerritoriesModelRole(),
           "SegmentId", !atRisk);
  if (heart.HasLV())
    addModel(LVSurfacePolyData(heart), "MedialABC LV territories", Node::LVTerritoriesModelRole(), "SegmentId", !atRisk);
  node->SetNodeReferenceID(Node::SegmentTableRole(), scene->AddTable(SegmentTable(BuildSegmentRows(heart), heart.HasLV())));
  if (heart.HasLV())
    AddAhaTable(scene, heart, obstructions, aha, ahaError);
  if (!atRisk)
    return;

  // Stage `query`: each obstruction, then their union, drawn as in Fig. 20.
  const TerritoryIndex& index = heart.Index();
  const AtRiskSummary summary = index.QueryAll(obstructions);
  const std::vector<AtRisk>& single = summary.single;
  const AtRisk& all = summary.all;
  const AxisForest& forest = heart.Forest();
  const std::vector<int> lvRisk = index.MarkAtRisk(all, heart.LVFaceNodes());
  std::vector<int> arteryRisk;
  for (int a = 0; a < heart.ArteryCount(); ++a)
  {
    const std::vector<int> marked = index.MarkAtRisk(all, heart.ArteryFaceNodes(a));
    arteryRisk.insert(arteryRisk.end(), marked.begin(), marked.end());
  }
  vtkSmartPointer<vtkPolyData> myocardium = LVSurfacePolyData(heart);
  AddAtRisk(myocardium, lvRisk, segments, segments + 2);
  addModel(myocardium, "MedialABC myocardium at risk", Node::AtRiskModelRole(), "SegmentOrAtRisk", true);
  vtkSmartPointer<vtkPolyData> vessels = ArterySurfacesPolyData(arteries);
  AddAtRisk(vessels, arteryRisk, segments + 1, 0);
  addModel(vessels, "MedialABC arteries at risk", Node::AtRiskModelRole(), "SegmentOrAtRisk", true);

  const vtkIdType rows = vtkIdType(single.size() + 1);
  vtkNew<vtkStringArray> name;
  name->SetName("Obstruction");
  name->SetNumberOfValues(rows);
  auto x = DoubleColumn("X", rows), y = DoubleColumn("Y", rows), z = DoubleColumn("Z", rows);
  auto arteryId = IntColumn("ArteryId", rows), segmentId = IntColumn("SegmentId", rows), nodeId = IntColumn("NodeId", rows);
  auto distance = DoubleColumn("Distance_mm", rows), volume = DoubleColumn("AtRiskVolume_mm3", rows);
  auto fraction = DoubleColumn("AtRiskFraction", rows);
  auto lesion = IntColumn("BifurcationLesion", rows);
  auto withSide = DoubleColumn("AtRiskWithSideBranch_mm3", rows), withoutSide = DoubleColumn("AtRiskWithoutSideBranch_mm3", rows);
  vtkNew<vtkStringArray> downstream;
  downstream->SetName("DownstreamSegments");
  downstream->SetNumberOfValues(rows);
  for (vtkIdType r = 0; r < rows; ++r)
  {
    const bool isUnion = r == rows - 1;
    const AtRisk& a = isUnion ? all : single[r];
    const Vec3 p = isUnion ? Vec3{0, 0, 0} : obstructions[r];
    const int g = isUnion ? -1 : a.nodes[0];
    name->SetValue(r, isUnion ? "union" : "obstruction-" + std::to_string(r + 1));
    x->SetValue(r, p[0]), y->SetValue(r, p[1]), z->SetValue(r, p[2]);
    arteryId->SetValue(r, g < 0 ? -1 : forest.artery[g]);
    segmentId->SetValue(r, g < 0 ? -1 : forest.segment[g]);
    nodeId->SetValue(r, g < 0 ? -1 : forest.localNode[g]);
    distance->SetValue(r, isUnion ? 0.0 : a.distanceMm);
    volume->SetValue(r, a.volumeMm3);
    fraction->SetValue(r, a.fraction);
    downstream->SetValue(r, Join(a.downstreamSegments));
    const BifurcationLesion& b = a.bifurcation; // single obstructions only; the union's is empty
    lesion->SetValue(r, !isUnion && b.lesion ? 1 : 0);
    withSide->SetValue(r, !isUnion && b.lesion ? b.withSideBranchMm3 : a.volumeMm3);
    withoutSide->SetValue(r, !isUnion && b.lesion ? b.withoutSideBranchMm3 : a.volumeMm3);
  }
  MRMLTable t;
  t.name = "MedialABC at risk";
  t.table = vtkSmartPointer<vtkTable>::New();
  for (vtkAbstractArray* c : std::initializer_list<vtkAbstractArray*>{name, x, y, z, arteryId, segmentId, nodeId, distance,
                                                                      volume, fraction, downstream, lesion, withSide,
                                                                      withoutSide})
    t.table->AddColumn(c);
  t.columns = {{"Obstruction", "", "obstruction point (label of the Obstructions list), or the union of all"},
               {"X", "mm", "obstruction point, LPS (0 for the union)"},
               {"Y", "mm", "obstruction point, LPS (0 for the union)"},
               {"Z", "mm", "obstruction point, LPS (0 for the union)"},
               {"ArteryId", "", "artery of the nearest axis node (-1 for the union)"},
               {"SegmentId", "", "segment of the nearest axis node (-1 for the union)"},
               {"NodeId", "", "nearest axis node within its artery (-1 for the union)"},
               {"Distance_mm", "mm", "from the point to the nearest artery wall"},
               {"AtRiskVolume_mm3", "mm3", "LV volume supplied downstream of the obstruction"},
               {"AtRiskFraction", "", "AtRiskVolume_mm3 over the LV volume"},
               {"DownstreamSegments", "", "SegmentIds at or below the obstruction"},
               {"BifurcationLesion", "", "1 when a branch point lies within max(2 mm, the vessel's radius) along the axis"},
               {"AtRiskWithSideBranch_mm3", "mm3", "at risk if the lesion also blocks that branch point's side branches (a bifurcation lesion; else AtRiskVolume_mm3)"},
               {"AtRiskWithoutSideBranch_mm3", "mm3", "at risk if the lesion spares them (a bifurcation lesion; else AtRiskVolume_mm3)"}};
  node->SetNodeReferenceID(Node::AtRiskTableRole(), scene->AddTable(std::move(t)));
}

void SetSceneResults(vtkMRMLMedialABCScene* scene, vtkSlicerMedialABCLogic* logic, const std::vector<Vec3>& obstructions,
                     AhaTable* aha, std::string* ahaError)
{
  if (!logic || !logic->HasResults())
    throw Error("no results to show: the logic has not run successfully");
  SetSceneResults(scene, logic->GetPipeline(), obstructions, aha, ahaError);
}

} // namespace medialabc
