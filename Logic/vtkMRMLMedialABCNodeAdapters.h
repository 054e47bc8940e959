// SPDX-License-Identifier: AGPL-3.0-or-later
// Node adapters: host data <-> the core, and pipeline results -> scene nodes.
//   model (vtkPolyData in LPS or RAS)   <-> SurfaceMesh (LPS)
//   markups fiducial list               <-> root / obstruction points (LPS)
//   parameter node                      <-> ArteryParameters + HeartParameters
//   HeartPipeline results               -> centerline, artery and LV territory models, at-risk models,
//                                          the segment table, the at-risk table and the segment colours
#pragma once

#include "HeartPipeline.h"
#include "ResultWriter.h"
#include "vtkMRMLMedialABCScene.h"

class vtkSlicerMedialABCLogic;

namespace medialabc {

struct AhaTable;

/// The surface in LPS (a RAS model is flipped). Throws Error naming the model if it has no triangles.
SurfaceMesh SurfaceFromModel(const MRMLModel& model);
/// An LPS model of the surface, points in double precision so that the core reads back the same numbers.
MRMLModel ModelFromSurface(const SurfaceMesh& mesh, const std::string& name);

/// The points in LPS.
std::vector<Vec3> PointsFromMarkups(const MRMLMarkups& markups);
/// An LPS fiducial list, labels `labelPrefix`-1, -2, ...
MRMLMarkups MarkupsFromPoints(const std::vector<Vec3>& points, const std::string& name, const std::string& labelPrefix);

/// Thresholds, assignment, no-territory segments, prune / recenter / repair.
void SetParameterNode(vtkMRMLMedialABCParameterNode* node, const ArteryParameters& artery, const HeartParameters& heart);
/// The parameters the node describes; rootPoints and splitPoints are left empty.
ArteryParameters GetArteryParameters(vtkMRMLMedialABCParameterNode* node);
HeartParameters GetHeartParameters(vtkMRMLMedialABCParameterNode* node);

/// What a run needs: input meshes (LPS, mm), each artery's roots, obstruction points, parameters.
struct RunInputs
{
  struct Artery
  {
    std::string name, file; // file: where the mesh came from, for messages and summary.json
    SurfaceMesh mesh;
    std::vector<Vec3> roots;
  };
  std::vector<Artery> arteries;
  bool hasLV = false;
  std::string lvName = "LV", lvFile;
  SurfaceMesh lv;
  std::vector<Vec3> obstructions;
  ArteryParameters common; // rootPoints unused: each artery has its own
  HeartParameters heart;
};

/// Puts the inputs into the scene (input models, one root list per artery, the obstruction list) and
/// references them from its parameter node, replacing earlier inputs.
void SetSceneInputs(vtkMRMLMedialABCScene* scene, const RunInputs& inputs);
/// The inverse. Throws Error when the parameter node misses an input or references the wrong node kind.
RunInputs GetSceneInputs(vtkMRMLMedialABCScene* scene);

/// Hands the inputs to a pipeline that has none yet; artery k is named "artery<k>", as `medialabc run`
/// names it.
void SetPipelineInputs(HeartPipeline& heart, const RunInputs& inputs);

/// Colours of the segments (index = SegmentId, the palette of scripts/render_result.py), then the
/// colours of Fig. 20 (scripts/render_territories.py): myocardium at risk (dark green, index
/// `segments`), at-risk artery (light grey, `segments` + 1), and the pastel territories around the
/// myocardium at risk (`segments` + 2 + SegmentId).
MRMLColorTable SegmentColorTable(int segments);
/// segments.tsv as a table node.
MRMLTable SegmentTable(const std::vector<SegmentRow>& rows, bool withLV);

/// Output nodes from a pipeline that ran (`heart.Update()`), replacing the parameter node's earlier
/// outputs. With obstructions (they need an LV) also the at-risk models and table. Throws Error when an
/// obstruction lies more than 5 mm from every artery. With an LV, the AHA table it adds goes to `aha`
/// too (when given), or why there is none to `ahaError` (the panel's bull's-eye draws from them).
void SetSceneResults(vtkMRMLMedialABCScene* scene, const HeartPipeline& heart, const std::vector<Vec3>& obstructions,
                     AhaTable* aha = nullptr, std::string* ahaError = nullptr);
/// The same from the logic's last Update(), which must have succeeded (else throws Error): what the
/// module panel publishes.
void SetSceneResults(vtkMRMLMedialABCScene* scene, vtkSlicerMedialABCLogic* logic, const std::vector<Vec3>& obstructions,
                     AhaTable* aha = nullptr, std::string* ahaError = nullptr);

} // namespace medialabc
