// SPDX-License-Identifier: AGPL-3.0-or-later
// A fiducial list's file as Slicer 5's vtkMRMLMarkupsJsonStorageNode writes it: .mrk.json, markups
// schema v1.0.3, one "Fiducial" markup with its control points and display properties.
#pragma once

#include "vtkMRMLMedialABCScene.h"

#include <string>

namespace medialabc::mrml {

/// Writes `markups` to `path` as Slicer writes it (every field, 4-space indent, final newline); a point
/// without a label is labelled NAME-K. Throws Error naming `path` on failure.
void WriteMarkupsJsonFile(const MRMLMarkups& markups, const std::string& path);

/// Reads the first markup of a .mrk.json file: points, labels, coordinateSystem, locked, and the
/// display's visibility, opacity, colours and glyph scale; id and name stay empty. Throws Error naming
/// `path` when it is not JSON, not a fiducial list, or its frame is not LPS or RAS.
MRMLMarkups ReadMarkupsJsonFile(const std::string& path);

} // namespace medialabc::mrml
