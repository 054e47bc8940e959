// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SensitivitySweep.h"

#include "ArteryPipeline.h"
#include "HeartPipeline.h"
#include "vtkSlicerMedialABCLogic.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace medialabc {
namespace {

/// The logic's results at its current parameters, queried at `points`.
SensitivitySetting Measure(vtkSlicerMedialABCLogic& logic, vtkPoints* points)
{
  if (!logic.Update())
    throw Error(std::string("sensitivity: ") + logic.GetLastErrorMessage());
  if (!logic.Query(points))
    throw Error(std::string("sensitivity: ") + logic.GetLastErrorMessage());
  SensitivitySetting s;
  const HeartPipeline& heart = logic.GetPipeline();
  for (int a = 0; a < heart.ArteryCount(); ++a)
  {
    const ArteryResult& r = heart.Artery(a).Result();
    s.deltaMinMm.push_back(r.deltaMin);
    s.thetaMaxDegrees.push_back(r.thetaMax);
  }
  s.segments = int(heart.Forest().segmentEnd.size());
  for (int k = 0; k < logic.GetNumberOfObstructions(); ++k)
  {
    s.atRiskMm3.push_back(logic.GetObstructionAtRiskVolume(k));
    s.atRiskFraction.push_back(s.atRiskMm3.back() / heart.LV().volume);
  }
  return s;
}

struct Column
{
  std::string name, type, unit, description;
};

std::vector<Column> Columns(const std::vector<SensitivitySetting>& settings)
{
  std::vector<Column> c{{"DeltaMinScale", "double", "", "delta_min as a multiple of the run's own"},
                        {"ThetaMaxPercentile", "double", "", "theta_max's percentile of the nodal-angle fit (nan: given in degrees)"},
                        {"Chosen", "int", "", "1 for the run's own setting"}};
  const std::size_t arteries = settings.empty() ? 0 : settings[0].deltaMinMm.size();
  for (std::size_t a = 0; a < arteries; ++a)
  {
    c.push_back({"DeltaMin_mm_" + std::to_string(a), "double", "mm", "delta_min used for artery " + std::to_string(a)});
    c.push_back({"ThetaMax_deg_" + std::to_string(a), "double", "deg", "theta_max used for artery " + std::to_string(a)});
  }
  c.push_back({"Segments", "int", "", "segments of all arteries"});
  const std::size_t obstructions = settings.empty() ? 0 : settings[0].atRiskMm3.size();
  for (std::size_t k = 1; k <= obstructions; ++k)
  {
    c.push_back({"AtRisk_mm3_" + std::to_string(k), "double", "mm3", "LV volume at risk behind obstruction " + std::to_string(k)});
    c.push_back({"AtRiskFraction_" + std::to_string(k), "double", "", "that volume over the LV volume"});
  }
  return c;
}

std::vector<double> Values(const SensitivitySetting& s)
{
  std::vector<double> v{s.deltaMinScale, s.thetaMaxPercentile, s.chosen ? 1.0 : 0.0};
  for (std::size_t a = 0; a < s.deltaMinMm.size(); ++a)
    v.push_back(s.deltaMinMm[a]), v.push_back(s.thetaMaxDegrees[a]);
  v.push_back(double(s.segments));
  for (std::size_t k = 0; k < s.atRiskMm3.size(); ++k)
    v.push_back(s.atRiskMm3[k]), v.push_back(s.atRiskFraction[k]);
  return v;
}

std::string Text(double v, const std::string& type)
{
  if (std::isnan(v))
    return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, type == "int" ? "%.0f" : "%.17g", v);
  return buffer;
}

} // namespace

