// SPDX-License-Identifier: AGPL-3.0-or-later
// The scene nodes the panel edits besides the parameter node: a roots markups node per artery, the
// obstruction points, the manual split points; and the result tables as the report's text.
#pragma once

#include "Types.h"

#include <QString>

#include <string>
#include <vector>

class vtkMRMLMedialABCScene;
namespace medialabc {
struct MRMLMarkups;
}

namespace qSlicerMedialABCSceneNodes {

/// Model nodes that are not outputs of the module.
std::vector<std::string> InputModelIDs(vtkMRMLMedialABCScene* scene);
/// A new, empty roots markups node for an artery model, named after it.
std::string AddRootsNode(vtkMRMLMedialABCScene* scene, const std::string& modelID);
/// The parameter node's obstruction points; made and referenced when missing and `create`, else empty.
std::string ObstructionsNode(vtkMRMLMedialABCScene* scene, bool create);
/// The split points node (found by name); made when missing and `create`, else empty.
std::string SplitPointsNode(vtkMRMLMedialABCScene* scene, bool create);
/// Replaces a markups node's points, labelled LABEL-1, LABEL-2, ...
void SetMarkupsPoints(medialabc::MRMLMarkups& markups, const std::vector<medialabc::Vec3>& points, const std::string& label);
/// The segment and at-risk tables of the parameter node as tab-separated text, each under "# NAME".
QString ReportTables(vtkMRMLMedialABCScene* scene);

} // namespace qSlicerMedialABCSceneNodes
