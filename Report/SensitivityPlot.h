// SPDX-License-Identifier: AGPL-3.0-or-later
// sensitivity.png of `medialabc run --sensitivity`: per obstruction a heat map of the myocardium at risk
// (mL) over the delta_min scales (columns) and the theta_max percentiles (rows), the run's own setting
// outlined. Drawn with QPainter (needs a QGuiApplication). Part of the report library (Qt 5 Gui).
#pragma once

#include "SensitivitySweep.h"

#include <string>
#include <vector>

namespace medialabc {

/// Throws Error naming `path` when it cannot be written.
void WriteSensitivityPng(const std::vector<SensitivitySetting>& settings, const std::string& path);

} // namespace medialabc
