// SPDX-License-Identifier: AGPL-3.0-or-later
// What the AHA 17-segment report shows (issue 17), gathered from a `medialabc run` result folder before
// anything is drawn: the saved territories, each LV tet's AHA segment (as stored in lv_territories.vtu,
// or computed when landmarks are given), the myocardium at risk behind the obstruction points, the AHA
// table (Logic/AhaReport) and the run's summary.json. `medialabc report` and the workbench's Export
// report both draw from it, so they write the same files.
#pragma once

#include "AhaReport.h"
#include "AhaSegments.h"
#include "ResultReader.h"
#include "Territories.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace medialabc {

struct ReportData
{
  std::string result; // the result folder
  SavedResult saved;
  TetMesh lv;
  std::vector<double> tetVolume;
  std::vector<int> tetSegment;
  std::vector<Vec3> obstructions;
  AtRiskSummary risk;
  std::vector<int> tetAtRisk; // with obstructions
  AhaTable table;
  nlohmann::json summary; // the run's summary.json (empty if unreadable)
  AhaLandmarks landmarks;
  bool segmentsStored = false; // AHASegment read from lv_territories.vtu
};

/// Reads `result` and queries the obstructions (LPS mm). Throws Error: a result without an LV (it has no
/// AHA segments), a missing or bad file, an obstruction far from every artery, landmarks FindAhaFrame refuses.
ReportData GatherReport(const std::string& result, const std::vector<Vec3>& obstructions, const AhaLandmarks& landmarks);

/// The report's line on the sensitivity of the at-risk volume: the sweep `run --sensitivity` (or the
/// workbench) stored in summary.json, when it was made for the report's obstruction points.
std::string SensitivityLine(const ReportData& d);

/// The inputs, parameters and AHA frame, one line each, for the page's last section.
std::vector<std::string> InputLines(const ReportData& d);

/// `v` with `decimals` decimals, never "-0.0".
std::string Fixed(double v, int decimals);

/// "(x, y, z)" to 0.1 mm.
std::string FormatPoint(const Vec3& p);

} // namespace medialabc
