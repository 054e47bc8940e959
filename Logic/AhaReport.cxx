// SPDX-License-Identifier: AGPL-3.0-or-later
#include "AhaReport.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <cctype>
#include <filesystem>
#include <fstream>

namespace medialabc {
namespace {

std::string ColumnSafe(const std::string& s)
{
  std::string out;
  for (char c : s)
    out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

const char* RingName(int segment)
{
  static const char* kRings[] = {"basal", "mid", "apical", "apex"};
  return kRings[AhaRing(segment)];
}

} // namespace

std::string AhaArteryName(const std::string& file, int index)
{
  const std::string model = "model '", scene = "' of the scene"; // how a scene's model is named as an input
  std::string name = std::filesystem::path(file).stem().string();
  if (file.size() > model.size() + scene.size() && file.rfind(model, 0) == 0 &&
      file.compare(file.size() - scene.size(), scene.size(), scene) == 0)
    name = file.substr(model.size(), file.size() - model.size() - scene.size());
  return name.empty() ? "artery" + std::to_string(index) : name;
}

std::vector<AhaBranch> MainBranches(const AxisForest& forest, const std::vector<std::string>& arteries,
                                    const std::vector<int>& ladPath, std::vector<int>& segmentBranch)
{
  const int segments = int(forest.segmentEnd.size());
  std::vector<int> parent(segments, -1), artery(segments, 0);
  for (int n = 0; n < forest.NodeCount(); ++n)
  {
    const int s = forest.segment[n], p = forest.parent[n];
    if (s < 0 || s >= segments)
      continue;
    artery[s] = forest.artery[n];
    if (p >= 0 && forest.segment[p] != s && forest.segment[p] >= 0)
      parent[s] = forest.segment[p]; // p is the junction, which belongs to the segment it ends
  }
  // The main branch starts at the segment whose parent is a root segment (or is the root segment).
  std::vector<int> start(segments, -1);
  for (int s = 0; s < segments; ++s)
  {
    int b = s;
    for (int guard = 0; parent[b] >= 0 && parent[parent[b]] >= 0 && guard < segments; ++guard)
      b = parent[b];
    start[s] = b;
  }
  const int ladSegment = ladPath.empty() ? -1 : forest.segment[ladPath.back()];
  std::vector<AhaBranch> branches;
  std::vector<int> index(segments, -1);
  segmentBranch.assign(segments, -1);
  for (int s = 0; s < segments; ++s)
  {
    const int b = start[s];
    if (index[b] < 0)
    {
      AhaBranch br;
      br.artery = artery[b];
      br.segment = b;
      br.trunk = parent[b] < 0;
      const std::string name = br.artery < int(arteries.size()) ? arteries[br.artery] : "artery" + std::to_string(br.artery);
      br.column = "Branch_" + ColumnSafe(name) + "_S" + std::to_string(b) + (br.trunk ? "_trunk" : "");
      br.label = name + (br.trunk ? " trunk S" : " S") + std::to_string(b);
      index[b] = int(branches.size());
      branches.push_back(br);
    }
    segmentBranch[s] = index[b];
  }
  if (ladSegment >= 0 && ladSegment < segments)
  {
    AhaBranch& lad = branches[segmentBranch[ladSegment]];
    lad.lad = true;
    lad.label += " (LAD)";
  }
  return branches;
}

AhaTable BuildAhaTable(const AxisForest& forest, const std::vector<std::string>& arteries, const AhaFrame& frame,
                       const std::vector<int>& tetNode, const std::vector<double>& tetVolume,
                       const std::vector<int>& tetSegment, const std::vector<int>* atRisk)
{
  AhaTable table;
  table.arteries = arteries;
  table.frame = frame;
  table.withRisk = atRisk != nullptr;
  int arteryCount = int(arteries.size());
  for (int a : forest.artery)
    arteryCount = std::max(arteryCount, a + 1);
  for (int a = int(table.arteries.size()); a < arteryCount; ++a)
    table.arteries.push_back("artery" + std::to_string(a));
  std::vector<int> segmentBranch;
  table.branches = MainBranches(forest, table.arteries, frame.ladPath, segmentBranch);
  table.rows.resize(17);
  for (int s = 0; s < 17; ++s)
  {
    table.rows[s].segment = s + 1;
    table.rows[s].arteryMm3.assign(arteryCount, 0.0);
    table.rows[s].branchMm3.assign(table.branches.size(), 0.0);
  }
  for (std::size_t t = 0; t < tetNode.size(); ++t)
  {
    const int aha = tetSegment[t];
    if (aha < 1 || aha > 17)
      continue;
    AhaRow& row = table.rows[aha - 1];
    const double v = tetVolume[t];
    const int g = tetNode[t];
    row.volumeMm3 += v;
    table.lvVolumeMm3 += v;
    if (g >= 0)
    {
      row.arteryMm3[forest.artery[g]] += v;
      const int s = forest.segment[g];
      if (s >= 0 && s < int(segmentBranch.size()))
        row.branchMm3[segmentBranch[s]] += v;
    }
    if (atRisk && (*atRisk)[t])
      row.atRiskMm3 += v;
  }
  for (AhaRow& row : table.rows)
    for (int b = 0; b < int(row.branchMm3.size()); ++b)
      if (row.branchMm3[b] > 0 && (row.supplying < 0 || row.branchMm3[b] > row.branchMm3[row.supplying]))
        row.supplying = b;
  return table;
}

AhaTable BuildAhaTable(const HeartPipeline& heart, const std::vector<int>* atRisk)
{
  const LVResult& lv = heart.LV();
  const AhaFrame& frame = heart.AhaFrameOfLV();
  std::vector<std::string> names;
  for (int a = 0; a < heart.ArteryCount(); ++a)
    names.push_back(AhaArteryName(heart.Artery(a).File(), a));
  return BuildAhaTable(heart.Forest(), names, frame, lv.tetNode, lv.tetVolume, heart.AhaSegmentsOfLV(), atRisk);
}

std::vector<AhaColumn> AhaColumns(const AhaTable& table)
{
  std::vector<AhaColumn> c = {
    {"Segment", "int", "", "AHA segment (Cerqueira et al. 2002), 1-17"},
    {"Name", "string", "", "the segment's name in the standard"},
    {"Ring", "string", "", "basal, mid, apical or apex"},
    {"Volume_mL", "double", "mL", "LV volume of the segment"},
    {"LVFraction", "double", "", "Volume_mL over the LV volume"}};
  for (std::size_t a = 0; a < table.arteries.size(); ++a)
    c.push_back({"Artery_" + ColumnSafe(table.arteries[a]), "double", "",
                 "share of the segment's volume supplied by artery " + std::to_string(a) + " (" + table.arteries[a] + ")"});
  for (const AhaBranch& b : table.branches)
    c.push_back({b.column, "double", "",
                 "share of the segment's volume supplied by main branch " + b.label +
                   (b.trunk ? " (the artery's root segment)" : " (segment " + std::to_string(b.segment) +
                                                                 " and its subtree)")});
  c.push_back({"SupplyingBranch", "string", "", "the main branch supplying the largest share"});
  c.push_back({"SupplyingFraction", "double", "", "that share"});
  if (table.withRisk)
  {
    c.push_back({"AtRisk_mL", "double", "mL", "volume of the segment at risk from the obstructions together"});
    c.push_back({"AtRiskFraction", "double", "", "AtRisk_mL over Volume_mL"});
  }
  return c;
}

vtkSmartPointer<vtkTable> AhaVtkTable(const AhaTable& table)
{
  auto t = vtkSmartPointer<vtkTable>::New();
  const std::vector<AhaColumn> columns = AhaColumns(table);
  const vtkIdType rows = vtkIdType(table.rows.size());
  for (const AhaColumn& c : columns)
  {
    vtkSmartPointer<vtkAbstractArray> a;
    if (c.type == "int")
      a = vtkSmartPointer<vtkIntArray>::New();
    else if (c.type == "double")
      a = vtkSmartPointer<vtkDoubleArray>::New();
    else
      a = vtkSmartPointer<vtkStringArray>::New();
    a->SetName(c.name.c_str());
    a->SetNumberOfTuples(rows);
    t->AddColumn(a);
  }
  auto share = [](double part, double whole) { return whole > 0 ? part / whole : 0.0; };
  for (vtkIdType r = 0; r < rows; ++r)
  {
    const AhaRow& row = table.rows[r];
    int c = 0;
    auto put = [&](const vtkVariant& v) { t->SetValue(r, c++, v); };
    put(row.segment);
    put(AhaSegmentName(row.segment));
    put(RingName(row.segment));
    put(row.volumeMm3 / 1000.0);
    put(share(row.volumeMm3, table.lvVolumeMm3));
    for (double v : row.arteryMm3)
      put(share(v, row.volumeMm3));
    for (double v : row.branchMm3)
      put(share(v, row.volumeMm3));
    put(vtkVariant(row.supplying < 0 ? std::string("none") : table.branches[row.supplying].label));
    put(row.supplying < 0 ? 0.0 : share(row.branchMm3[row.supplying], row.volumeMm3));
    if (table.withRisk)
    {
      put(row.atRiskMm3 / 1000.0);
      put(share(row.atRiskMm3, row.volumeMm3));
    }
  }
  return t;
}

void WriteAhaTable(const AhaTable& table, const std::string& tsvPath, const std::string& schemaPath)
{
  const std::vector<AhaColumn> columns = AhaColumns(table);
  const vtkSmartPointer<vtkTable> t = AhaVtkTable(table);
  std::ofstream tsv(tsvPath);
  tsv.precision(10);
  for (std::size_t c = 0; c < columns.size(); ++c)
    tsv << (c ? "\t" : "") << columns[c].name;
  tsv << '\n';
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < t->GetNumberOfColumns(); ++c)
    {
      const vtkVariant v = t->GetValue(r, c);
      tsv << (c ? "\t" : "");
      if (columns[c].type == "double")
        tsv << v.ToDouble();
      else
        tsv << v.ToString();
    }
    tsv << '\n';
  }
  tsv.close();
  std::ofstream schema(schemaPath);
  schema << "columnName\ttype\tunitLabel\tdescription\n";
  for (const AhaColumn& c : columns)
    schema << c.name << '\t' << c.type << '\t' << c.unit << '\t' << c.description << '\n';
  schema.close();
  if (!tsv || !schema)
    throw Error(tsvPath + ": could not be written");
}

AhaTable BuildAhaTable(const HeartPipeline& heart, const std::vector<Vec3>& obstructions)
{
  if (obstructions.empty())
    return BuildAhaTable(heart);
  const std::vector<int> risk = heart.Index().MarkAtRisk(heart.Index().QueryAll(obstructions).all, heart.LV().tetNode);
  return BuildAhaTable(heart, &risk);
}

} // namespace medialabc