std::vector<SensitivitySetting> SweepSensitivity(vtkSlicerMedialABCLogic& logic, const std::vector<Vec3>& obstructions,
                                                 const SensitivityGrid& grid)
{
  if (obstructions.empty())
    throw Error("sensitivity: give at least one obstruction point");
  if (!logic.GetPipeline().HasLV())
    throw Error("sensitivity: the myocardium at risk needs an LV");
  vtkNew<vtkPoints> points;
  for (const Vec3& p : obstructions)
    points->InsertNextPoint(p.data());
  ArteryParameters own;
  HeartParameters heart;
  logic.GetParameters(own, heart);

  std::vector<SensitivitySetting> settings{Measure(logic, points)};
  settings[0].chosen = true;
  settings[0].deltaMinScale = own.deltaMinScale;
  settings[0].thetaMaxPercentile = own.thetaMaxDegrees ? std::numeric_limits<double>::quiet_NaN() : own.thetaMaxPercentile;
  try
  {
    for (double scale : grid.deltaMinScales)
      for (double percentile : grid.thetaMaxPercentiles)
      {
        if (scale == own.deltaMinScale && !own.thetaMaxDegrees && percentile == own.thetaMaxPercentile)
          continue;
        ArteryParameters p = own;
        p.deltaMinScale = own.deltaMinScale * scale;
        p.thetaMaxDegrees.reset();
        p.thetaMaxPercentile = percentile;
        logic.SetParameters(p, heart);
        settings.push_back(Measure(logic, points));
        settings.back().deltaMinScale = scale;
        settings.back().thetaMaxPercentile = percentile;
      }
  }
  catch (...)
  {
    logic.SetParameters(own, heart);
    logic.Update();
    throw;
  }
  logic.SetParameters(own, heart);
  if (!logic.Update())
    throw Error(std::string("sensitivity: ") + logic.GetLastErrorMessage());
  return settings;
}

vtkSmartPointer<vtkTable> SensitivityTable(const std::vector<SensitivitySetting>& settings)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  const std::vector<Column> columns = Columns(settings);
  for (const Column& c : columns)
  {
    vtkSmartPointer<vtkDataArray> column;
    if (c.type == "int")
      column = vtkSmartPointer<vtkIntArray>::New();
    else
      column = vtkSmartPointer<vtkDoubleArray>::New();
    column->SetName(c.name.c_str());
    column->SetNumberOfTuples(vtkIdType(settings.size()));
    table->AddColumn(column);
  }
  for (std::size_t r = 0; r < settings.size(); ++r)
  {
    const std::vector<double> v = Values(settings[r]);
    for (std::size_t c = 0; c < v.size(); ++c)
      vtkDataArray::SafeDownCast(table->GetColumn(vtkIdType(c)))->SetTuple1(vtkIdType(r), v[c]);
  }
  return table;
}

void WriteSensitivity(const std::string& dir, const std::vector<SensitivitySetting>& settings)
{
  const std::vector<Column> columns = Columns(settings);
  const std::string tsv = dir + "/sensitivity.tsv", schemaPath = dir + "/sensitivity.schema.tsv";
  std::ofstream out(tsv);
  for (std::size_t c = 0; c < columns.size(); ++c)
    out << (c ? "\t" : "") << columns[c].name;
  out << '\n';
  for (const SensitivitySetting& s : settings)
  {
    const std::vector<double> v = Values(s);
    for (std::size_t c = 0; c < v.size(); ++c)
      out << (c ? "\t" : "") << Text(v[c], columns[c].type);
    out << '\n';
  }
  out.close();
  if (!out)
    throw Error(tsv + ": could not be written");
  std::ofstream schema(schemaPath);
  schema << "columnName\ttype\tunitLabel\tdescription\n";
  for (const Column& c : columns)
    schema << c.name << '\t' << c.type << '\t' << c.unit << '\t' << c.description << '\n';
  schema.close();
  if (!schema)
    throw Error(schemaPath + ": could not be written");
}

std::string SensitivityRange(const std::vector<SensitivitySetting>& settings, int k)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, own = 0;
  for (const SensitivitySetting& s : settings)
  {
    const double v = s.atRiskMm3.at(std::size_t(k)) / 1000;
    lo = std::min(lo, v), hi = std::max(hi, v);
    if (s.chosen)
      own = v;
  }
  char text[96];
  std::snprintf(text, sizeof text, "%.1f mL, %.1f-%.1f mL over the sweep", own, lo, hi);
  return text;
}

nlohmann::json SensitivitySummary(const std::vector<SensitivitySetting>& settings, const std::vector<Vec3>& obstructions,
                                  double milliseconds)
{
  nlohmann::json ranges = nlohmann::json::array();
  for (std::size_t k = 0; k < obstructions.size(); ++k)
    ranges.push_back(SensitivityRange(settings, int(k)));
  return {{"settings", settings.size()}, {"ms", milliseconds}, {"obstructions_lps", obstructions},
          {"at_risk", ranges}, {"file", "sensitivity.tsv"}};
}

} // namespace medialabc
