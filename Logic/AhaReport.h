// SPDX-License-Identifier: AGPL-3.0-or-later
// The AHA 17-segment table behind `medialabc report` (aha17.tsv + aha17.schema.tsv), the scene's AHA
// table node and Session.aha_table(): per segment its volume, the share supplied by each artery and
// by each main branch, and with obstructions the share at risk.
//
// Main branches, from the result's segment tree: an artery's root segment is its trunk (the left
// main, the proximal RCA), and each segment leaving the trunk's distal branch point starts a main
// branch holding its whole subtree (the LAD and the LCX; the RCA's continuation and its first side
// branch). The main branch holding the LAD found by the AHA frame (Logic/Core/AhaSegments) is
// marked "LAD" in its label; the others are named by artery and segment, never guessed.
#pragma once

#include "AhaSegments.h"
#include "HeartPipeline.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkTable;

namespace medialabc {

struct AhaBranch
{
  int artery = 0;
  int segment = 0;    // the segment that starts it (the trunk: the root segment)
  bool trunk = false;
  bool lad = false;   // holds the LAD the frame was found with
  std::string label;  // "lca S1 (LAD)", "rca trunk S0": artery name, segment, what it is
  std::string column; // its column in aha17.tsv: Branch_lca_S1
};

struct AhaRow
{
  int segment = 0; // 1-17
  double volumeMm3 = 0.0;
  std::vector<double> arteryMm3, branchMm3; // per artery, per main branch
  double atRiskMm3 = 0.0;
  int supplying = -1; // main branch supplying most of it (-1: empty segment)
};

struct AhaTable
{
  std::vector<std::string> arteries; // names, in ArteryId order
  std::vector<AhaBranch> branches;
  std::vector<AhaRow> rows; // segments 1-17, in order
  double lvVolumeMm3 = 0.0;
  bool withRisk = false;
  AhaFrame frame;
};

/// An artery's name in the AHA table: its file's stem ("lca"), the model's name for a scene model
/// ("model 'lca' of the scene"), "artery<index>" when that is empty.
std::string AhaArteryName(const std::string& file, int index);

/// Per global segment of the forest: the main branch (index into the returned branches) it belongs to.
std::vector<AhaBranch> MainBranches(const AxisForest& forest, const std::vector<std::string>& arteries,
                                    const std::vector<int>& ladPath, std::vector<int>& segmentBranch);

/// The table from per-tet data: its global forest node, volume and AHA segment; `atRisk` 0/1 per tet.
AhaTable BuildAhaTable(const AxisForest& forest, const std::vector<std::string>& arteries, const AhaFrame& frame,
                       const std::vector<int>& tetNode, const std::vector<double>& tetVolume,
                       const std::vector<int>& tetSegment, const std::vector<int>* atRisk = nullptr);

/// The same from a pipeline that ran with an LV, the frame found from it and the landmarks of its
/// parameters (throws Error as FindAhaFrame does); arteries named by AhaArteryName.
AhaTable BuildAhaTable(const HeartPipeline& heart, const std::vector<int>* atRisk = nullptr);

/// The same with the share at risk behind the obstruction points (LPS mm; none: without it), as the
/// scene's AHA table and the workbench's bull's-eye show it. Throws Error as above, or for a point far
/// from every artery.
AhaTable BuildAhaTable(const HeartPipeline& heart, const std::vector<Vec3>& obstructions);

/// A column of aha17.tsv: name, type (int | double | string), unit, description.
struct AhaColumn
{
  std::string name, type, unit, description;
};
std::vector<AhaColumn> AhaColumns(const AhaTable& table);

/// The table as a vtkTable with the columns of AhaColumns (vtkIntArray / vtkDoubleArray / vtkStringArray).
vtkSmartPointer<vtkTable> AhaVtkTable(const AhaTable& table);

/// aha17.tsv and aha17.schema.tsv (as segments.tsv and its schema). Throws Error when a file cannot be written.
void WriteAhaTable(const AhaTable& table, const std::string& tsvPath, const std::string& schemaPath);

} // namespace medialabc
