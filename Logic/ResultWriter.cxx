// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ResultWriter.h"

#include "AhaSegments.h"
#include "Tetrahedralization.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <exception>
#include <fstream>
#include <thread>

namespace medialabc {
namespace {

vtkSmartPointer<vtkIntArray> IntArray(const char* name)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  return a;
}

nlohmann::json ToJson(const Vec3& p) { return nlohmann::json::array({p[0], p[1], p[2]}); }

} // namespace

std::vector<int> SegmentOffsets(const std::vector<const ArteryPipeline*>& arteries)
{
  std::vector<int> offsets;
  int next = 0;
  for (const ArteryPipeline* a : arteries)
  {
    offsets.push_back(next);
    next += a->Result().segments.Count();
  }
  return offsets;
}

std::vector<SegmentRow> BuildSegmentRows(const HeartPipeline& heart)
{
  const std::vector<const ArteryPipeline*> arteries = heart.Arteries();
  std::vector<SegmentRow> rows;
  const std::vector<int> offsets = SegmentOffsets(arteries);
  for (std::size_t a = 0; a < arteries.size(); ++a)
  {
    const ArteryResult& r = arteries[a]->Result();
    const std::size_t first = rows.size();
    for (int s = 0; s < r.segments.Count(); ++s)
    {
      SegmentRow row;
      row.segmentId = offsets[a] + s;
      row.arteryId = int(a);
      row.parentSegmentId = r.segments.parent[s] < 0 ? -1 : offsets[a] + r.segments.parent[s];
      const auto& nodes = r.segments.nodes[s];
      for (std::size_t k = 0; k < nodes.size(); ++k)
      {
        row.meanRadiusMm += r.radius[nodes[k]] / double(nodes.size());
        if (k > 0)
          row.lengthMm += Distance(r.axisPosition[nodes[k - 1]], r.axisPosition[nodes[k]]);
      }
      rows.push_back(row);
    }
    for (std::size_t t = 0; t < r.tetNode.size(); ++t)
      rows[first + r.segments.segmentOfNode[r.tetNode[t]]].arteryVolumeMm3 += TetVolume(r.tets, int(t));
    for (std::size_t f = 0; f < r.surface.triangles.size(); ++f)
    {
      if (r.faceTet[f] < 0)
        continue;
      const auto& tri = r.surface.triangles[f];
      const Vec3 &p = r.surface.points[tri[0]], &q = r.surface.points[tri[1]], &w = r.surface.points[tri[2]];
      rows[first + r.segments.segmentOfNode[r.tetNode[r.faceTet[f]]]].arteryAreaMm2 += 0.5 * Norm(Cross(q - p, w - p));
    }
  }
  if (heart.HasLV())
  {
    const AxisForest& forest = heart.Forest();
    for (int g = 0; g < forest.NodeCount(); ++g)
      rows[forest.segment[g]].territoryVolumeMm3 += heart.LV().nodeVolume[g];
    for (SegmentRow& row : rows)
      row.territoryFraction = row.territoryVolumeMm3 / heart.LV().volume;
  }
  return rows;
}

