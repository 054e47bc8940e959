// SPDX-License-Identifier: AGPL-3.0-or-later
// `medialabc query --result DIR --obstruction X,Y,Z ...`: the myocardium at risk from a saved result.
#include "Commands.h"

#include "Arguments.h"
#include "BifurcationLesion.h"
#include "MedialABCIO.h"
#include "OutputFolder.h"
#include "ResultReader.h"
#include "ResultWriter.h"
#include "Territories.h"

#include <nlohmann/json.hpp>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace medialabc;

namespace {

nlohmann::json AtRiskJson(const AtRisk& a, const AxisForest& forest)
{
  nlohmann::json j = {{"downstream_segments", a.downstreamSegments},
                      {"at_risk_volume_mm3", a.volumeMm3},
                      {"at_risk_fraction", a.fraction}};
  if (a.nodes.size() == 1)
  {
    const int g = a.nodes[0];
    j["node"] = forest.localNode[g];
    j["artery"] = forest.artery[g];
    j["segment"] = forest.segment[g];
    j["node_position"] = {forest.position[g][0], forest.position[g][1], forest.position[g][2]};
  }
  else
    j["segments"] = a.segments;
  return j;
}

/// The branch points next to an obstruction and, for a bifurcation lesion, the answer with and
/// without its side branches (README: "Lesions at a bifurcation").
nlohmann::json BifurcationJson(const BifurcationLesion& b, const TerritoryIndex& index)
{
  const AxisForest& f = index.Forest();
  auto point = [&](const NearBranchPoint& p) -> nlohmann::json {
    if (p.node < 0)
      return nullptr;
    const Vec3& x = f.position[p.node];
    return {{"node", f.localNode[p.node]}, {"artery", f.artery[p.node]}, {"position", {x[0], x[1], x[2]}},
            {"distance_mm", p.distanceMm}};
  };
  nlohmann::json j = {{"upstream_branch_point", point(b.upstream)},
                      {"downstream_branch_point", point(b.downstream)},
                      {"lesion", b.lesion}};
  if (b.lesion)
  {
    std::vector<int> segments;
    for (int c : b.sideBranchNodes)
      segments.push_back(f.segment[c]);
    const double lv = index.LVVolume() > 0 ? index.LVVolume() : 1.0;
    j["side_branch_segments"] = segments;
    j["at_risk_volume_with_side_branch_mm3"] = b.withSideBranchMm3;
    j["at_risk_fraction_with_side_branch"] = b.withSideBranchMm3 / lv;
    j["at_risk_volume_without_side_branch_mm3"] = b.withoutSideBranchMm3;
    j["at_risk_fraction_without_side_branch"] = b.withoutSideBranchMm3 / lv;
  }
  return j;
}

} // namespace

namespace medialabc::cli {

int Query(const std::vector<std::string>& args)
{
  std::string result, out;
  std::vector<Vec3> points;
  bool ras = false; // points given in RAS
  bool force = false;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
        throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--result")
      result = value();
    else if (a == "--obstruction")
      points.push_back(ParsePoint(value(), a));
    else if (a == "--out")
      out = value();
    else if (a == "--ras")
      ras = true;
    else if (a == "--force")
      force = true;
    else
      throw UsageError("unknown option '" + a + "'");
  }
  if (ras) // results are LPS
    for (Vec3& p : points)
      p = FlipRasLps(p);
  if (result.empty())
    throw UsageError("query needs --result DIR");
  if (points.empty())
    throw UsageError("query needs at least one --obstruction X,Y,Z");

  const OutputPolicy policy{force, {result + "/summary.json"}, {}};
  if (!out.empty())
    RequireOutputFolder(out, policy);
  const SavedResult saved = ReadSavedResult(result);
  const TerritoryIndex& index = *saved.index;
  const AtRiskSummary summary = index.QueryAll(points);
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const AtRisk& single = summary.single[k];
    nlohmann::json j = AtRiskJson(single, index.Forest());
    j["point"] = {points[k][0], points[k][1], points[k][2]};
    j["distance_mm"] = single.distanceMm;
    j["bifurcation"] = BifurcationJson(single.bifurcation, index);
    list.push_back(j);
  }
  const AtRisk& all = summary.all;
  const nlohmann::json answer = {{"result", result},
                                 {"lv_volume_mm3", index.LVVolume()},
                                 {"obstructions", list},
                                 {"union", AtRiskJson(all, index.Forest())}};
  if (!out.empty())
    WriteOutputFolder(out, "medialabc query", [&](const std::string& dir) {
      vtkNew<vtkIntArray> risk;
      risk->SetName("AtRisk");
      const std::vector<int> marked = index.MarkAtRisk(all, saved.tetNode);
      risk->SetNumberOfValues(vtkIdType(marked.size()));
      for (std::size_t t = 0; t < marked.size(); ++t)
        risk->SetValue(vtkIdType(t), marked[t]);
      vtkNew<vtkUnstructuredGrid> grid;
      grid->ShallowCopy(saved.lvTets);
      grid->GetCellData()->AddArray(risk);
      grid->GetCellData()->SetActiveScalars("AtRisk");
      WriteUnstructuredGrid(grid, dir + "/at_risk.vtu");
      std::ofstream(dir + "/query.json") << answer.dump(2) << '\n';
    }, policy);
  std::cout << answer.dump(2) << std::endl;
  return 0;
}

} // namespace medialabc::cli
