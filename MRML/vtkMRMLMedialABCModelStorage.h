// SPDX-License-Identifier: AGPL-3.0-or-later
// A model's file as Slicer's vtkMRMLModelStorageNode writes it: VTK XML PolyData (.vtp) with the SPACE
// field-data string that names the frame of its points (LPS or RAS) and the model's active scalars.
#pragma once

#include "vtkMRMLMedialABCScene.h"

#include <string>

namespace medialabc::mrml {

/// Writes model.polyData to `path` tagged with model.coordinateSystem. The caller's data is left as it
/// is: a SPACE array of its own is replaced in the file only. Throws Error naming `path` on failure.
void WriteModelFile(const MRMLModel& model, const std::string& path);

/// Reads a .vtp model: polyData without its SPACE tag, and coordinateSystem from that tag, or
/// `defaultSpace` (the storage node's coordinateSystem) when the file has none; id, name and display
/// keep their defaults. Throws Error naming `path` when the file is missing, is not VTK XML PolyData or
/// its frame is not LPS or RAS.
MRMLModel ReadModelFile(const std::string& path, const std::string& defaultSpace);

} // namespace medialabc::mrml