vtkSmartPointer<vtkPolyData> CenterlinePolyData(const std::vector<const ArteryPipeline*>& arteries)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("Radius");
  auto nodeId = IntArray("NodeId");
  auto segmentId = IntArray("SegmentId");
  auto parentId = IntArray("ParentSegmentId");
  auto arteryId = IntArray("ArteryId");
  const std::vector<int> offsets = SegmentOffsets(arteries);
  for (std::size_t a = 0; a < arteries.size(); ++a)
  {
    const ArteryResult& r = arteries[a]->Result();
    std::vector<vtkIdType> pointOf(r.axis.parent.size(), -1);
    for (int s = 0; s < r.segments.Count(); ++s)
    {
      const auto& nodes = r.segments.nodes[s];
      lines->InsertNextCell(vtkIdType(nodes.size()));
      for (int n : nodes)
      {
        if (pointOf[n] < 0)
        {
          pointOf[n] = points->InsertNextPoint(r.axisPosition[n].data());
          radius->InsertNextValue(r.radius[n]);
          nodeId->InsertNextValue(n);
        }
        lines->InsertCellPoint(pointOf[n]);
      }
      segmentId->InsertNextValue(offsets[a] + s);
      parentId->InsertNextValue(r.segments.parent[s] < 0 ? -1 : offsets[a] + r.segments.parent[s]);
      arteryId->InsertNextValue(int(a));
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetPointData()->AddArray(radius);
  poly->GetPointData()->AddArray(nodeId);
  poly->GetPointData()->SetActiveScalars("Radius");
  poly->GetCellData()->AddArray(segmentId);
  poly->GetCellData()->AddArray(parentId);
  poly->GetCellData()->AddArray(arteryId);
  return poly;
}

vtkSmartPointer<vtkPolyData> ArterySurfacesPolyData(const std::vector<const ArteryPipeline*>& arteries)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  auto segmentId = IntArray("SegmentId");
  auto arteryId = IntArray("ArteryId");
  const std::vector<int> offsets = SegmentOffsets(arteries);
  for (std::size_t a = 0; a < arteries.size(); ++a)
  {
    const ArteryResult& r = arteries[a]->Result();
    const vtkIdType base = points->GetNumberOfPoints();
    for (const Vec3& p : r.surface.points)
      points->InsertNextPoint(p.data());
    for (std::size_t f = 0; f < r.surface.triangles.size(); ++f)
    {
      const auto& t = r.surface.triangles[f];
      const vtkIdType ids[3] = {base + t[0], base + t[1], base + t[2]};
      polys->InsertNextCell(3, ids);
      const int tet = r.faceTet[f];
      segmentId->InsertNextValue(tet < 0 ? -1 : offsets[a] + r.segments.segmentOfNode[r.tetNode[tet]]);
      arteryId->InsertNextValue(int(a));
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetCellData()->AddArray(segmentId);
  poly->GetCellData()->AddArray(arteryId);
  poly->GetCellData()->SetActiveScalars("SegmentId");
  return poly;
}

std::vector<int> LVAhaSegments(const HeartPipeline& heart)
{
  const AhaLandmarks& given = heart.Parameters().aha;
  try
  {
    return heart.AhaSegmentsOfLV();
  }
  catch (const Error& e)
  {
    if (given.Any()) // the user's landmarks: the user hears why
      throw Error(std::string("the AHA segments: ") + e.what());
    return {};
  }
}

vtkSmartPointer<vtkUnstructuredGrid> LVTetGrid(const HeartPipeline& heart, const std::vector<int>* atRisk)
{
  const LVResult& lv = heart.LV();
  const AxisForest& forest = heart.Forest();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : lv.tets.points)
    points->InsertNextPoint(p.data());
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->Allocate(vtkIdType(lv.tets.tets.size()));
  auto segmentId = IntArray("SegmentId");
  auto nodeId = IntArray("NodeId");
  auto arteryId = IntArray("ArteryId");
  auto risk = IntArray("AtRisk");
  for (std::size_t t = 0; t < lv.tets.tets.size(); ++t)
  {
    const vtkIdType ids[4] = {lv.tets.tets[t][0], lv.tets.tets[t][1], lv.tets.tets[t][2], lv.tets.tets[t][3]};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    const int g = lv.tetNode[t];
    segmentId->InsertNextValue(forest.segment[g]);
    nodeId->InsertNextValue(forest.localNode[g]);
    arteryId->InsertNextValue(forest.artery[g]);
    if (atRisk)
      risk->InsertNextValue((*atRisk)[t]);
  }
  grid->GetCellData()->AddArray(segmentId);
  grid->GetCellData()->AddArray(nodeId);
  grid->GetCellData()->AddArray(arteryId);
  if (!atRisk)
  {
    const std::vector<int> aha = LVAhaSegments(heart);
    if (!aha.empty())
    {
      auto ahaSegment = IntArray("AHASegment");
      ahaSegment->SetNumberOfValues(vtkIdType(aha.size()));
      for (std::size_t t = 0; t < aha.size(); ++t)
        ahaSegment->SetValue(vtkIdType(t), aha[t]);
      grid->GetCellData()->AddArray(ahaSegment);
    }
  }
  if (atRisk)
  {
    grid->GetCellData()->AddArray(risk);
    grid->GetCellData()->SetActiveScalars("AtRisk");
  }
  else
    grid->GetCellData()->SetActiveScalars("SegmentId");
  return grid;
}

vtkSmartPointer<vtkPolyData> LVSurfacePolyData(const HeartPipeline& heart)
{
  const LVResult& lv = heart.LV();
  vtkNew<vtkPoints> points;
  for (const Vec3& p : lv.surface.points)
    points->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> polys;
  auto segmentId = IntArray("SegmentId");
  for (std::size_t f = 0; f < lv.surface.triangles.size(); ++f)
  {
    const auto& t = lv.surface.triangles[f];
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
    segmentId->InsertNextValue(lv.faceTet[f] < 0 ? -1 : heart.Forest().segment[lv.tetNode[lv.faceTet[f]]]);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetCellData()->AddArray(segmentId);
  const std::vector<int> aha = LVAhaSegments(heart);
  if (!aha.empty())
  {
    auto ahaSegment = IntArray("AHASegment");
    for (int t : lv.faceTet)
      ahaSegment->InsertNextValue(t < 0 ? 0 : aha[t]);
    poly->GetCellData()->AddArray(ahaSegment);
  }
  poly->GetCellData()->SetActiveScalars("SegmentId");
  return poly;
}

nlohmann::json DiagnosticsJson(const MeshDiagnostics& d)
{
  return {{"vertices", d.vertices},
  {"edges", d.edges},
  {"faces", d.faces},
  {"merged_vertices", d.mergedVertices},
  {"degenerate_faces", d.degenerateFaces},
  {"duplicate_faces", d.duplicateFaces},
  {"components", d.components},
  {"boundary_edges", d.boundaryEdges},
  {"boundary_loops", d.boundaryLoops},
  {"non_manifold_edges", d.nonManifoldEdges},
  {"inconsistent_edges", d.inconsistentEdges},
  {"self_intersections", d.selfIntersections},
  {"genus", d.genus},
  {"volume_mm3", d.volume},
  {"area_mm2", d.area},
  {"bounds_min", ToJson(d.boundsMin)},
  {"bounds_max", ToJson(d.boundsMax)},
  {"warnings", d.warnings}};
}

nlohmann::json ArterySummary(const ArteryPipeline& artery)
{
  const ArteryResult& r = artery.Result();
  nlohmann::json j;
  j["name"] = artery.Name();
  j["file"] = artery.File();
  j["diagnostics"] = DiagnosticsJson(r.diagnostics);
  nlohmann::json roots = nlohmann::json::array();
  for (std::size_t i = 0; i < artery.Parameters().rootPoints.size(); ++i)
  {
    nlohmann::json root = {{"picked", ToJson(artery.Parameters().rootPoints[i])}};
    if (i < r.rootNodes.size())
      root["node"] = r.rootNodes[i], root["position"] = ToJson(r.axisPosition[r.rootNodes[i]]);
    roots.push_back(root);
  }
  j["roots"] = roots;
  nlohmann::json stages = nlohmann::json::object();
  for (int s = 0; s < kStageCount; ++s)
  {
    const StageRecord& rec = artery.Record(Stage(s));
    stages[StageName(Stage(s))] = {{"size", rec.size}, {"ms", rec.milliseconds}, {"ran", rec.ran}};
  }
  j["stages"] = stages;
  const ArteryParameters& p = artery.Parameters();
  j["thresholds"] = {{"delta_min", r.deltaMin},
                     {"delta_min_auto", !p.deltaMin.has_value()},
                     {"theta_max_deg", r.thetaMax},
                     {"theta_max_percentile", p.thetaMaxDegrees ? nlohmann::json() : nlohmann::json(p.thetaMaxPercentile)},
                     {"lognormal_mu", r.angleFit.mu},
                     {"lognormal_sigma", r.angleFit.sigma},
                     {"nodal_angles", r.angleFit.samples}};
  j["recenter"] = p.recenter;
  j["prune"] = p.prune;
  j["junction"] = p.placeJunctions;
  nlohmann::json moves = nlohmann::json::array(); // side branches `junction` moved to their take-off
  for (const JunctionMove& m : r.junctionMoves)
    moves.push_back({{"take_off", ToJson(m.takeOff)},
                     {"branch_point_before", ToJson(r.centred[m.branchPoint])},
                     {"branch_point", ToJson(r.axisPosition[m.newBranchPoint])},
                     {"parting", ToJson(r.axisPosition[m.parting])}});
  j["junction_moves"] = moves;
  j["assignment"] = AssignmentAsString(p.assignment);
  int ends = 0;
  {
    std::vector<int> degree(r.axis.parent.size(), 0);
    for (std::size_t n = 0; n < r.axis.parent.size(); ++n)
      if (r.axis.parent[n] >= 0)
        ++degree[n], ++degree[r.axis.parent[n]];
    for (std::size_t n = 0; n < degree.size(); ++n)
      ends += (r.axis.Contains(int(n)) && degree[n] == 1);
  }
  nlohmann::json cuts = nlohmann::json::array();
  for (const Vec3& c : r.cycleCuts)
    cuts.push_back(ToJson(c));
  j["cycle_cuts"] = cuts;
  j["segments"] = r.segments.Count();
  j["end_points"] = ends;
  j["axis_nodes"] = r.axis.Size();
  return j;
}

void WriteSegmentTable(const HeartPipeline& heart, const std::string& path)
{
  const bool lv = heart.HasLV();
  std::ofstream tsv(path);
  tsv.precision(10);
  tsv << "SegmentId\tArteryId\tParentSegmentId\tLength_mm\tMeanRadius_mm\tArteryVolume_mm3\tArteryArea_mm2"
      << (lv ? "\tTerritoryVolume_mm3\tTerritoryFraction" : "") << "\n";
  for (const SegmentRow& r : BuildSegmentRows(heart))
  {
    tsv << r.segmentId << '\t' << r.arteryId << '\t' << r.parentSegmentId << '\t' << r.lengthMm << '\t'
        << r.meanRadiusMm << '\t' << r.arteryVolumeMm3 << '\t' << r.arteryAreaMm2;
    if (lv)
      tsv << '\t' << r.territoryVolumeMm3 << '\t' << r.territoryFraction;
    tsv << '\n';
  }
  tsv.close();
  if (!tsv)
    throw Error(path + ": could not be written");
}

const std::vector<SegmentColumn>& SegmentColumns(bool withLV)
{
  static const std::vector<SegmentColumn> all = {
    {"SegmentId", "int", "", "segment of the medial axis, unique over all arteries"},
    {"ArteryId", "int", "", "0-based artery, in the order given"},
    {"ParentSegmentId", "int", "", "proximal segment, -1 at a root"},
    {"Length_mm", "double", "mm", "length of the segment's polyline"},
    {"MeanRadius_mm", "double", "mm", "mean distance from the segment's nodes to the wall"},
    {"ArteryVolume_mm3", "double", "mm3", "volume of the artery tets assigned to the segment"},
    {"ArteryArea_mm2", "double", "mm2", "area of the artery wall assigned to the segment"},
    {"TerritoryVolume_mm3", "double", "mm3", "volume of the LV tets assigned to the segment"},
    {"TerritoryFraction", "double", "", "TerritoryVolume_mm3 over the LV volume"}};
  static const std::vector<SegmentColumn> arteryOnly(all.begin(), all.end() - 2);
  return withLV ? all : arteryOnly;
}

vtkSmartPointer<vtkTable> SegmentVtkTable(const std::vector<SegmentRow>& rows, bool withLV)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  for (const SegmentColumn& c : SegmentColumns(withLV))
  {
    vtkSmartPointer<vtkDataArray> column;
    if (std::string(c.type) == "int")
      column = vtkSmartPointer<vtkIntArray>::New();
    else
      column = vtkSmartPointer<vtkDoubleArray>::New();
    column->SetName(c.name);
    column->SetNumberOfTuples(vtkIdType(rows.size()));
    table->AddColumn(column);
  }
  for (vtkIdType r = 0; r < vtkIdType(rows.size()); ++r)
  {
    const SegmentRow& row = rows[r];
    const double values[] = {double(row.segmentId), double(row.arteryId), double(row.parentSegmentId), row.lengthMm,
                             row.meanRadiusMm, row.arteryVolumeMm3, row.arteryAreaMm2, row.territoryVolumeMm3,
                             row.territoryFraction};
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
      vtkDataArray::SafeDownCast(table->GetColumn(c))->SetTuple1(r, values[c]);
  }
  return table;
}

void WriteSegmentSchema(const HeartPipeline& heart, const std::string& path)
{
  std::ofstream schema(path);
  schema << "columnName\ttype\tunitLabel\tdescription\n";
  for (const SegmentColumn& c : SegmentColumns(heart.HasLV()))
    schema << c.name << '\t' << c.type << '\t' << c.unit << '\t' << c.description << '\n';
  schema.close();
  if (!schema)
    throw Error(path + ": could not be written");
}

void WriteResults(const std::string& dir, const HeartPipeline& heart, nlohmann::json summary)
{
  const std::vector<const ArteryPipeline*> arteries = heart.Arteries();
  // The LV's tets grid on a second core: building and writing it is two thirds of the writing (on the
  // sample 115 of 165 ms), the other files take the rest on this one. The AHA segments both LV files
  // carry are found once, by whichever asks first, under the pipeline's lock.
  std::exception_ptr lvError;
  std::thread lvGrid;
  if (heart.HasLV())
    lvGrid = std::thread([&] {
      try
      {
        WriteUnstructuredGrid(LVTetGrid(heart), dir + "/lv_territories.vtu");
      }
      catch (...)
      {
        lvError = std::current_exception();
      }
    });
  try
  {
    WritePolyData(CenterlinePolyData(arteries), dir + "/centerline.vtp");
    WritePolyData(ArterySurfacesPolyData(arteries), dir + "/arteries.vtp");
    if (heart.HasLV())
      WritePolyData(LVSurfacePolyData(heart), dir + "/lv_territories.vtp");
  }
  catch (...)
  {
    if (lvGrid.joinable())
      lvGrid.join();
    throw;
  }
  if (lvGrid.joinable())
    lvGrid.join();
  if (lvError)
    std::rethrow_exception(lvError);

  WriteSegmentTable(heart, dir + "/segments.tsv");
  WriteSegmentSchema(heart, dir + "/segments.schema.tsv");
  const bool lv = heart.HasLV();

  nlohmann::json list = nlohmann::json::array();
  for (const ArteryPipeline* a : arteries)
    list.push_back(ArterySummary(*a));
  summary["arteries"] = list;
  if (lv)
  {
    nlohmann::json stages = nlohmann::json::object();
    for (const char* s : {"check", "tets-lv", "segment-lv"})
    {
      const StageRecord& rec = heart.LVRecord(s);
      stages[s] = {{"size", rec.size}, {"ms", rec.milliseconds}, {"ran", rec.ran}};
    }
    summary["lv"] = {{"file", heart.LVFile()},
                     {"diagnostics", DiagnosticsJson(heart.LV().diagnostics)},
                     {"cells", heart.LV().tets.tets.size()},
                     {"volume_mm3", heart.LV().volume},
                     {"tets", LVTetsAsString(heart.LV().tetsMethod)},
                     {"assignment", AssignmentAsString(heart.Parameters().lvAssignment)},
                     {"no_territory_segments", heart.Parameters().noTerritorySegments},
                     {"stages", stages}};
    // The landmarks given for the AHA frame: `medialabc report` finds the same frame from them.
    const AhaLandmarks& aha = heart.Parameters().aha;
    nlohmann::json landmarks = nlohmann::json::object();
    for (const auto& [name, point] : {std::pair{"apex", &aha.apex}, {"base", &aha.base}, {"rv_insertion", &aha.rvInsertion}})
      if (*point)
        landmarks[name] = **point;
    if (!landmarks.empty())
      summary["lv"]["aha_landmarks_lps"] = landmarks;
  }
  std::ofstream json(dir + "/summary.json");
  json << summary.dump(2) << '\n';
  json.close();
  if (!json)
    throw Error(dir + "/summary.json: could not be written");
}

} // namespace medialabc
