// SPDX-License-Identifier: AGPL-3.0-or-later
// VTK XML data files tagged with their frame (the SPACE field-data string 3D Slicer reads): the result
// folder's and the MRML scene's models.
#pragma once

#include <string>

class vtkPolyData;
class vtkUnstructuredGrid;

namespace medialabc {

/// Writes an XML PolyData file with the SPACE field-data tag; throws Error on failure.
void WritePolyData(vtkPolyData* polyData, const std::string& path, const std::string& space = "LPS");

/// Writes an XML UnstructuredGrid file with the SPACE field-data tag; throws Error on failure.
void WriteUnstructuredGrid(vtkUnstructuredGrid* grid, const std::string& path, const std::string& space = "LPS");

} // namespace medialabc
