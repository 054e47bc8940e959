// SPDX-License-Identifier: AGPL-3.0-or-later
// How much the myocardium at risk depends on the two thresholds (issue 17): the pipeline re-run on its
// incremental path (from `shave`, or from `straighten` when only theta_max changes) at every setting of
// a grid of delta_min scales (x the value the run used: given or the mean of the delta_i) and theta_max
// percentiles, each obstruction queried at each setting. The chosen setting is the run's own.
#pragma once

#include "Types.h"

#include <nlohmann/json.hpp>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkSlicerMedialABCLogic;
class vtkTable;

namespace medialabc {

struct SensitivitySetting
{
  double deltaMinScale = 1.0;
  double thetaMaxPercentile = 0.0; // NaN on the chosen row when the run gave theta_max in degrees
  bool chosen = false;             // the run's own setting (the first row)
  std::vector<double> deltaMinMm, thetaMaxDegrees; // used, per artery
  int segments = 0;
  std::vector<double> atRiskMm3, atRiskFraction;   // per obstruction, in the order given
};

struct SensitivityGrid
{
  std::vector<double> deltaMinScales{0.5, 0.71, 1.0, 1.41, 2.0};
  std::vector<double> thetaMaxPercentiles{90, 92.5, 95, 97.5, 99};
};

/// The run's own setting, then every grid setting (scales outer, percentiles inner; a grid setting equal
/// to the run's own is not repeated). `logic` must hold results with an LV; afterwards it holds the run's
/// own parameters and results again (its last query is cleared). Throws Error when an Update() or a
/// query fails, or `obstructions` (LPS mm) is empty. O(settings x (later stages + queries)).
std::vector<SensitivitySetting> SweepSensitivity(vtkSlicerMedialABCLogic& logic, const std::vector<Vec3>& obstructions,
                                                 const SensitivityGrid& grid = {});

/// The settings as a table: DeltaMinScale, ThetaMaxPercentile, Chosen, DeltaMin_mm_A and ThetaMax_deg_A per
/// artery A, Segments, AtRisk_mm3_K and AtRiskFraction_K per obstruction K (1-based).
vtkSmartPointer<vtkTable> SensitivityTable(const std::vector<SensitivitySetting>& settings);

/// sensitivity.tsv and sensitivity.schema.tsv in `dir` (the table above, with units and descriptions).
/// Throws Error naming a file that cannot be written.
void WriteSensitivity(const std::string& dir, const std::vector<SensitivitySetting>& settings);

/// "17.0 mL, 15.8-18.1 mL over the sweep" for obstruction `k` (0-based).
std::string SensitivityRange(const std::vector<SensitivitySetting>& settings, int k);

/// summary.json's "sensitivity": the number of settings, the sweep's wall time, the obstruction points
/// it was made for (LPS mm), per obstruction its SensitivityRange, and the file holding it.
nlohmann::json SensitivitySummary(const std::vector<SensitivitySetting>& settings, const std::vector<Vec3>& obstructions,
                                  double milliseconds);

} // namespace medialabc
