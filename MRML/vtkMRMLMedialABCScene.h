// SPDX-License-Identifier: AGPL-3.0-or-later
// A small scene: the nodes of one MedialABC session by ID (models, markups point lists, tables, colour
// tables and the parameter node), saved as and loaded from a folder 3D Slicer 5 opens as is:
// DIR/Scene.mrml + DIR/Data/. Each node is written as Slicer writes its node type:
//   Model + ModelDisplay + ModelStorage         -> Data/NAME.vtp (SPACE field data, active scalars)
//   MarkupsFiducial + MarkupsFiducialDisplay + MarkupsJsonStorage -> Data/NAME.mrk.json (schema v1.0.3)
//   Table + TableStorage                         -> Data/NAME.tsv + Data/NAME.schema.tsv
//   ColorTable + ColorTableStorage               -> Data/NAME.ctbl ("index name r g b a", 0-255)
//   the parameter node                           -> a ScriptedModule node (ModuleName="MedialABC")
// Write and Read hand the work to the storages: vtkMRMLMedialABCSceneStorage (Scene.mrml) and one per
// file format (vtkMRMLMedialABCModelStorage, ...MarkupsJsonStorage, ...TableStorage, ...ColorTableStorage).
// This is not MRML: no events, no observers, no undo; just what the module stores and reads back.
#pragma once

#include "Types.h"
#include "vtkMRMLMedialABCParameterNode.h"

#include <vtkObject.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkPolyData;
class vtkTable;

namespace medialabc {

/// What Slicer's display nodes hold and the module sets: colour, opacity, visibility, scalar colouring.
struct MRMLDisplay
{
  std::array<double, 3> color{0.5, 0.5, 0.5};
  std::array<double, 3> selectedColor{1.0, 0.0, 0.0};
  double opacity = 1.0;
  bool visibility = true;
  bool visibility2D = true; // slice intersections
  double lineWidth = 1.0;
  bool scalarVisibility = false;
  std::string activeScalarName;                // e.g. SegmentId
  std::string activeAttributeLocation = "point"; // point | cell
  std::string colorNodeID;                     // a colour table of the scene
  std::string scalarRangeFlag = "UseData";     // UseManual | UseData | UseColorNode | UseDataType | UseDirectMapping
  std::array<double, 2> scalarRange{0.0, 100.0};
};

struct MRMLModel
{
  std::string id, name;
  vtkSmartPointer<vtkPolyData> polyData;
  std::string coordinateSystem = "LPS"; // of polyData's points: LPS or RAS
  MRMLDisplay display;
};

/// A markups fiducial list; points in `coordinateSystem`, LPS unless set otherwise.
struct MRMLMarkups
{
  std::string id, name;
  std::vector<Vec3> points;
  std::vector<std::string> labels; // one per point
  std::string coordinateSystem = "LPS";
  bool locked = false;
  MRMLDisplay display;
  double glyphScale = 3.0; // % of the view size
};

/// A table: vtkTable columns (vtkIntArray / vtkDoubleArray / vtkStringArray) and the schema's
/// per-column unit and description.
struct MRMLTable
{
  struct Column
  {
    std::string name, unit, description;
  };
  std::string id, name;
  vtkSmartPointer<vtkTable> table;
  std::vector<Column> columns; // in table order; unit and description may be empty
};

struct MRMLColorTable
{
  struct Entry
  {
    int index = 0;
    std::string name;
    std::array<int, 4> rgba{0, 0, 0, 255}; // 0-255
  };
  std::string id, name;
  std::vector<Entry> entries; // increasing index
  int NumberOfColors() const { return entries.empty() ? 0 : entries.back().index + 1; }
};

} // namespace medialabc

class vtkMRMLMedialABCScene : public vtkObject
{
public:
  static vtkMRMLMedialABCScene* New();
  vtkTypeMacro(vtkMRMLMedialABCScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The module's parameter node (one per scene, ID vtkMRMLScriptedModuleNode1).
  vtkMRMLMedialABCParameterNode* GetParameterNode() { return this->ParameterNode; }

  /// Adds a node under the next free ID of its class (vtkMRMLModelNode1, ...) unless it has one;
  /// returns the ID. An existing node of that ID is replaced.
  std::string AddModel(medialabc::MRMLModel model);
  std::string AddMarkups(medialabc::MRMLMarkups markups);
  std::string AddTable(medialabc::MRMLTable table);
  std::string AddColorTable(medialabc::MRMLColorTable colorTable);
  /// Removes the node of that ID, whatever its class; false if there is none.
  bool RemoveNode(const std::string& id);

  /// nullptr when there is no such node.
  medialabc::MRMLModel* GetModel(const std::string& id);
  medialabc::MRMLMarkups* GetMarkups(const std::string& id);
  medialabc::MRMLTable* GetTable(const std::string& id);
  medialabc::MRMLColorTable* GetColorTable(const std::string& id);
  const std::vector<medialabc::MRMLModel>& GetModels() const { return this->Models; }
  const std::vector<medialabc::MRMLMarkups>& GetMarkupsNodes() const { return this->Markups; }
  const std::vector<medialabc::MRMLTable>& GetTables() const { return this->Tables; }
  const std::vector<medialabc::MRMLColorTable>& GetColorTables() const { return this->ColorTables; }

  /// Writes `dir`/Scene.mrml and `dir`/Data/ into `dir`, which must exist (use WriteOutputFolder
  /// around it for an atomic save). Throws medialabc::Error naming the file on failure.
  void Write(const std::string& dir) const;
  /// Replaces the contents by the scene in `dir` (Scene.mrml, or `dir` itself when it is a .mrml
  /// file). Reads what Write writes; throws medialabc::Error naming the file on any problem, and then
  /// leaves the scene as it was.
  void Read(const std::string& dir);
  /// Removes every node and resets the parameter node.
  void Clear();

protected:
  vtkMRMLMedialABCScene();
  ~vtkMRMLMedialABCScene() override;

private:
  vtkMRMLMedialABCScene(const vtkMRMLMedialABCScene&) = delete;
  void operator=(const vtkMRMLMedialABCScene&) = delete;

  std::string NextID(const std::string& className) const;
  /// Read's work: clears this scene, then fills it (if it throws: no nodes, the parameter node maybe half read).
  void ReadReplacing(const std::string& path);

  vtkSmartPointer<vtkMRMLMedialABCParameterNode> ParameterNode;
  std::vector<medialabc::MRMLModel> Models;
  std::vector<medialabc::MRMLMarkups> Markups;
  std::vector<medialabc::MRMLTable> Tables;
  std::vector<medialabc::MRMLColorTable> ColorTables;
};
