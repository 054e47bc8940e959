// SPDX-License-Identifier: AGPL-3.0-or-later
// A discrete colour table's file as Slicer's vtkMRMLColorTableStorageNode writes it (.ctbl): two
// comment lines, then one "index name r g b a" line per colour, components 0-255.
#pragma once

#include "vtkMRMLMedialABCScene.h"

#include <string>

namespace medialabc::mrml {

/// Writes `colorTable` to `path`; the first comment line names the file as `fileName` (the scene gives
/// the path relative to its folder, Data/NAME.ctbl). Spaces in entry names become '_'. Throws Error
/// naming `path` on failure.
void WriteColorTableFile(const MRMLColorTable& colorTable, const std::string& path, const std::string& fileName);

/// Reads a .ctbl file (components rounded to integers); id and name stay empty. Throws Error naming
/// `path` and the line when a line is not "index name r g b a" with components 0-255 and indices
/// increasing from 0.
MRMLColorTable ReadColorTableFile(const std::string& path);

} // namespace medialabc::mrml
