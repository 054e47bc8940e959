// SPDX-License-Identifier: AGPL-3.0-or-later
// Reads a `medialabc run` result folder back into the territory index, so `medialabc query` answers
// from the saved files exactly as the run would have in process.
#pragma once

#include "Territories.h"
#include "Types.h"

#include <memory>
#include <string>
#include <vtkSmartPointer.h>

class vtkUnstructuredGrid;

namespace medialabc {

struct SavedResult
{
  std::unique_ptr<TerritoryIndex> index;
  vtkSmartPointer<vtkUnstructuredGrid> lvTets; // lv_territories.vtu as read
  std::vector<int> tetNode;                    // per LV tet: node id of the index's forest
};

/// The forest comes from centerline.vtp (point id = node id: consecutive points of a polyline are
/// parent and child, the first point of a root segment is a root), the per-node volumes from
/// lv_territories.vtu (NodeId + ArteryId of each tet). Throws Error naming the missing or bad file.
SavedResult ReadSavedResult(const std::string& dir);

} // namespace medialabc
