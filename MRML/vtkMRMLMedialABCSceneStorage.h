// SPDX-License-Identifier: AGPL-3.0-or-later
// Scene.mrml as 3D Slicer 5 writes and reads it: per node an element with vtkMRMLNode's attributes and
// its references (displayNodeRef, storageNodeRef and the generic `references`), its display and
// storage nodes beside it, and the parameter node as a ScriptedModule node. The files in Data/ are the
// format storages' (ModelStorage, MarkupsJsonStorage, TableStorage, ColorTableStorage).
#pragma once

#include "vtkMRMLMedialABCScene.h"

#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace medialabc::mrml {

/// A scene folder being written. Each Add writes the node's data file into DIR/Data/ under a name
/// Slicer would choose (the node's name, unique in the folder) and its elements into Scene.mrml, whose
/// display and storage node IDs are numbered per class in the order of the Add calls; Commit adds the
/// parameter node and writes DIR/Scene.mrml, last. Each throws Error naming the file on failure.
class SceneWriter
{
public:
  /// Creates DIR/Data; DIR must exist.
  explicit SceneWriter(std::string dir);
  void Add(const MRMLColorTable& colorTable);
  void Add(const MRMLModel& model);
  void Add(const MRMLMarkups& markups);
  void Add(const MRMLTable& table);
  void Commit(vtkMRMLMedialABCParameterNode* parameterNode);

private:
  std::string dir_;
  std::set<std::string> stems_;
  std::ostringstream mrml_;
  int colorTables_ = 0, models_ = 0, markups_ = 0, tables_ = 0;
};

/// The nodes a Scene.mrml lists, by class, in file order.
struct SceneNodes
{
  std::vector<MRMLModel> models;
  std::vector<MRMLMarkups> markups;
  std::vector<MRMLTable> tables;
  std::vector<MRMLColorTable> colorTables;
};

/// Reads the scene at `path` (DIR/Scene.mrml, or `path` itself when it is a file) with the files its
/// storage nodes name (relative to the scene file's folder, or absolute), and the attributes of its
/// MedialABC ScriptedModule node into `parameterNode`. Throws Error naming the file on any problem:
/// not a MRML scene, a node without a storage file or with a bad one, no or two MedialABC parameter
/// nodes, a parameter node reference that names no node of the scene.
SceneNodes ReadScene(const std::string& path, vtkMRMLMedialABCParameterNode* parameterNode);

} // namespace medialabc::mrml
