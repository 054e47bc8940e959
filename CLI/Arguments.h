// SPDX-License-Identifier: AGPL-3.0-or-later
// Command-line values shared by `medialabc` and the Slicer CLI module `MedialABCTerritories`.
#pragma once

#include "AhaSegments.h"
#include "Types.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace medialabc {

/// A command line that cannot be understood (exit status 2, usage printed).
struct UsageError : Error
{
  using Error::Error;
};

/// "X,Y,Z" (mm, finite, within ±kCoordinateLimitMm); `axes` names them in the message ("X,Y,Z" or "R,A,S").
inline Vec3 ParsePoint(const std::string& text, const std::string& option, const std::string& axes = "X,Y,Z")
{
  Vec3 p{};
  std::istringstream in(text);
  char comma1 = 0, comma2 = 0;
  if (!(in >> p[0] >> comma1 >> p[1] >> comma2 >> p[2]) || comma1 != ',' || comma2 != ',' || !(in >> std::ws).eof() ||
      !SaneCoordinates(p))
    throw UsageError(option + " expects " + axes + " in mm (finite, within +-100000), got '" + text + "'");
  return p;
}

/// A finite number.
inline double ParseNumber(const std::string& text, const std::string& option)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw UsageError(option + " expects a number, got '" + text + "'");
  return v;
}

/// `--apex`, `--base`, `--rv-insertion X,Y,Z` (`run` and `report`) into `landmarks`, the point from
/// `value()`; false, and nothing read, for any other option.
template <class Value>
bool ParseLandmarkOption(const std::string& option, Value value, AhaLandmarks& landmarks)
{
  std::optional<Vec3>* target = option == "--apex"           ? &landmarks.apex
                                : option == "--base"          ? &landmarks.base
                                : option == "--rv-insertion"  ? &landmarks.rvInsertion
                                                              : nullptr;
  if (target)
    *target = ParsePoint(value(), option);
  return target != nullptr;
}

} // namespace medialabc
