// SPDX-License-Identifier: AGPL-3.0-or-later
// The state behind vtkSlicerMedialABCLogic, shared by the .cxx files its methods live in
// (vtkSlicerMedialABCLogic.cxx: inputs, parameters, Update, writing; ...Results.cxx: the results as
// VTK data and numbers; ...Query.cxx: obstruction queries). Private to the logic: not installed.
#pragma once

#include "vtkSlicerMedialABCLogic.h"

#include "HeartPipeline.h"
#include "IO/LabelmapReader.h"
#include "SensitivitySweep.h"

#include <nlohmann/json.hpp>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct vtkSlicerMedialABCLogic::Internals
{
  struct ArteryInput
  {
    std::string name; // as given: the file named in messages
    std::vector<medialabc::Vec3> roots, splits;
    std::string labelmapFile; // the labelmap it was made from, if one
    medialabc::LabelmapSegment segment;
    std::string label; // as given
    std::optional<medialabc::Vec3> automaticRoot; // its ostium on the aorta, used when no root is given
    std::string automaticRootError;               // or why there is none
  };
  struct AortaInput
  {
    std::string file, label; // empty file: no aorta
    medialabc::LabelmapSegment segment;
  };
  medialabc::HeartPipeline heart;
  std::vector<ArteryInput> arteries;
  medialabc::ArteryParameters common; // every artery's, without its roots and split points
  medialabc::HeartParameters heartParameters;
  nlohmann::json frames = nlohmann::json::object(); // input -> the frame it was read in
  nlohmann::json labelmaps = nlohmann::json::object(); // input -> how it was made from a labelmap
  std::string labelmapFile; // the labelmap last read, kept for its other labels until Update()
  std::shared_ptr<const medialabc::Labelmap> labelmap;
  AortaInput aorta;
  /// Finds the ostium of every artery made from the aorta's labelmap that has none yet (nor a reason
  /// why not), and adds it to the artery's labelmap record.
  void FindAutomaticRoots();
  bool hasResults = false;
  ProgressFunction progress;
  std::atomic<bool> cancelRequested{false};
  bool cancelled = false; // the last Update()
  bool updating = false;  // Update() is running (an observer calling it again is refused)
  int progressArtery = -1;
  std::string progressStage; // the stage the last progress event announced
  double progressFraction = 0; // and its fraction

  // Outputs, built on first request after an Update().
  vtkSmartPointer<vtkPolyData> centerline, arterySurfaces, lvSurface, atRiskSurface;
  vtkSmartPointer<vtkUnstructuredGrid> lvTets, atRiskTets;
  vtkSmartPointer<vtkTable> segmentTable;
  vtkSmartPointer<vtkTable> sensitivityTable; // the last ComputeSensitivity()
  // The last ComputeSensitivity()'s sweep and the points it was made for, until the next Update():
  // WriteResults() writes it (summary.json's "sensitivity", sensitivity.tsv) as `run --sensitivity` does.
  std::vector<medialabc::SensitivitySetting> sweep;
  std::vector<medialabc::Vec3> sweepPoints;
  double sweepMs = 0;
  std::string sweepRange; // GetSensitivityRange()'s text
  vtkSmartPointer<vtkTable> ahaTable;         // the last GetAhaTable(), rebuilt by each call

  // The last query.
  bool hasQuery = false;
  std::vector<medialabc::AtRisk> single;
  medialabc::AtRisk all;

  void ClearOutputs()
  {
    centerline = arterySurfaces = lvSurface = atRiskSurface = nullptr;
    lvTets = atRiskTets = nullptr;
    segmentTable = nullptr;
    ClearQuery();
  }
  void ClearQuery()
  {
    hasQuery = false;
    single.clear();
    all = medialabc::AtRisk();
    atRiskSurface = nullptr;
    atRiskTets = nullptr;
  }
};
