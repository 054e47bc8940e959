// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ReportData.h"

#include "MedialABCIO.h"
#include "Tetrahedralization.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkUnstructuredGrid.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace medialabc {

namespace {

/// The LV tets of the saved result as a core mesh (ReadSavedResult has checked them).
TetMesh LVMesh(vtkUnstructuredGrid* grid)
{
  TetMesh m;
  m.points.resize(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
    grid->GetPoint(i, m.points[i].data());
  m.tets.resize(grid->GetNumberOfCells());
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    grid->GetCellPoints(c, n, ids);
    for (int k = 0; k < 4; ++k)
      m.tets[c][k] = int(ids[k]);
  }
  return m;
}

/// The arteries' names (AhaArteryName) from summary.json's files, else artery0, ...
std::vector<std::string> ArteryNames(const nlohmann::json& summary, int count)
{
  std::vector<std::string> names;
  for (int a = 0; a < count; ++a)
  {
    std::string file;
    if (summary.contains("arteries") && summary["arteries"].is_array() && a < int(summary["arteries"].size()))
    {
      const nlohmann::json& j = summary["arteries"][a];
      if (j.contains("file") && j["file"].is_string())
        file = j["file"].get<std::string>();
    }
    names.push_back(AhaArteryName(file, a));
  }
  return names;
}

/// summary.json's lv.aha_landmarks_lps: the landmarks `run --apex/--base/--rv-insertion` was given.
AhaLandmarks RunLandmarks(const nlohmann::json& summary, const std::string& file)
{
  AhaLandmarks l;
  if (!summary.contains("lv") || !summary["lv"].is_object() || !summary["lv"].contains("aha_landmarks_lps"))
    return l;
  const nlohmann::json& j = summary["lv"]["aha_landmarks_lps"];
  for (const auto& [name, point] : {std::pair{"apex", &l.apex}, {"base", &l.base}, {"rv_insertion", &l.rvInsertion}})
    if (j.is_object() && j.contains(name))
    {
      const nlohmann::json& v = j[name];
      if (!(v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number()))
        throw Error(file + ": lv.aha_landmarks_lps." + name + " is not three numbers");
      *point = Vec3{v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
      if (!std::isfinite((**point)[0] + (**point)[1] + (**point)[2]))
        throw Error(file + ": lv.aha_landmarks_lps." + name + " is not finite");
    }
  return l;
}

} // namespace

std::string Fixed(double v, int decimals)
{
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals))
    v = 0.0; // no "-0.0"
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

std::string FormatPoint(const Vec3& p)
{
  return "(" + Fixed(p[0], 1) + ", " + Fixed(p[1], 1) + ", " + Fixed(p[2], 1) + ")";
}

/// The report's line on the sensitivity of the at-risk volume: the sweep `run --sensitivity` stored in
/// summary.json, when it was made for the report's obstruction points.
std::string SensitivityLine(const ReportData& d)
{
  const std::string what = "Sensitivity of the at-risk volume to delta_min (x 0.5-2) and the theta_max percentile (90-99): ";
  if (d.obstructions.empty())
    return what + "no obstruction given";
  if (!d.summary.contains("sensitivity"))
    return what + "not computed (medialabc run --sensitivity with these obstruction points computes it)";
  const nlohmann::json& s = d.summary["sensitivity"];
  bool same = s.contains("obstructions_lps") && s["obstructions_lps"].is_array() &&
              s["obstructions_lps"].size() == d.obstructions.size() && s.contains("at_risk") &&
              s["at_risk"].is_array() && s["at_risk"].size() == d.obstructions.size();
  for (std::size_t k = 0; same && k < d.obstructions.size(); ++k)
    for (int c = 0; same && c < 3; ++c)
    {
      const nlohmann::json& v = s["obstructions_lps"][k];
      same = v.is_array() && v.size() == 3 && v[c].is_number() && std::abs(v[c].get<double>() - d.obstructions[k][c]) < 1e-6;
    }
  if (!same)
    return what + "the run's sweep was for other obstruction points (medialabc run --sensitivity with these computes it)";
  std::string line = what;
  for (std::size_t k = 0; k < d.obstructions.size(); ++k)
    line += (k ? "; " : "") + std::string("obstruction ") + std::to_string(k + 1) + ": " +
            (s["at_risk"][k].is_string() ? s["at_risk"][k].get<std::string>() : "?");
  if (s.contains("settings") && s["settings"].is_number())
    line += " (" + std::to_string(s["settings"].get<int>()) + " settings)";
  return line;
}

