// SPDX-License-Identifier: AGPL-3.0-or-later
// The result folder of `medialabc run` (docs/DESIGN.md's contract): centerline.vtp, arteries.vtp,
// segments.tsv + segments.schema.tsv, summary.json.
#pragma once

#include "ArteryPipeline.h"
#include "HeartPipeline.h"
#include "IO/TaggedWriter.h" // WritePolyData, WriteUnstructuredGrid

#include <nlohmann/json.hpp>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;
class vtkTable;
class vtkUnstructuredGrid;

namespace medialabc {

/// One row of segments.tsv. SegmentId is global over all arteries, in artery order.
struct SegmentRow
{
  int segmentId = 0, arteryId = 0, parentSegmentId = -1;
  double lengthMm = 0, meanRadiusMm = 0, arteryVolumeMm3 = 0, arteryAreaMm2 = 0;
  double territoryVolumeMm3 = 0, territoryFraction = 0; // with an LV only
};

/// First global SegmentId of each artery.
std::vector<int> SegmentOffsets(const std::vector<const ArteryPipeline*>& arteries);

std::vector<SegmentRow> BuildSegmentRows(const HeartPipeline& heart);

/// One polyline cell per segment over one point per axis node, so segments meeting at a junction
/// share its point. Point data Radius, NodeId; cell data SegmentId, ParentSegmentId, ArteryId.
vtkSmartPointer<vtkPolyData> CenterlinePolyData(const std::vector<const ArteryPipeline*>& arteries);

/// The artery surfaces with cell data SegmentId (of the tet behind each face) and ArteryId.
vtkSmartPointer<vtkPolyData> ArterySurfacesPolyData(const std::vector<const ArteryPipeline*>& arteries);

/// Per LV tet its AHA segment 1-17 (Logic/Core/AhaSegments) in the frame found from the LV, the
/// arteries and the landmarks of the heart's parameters; empty when the anatomy gives none (`medialabc
/// report` then says why). Throws Error when the landmarks given make no frame.
std::vector<int> LVAhaSegments(const HeartPipeline& heart);

/// The LV tets with cell data SegmentId, NodeId (within its artery), ArteryId, AHASegment (without
/// `atRisk`, where LVAhaSegments finds them), and AtRisk when `atRisk` (0/1 per tet) is given. Points are stored in double precision so that volumes read back
/// equal the ones computed here.
vtkSmartPointer<vtkUnstructuredGrid> LVTetGrid(const HeartPipeline& heart, const std::vector<int>* atRisk = nullptr);

/// The LV surface with cell data SegmentId and AHASegment (where LVAhaSegments finds them) of the tet
/// behind each face.
vtkSmartPointer<vtkPolyData> LVSurfacePolyData(const HeartPipeline& heart);

/// The `check` diagnostics as printed by `medialabc check` and stored in summary.json.
nlohmann::json DiagnosticsJson(const MeshDiagnostics& diagnostics);

/// summary.json's artery part: diagnostics, roots, stage sizes and times, thresholds.
nlohmann::json ArterySummary(const ArteryPipeline& artery);

/// A column of segments.tsv: name, type (int | double), unit, description, as its schema states them.
struct SegmentColumn
{
  const char* name;
  const char* type;
  const char* unit;
  const char* description;
};

/// The columns of segments.tsv, in order; the last two (territory) only with an LV.
const std::vector<SegmentColumn>& SegmentColumns(bool withLV);

/// The rows as a vtkTable with the columns of SegmentColumns (vtkIntArray / vtkDoubleArray).
vtkSmartPointer<vtkTable> SegmentVtkTable(const std::vector<SegmentRow>& rows, bool withLV);

/// segments.tsv: a row of BuildSegmentRows per segment (territory columns with an LV only).
void WriteSegmentTable(const HeartPipeline& heart, const std::string& path);

/// segments.schema.tsv: type, unit and description of each column, as Slicer's table reader takes them
/// from `X.schema.tsv` beside `X.tsv`.
void WriteSegmentSchema(const HeartPipeline& heart, const std::string& path);

/// Writes the result files into `dir` (which must exist).
void WriteResults(const std::string& dir, const HeartPipeline& heart, nlohmann::json summary);

} // namespace medialabc