ReportData GatherReport(const std::string& result, const std::vector<Vec3>& obstructions, const AhaLandmarks& landmarks)
{
  namespace fs = std::filesystem;
  if (fs::is_directory(result) && fs::exists(result + "/centerline.vtp") && !fs::exists(result + "/lv_territories.vtu"))
    throw Error(result + ": the result has no LV (the run had no --lv), so it has no AHA segments to report");
  ReportData d;
  d.result = result;
  d.obstructions = obstructions;
  d.landmarks = landmarks;
  d.saved = ReadSavedResult(result);
  d.lv = LVMesh(d.saved.lvTets);
  d.tetVolume.resize(d.lv.tets.size());
  for (std::size_t t = 0; t < d.lv.tets.size(); ++t)
    d.tetVolume[t] = TetVolume(d.lv, int(t));
  try
  {
    std::ifstream in(result + "/summary.json");
    d.summary = nlohmann::json::parse(in);
  }
  catch (const std::exception&)
  {
    d.summary = nlohmann::json::object();
  }
  const AxisForest& forest = d.saved.index->Forest();
  const bool given = landmarks.Any();
  if (!given) // the run's own landmarks, which placed the stored AHASegment
    d.landmarks = RunLandmarks(d.summary, result + "/summary.json");
  const AhaFrame frame = FindAhaFrame(d.lv, forest, d.landmarks);
  vtkDataArray* stored = d.saved.lvTets->GetCellData()->GetArray("AHASegment");
  if (!given && stored && stored->GetNumberOfComponents() == 1 &&
      stored->GetNumberOfTuples() == vtkIdType(d.lv.tets.size()))
  {
    d.tetSegment.resize(d.lv.tets.size());
    for (std::size_t t = 0; t < d.lv.tets.size(); ++t)
    {
      const double v = stored->GetTuple1(vtkIdType(t));
      if (!(v >= 1 && v <= 17 && v == std::floor(v)))
        throw Error(result + "/lv_territories.vtu: AHASegment of cell " + std::to_string(t) + " is not 1-17");
      d.tetSegment[t] = int(v);
    }
    d.segmentsStored = true;
  }
  else
    d.tetSegment = AhaSegments(d.lv, frame);
  int arteries = 0;
  for (int a : forest.artery)
    arteries = std::max(arteries, a + 1);
  const TerritoryIndex& index = *d.saved.index;
  if (!obstructions.empty())
  {
    d.risk = index.QueryAll(obstructions);
    d.tetAtRisk = index.MarkAtRisk(d.risk.all, d.saved.tetNode);
  }
  d.table = BuildAhaTable(forest, ArteryNames(d.summary, arteries), frame, d.saved.tetNode, d.tetVolume, d.tetSegment,
                          obstructions.empty() ? nullptr : &d.tetAtRisk);
  return d;
}

std::vector<std::string> InputLines(const ReportData& d)
{
  std::vector<std::string> lines;
  const nlohmann::json& s = d.summary;
  lines.push_back("Result folder: " + d.result);
  if (s.contains("arteries") && s["arteries"].is_array())
    for (std::size_t a = 0; a < s["arteries"].size(); ++a)
    {
      const nlohmann::json& j = s["arteries"][a];
      std::string line = "Artery " + std::to_string(a) + " (" + d.table.arteries[a] + "): " + j.value("file", std::string("?"));
      if (j.contains("thresholds") && j["thresholds"].is_object())
      {
        const nlohmann::json& t = j["thresholds"];
        line += "; delta_min " + Fixed(t.value("delta_min", 0.0), 2) + (t.value("delta_min_auto", false) ? " (auto)" : "") +
                ", theta_max " + Fixed(t.value("theta_max_deg", 0.0), 1) + " deg";
        if (t.contains("theta_max_percentile") && t["theta_max_percentile"].is_number())
          line += " (percentile " + Fixed(t["theta_max_percentile"].get<double>(), 0) + ")";
      }
      line += "; assignment " + j.value("assignment", std::string("?"));
      lines.push_back(line);
    }
  if (s.contains("lv") && s["lv"].is_object())
    lines.push_back("LV: " + s["lv"].value("file", std::string("?")) + ", " +
                    std::to_string(s["lv"].value("cells", 0)) + " tets, assignment " +
                    s["lv"].value("assignment", std::string("?")));
  const AhaFrame& f = d.table.frame;
  lines.push_back("AHA frame: long axis from the " + f.axisFrom + ", apex " + FormatPoint(f.apex) + ", base centre " +
                  FormatPoint(f.BaseCentre()) + ", cavity tip " + Fixed(f.cavityTipMm, 1) + " mm above the apex");
  lines.push_back("Anterior RV insertion from the " + f.rvFrom +
                  (f.rvFrom == "LAD" ? " (the path to the most apical axis node, its course 30-80 % up the LV)" : "") +
                  "; segments " + (d.segmentsStored ? "as stored in lv_territories.vtu" : "computed for this report"));
  return lines;
}

} // namespace medialabc
