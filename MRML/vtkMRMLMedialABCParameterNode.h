// SPDX-License-Identifier: AGPL-3.0-or-later
// The module's parameter node: inputs (artery models and their root points, the LV model), the
// thresholds, the assignment method, the segments that supply no myocardium, the obstruction points
// and the output nodes. Plain data with Slicer's conventions: Set/Get macros, node references by role
// (role -> node IDs, several per role), symmetric WriteXML / ReadXMLAttributes / CopyContent.
//
// In a scene file it is stored the way Slicer's Python modules store theirs, as a ScriptedModule node
// (ModuleName="MedialABC", one parameterN="Name value" attribute per property, references="role:id ...;"),
// so Slicer 5 loads it as an ordinary vtkMRMLScriptedModuleNode with its references intact.
#pragma once

#include "Types.h"

#include <vtkObject.h>

#include <map>
#include <string>
#include <vector>

class vtkMRMLMedialABCParameterNode : public vtkObject
{
public:
  static vtkMRMLMedialABCParameterNode* New();
  vtkTypeMacro(vtkMRMLMedialABCParameterNode, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Slicer's tag and module name for this node in a .mrml file.
  static const char* GetNodeTagName() { return "ScriptedModule"; }
  static const char* GetModuleName() { return "MedialABC"; }

  // Reference roles. Inputs: the n-th arteryModel goes with the n-th arteryRoots markups node.
  static const char* ArteryModelRole() { return "arteryModel"; }
  static const char* ArteryRootsRole() { return "arteryRoots"; }
  static const char* LVModelRole() { return "lvModel"; }
  static const char* ObstructionPointsRole() { return "obstructionPoints"; }
  // Outputs.
  static const char* CenterlineModelRole() { return "centerlineModel"; }
  static const char* ArteryTerritoriesModelRole() { return "arteryTerritoriesModel"; }
  static const char* LVTerritoriesModelRole() { return "lvTerritoriesModel"; }
  static const char* AtRiskModelRole() { return "atRiskModel"; } // myocardium, then arteries
  static const char* SegmentTableRole() { return "segmentTable"; }
  static const char* AtRiskTableRole() { return "atRiskTable"; }
  static const char* SegmentColorTableRole() { return "segmentColorTable"; }

  enum DeltaMinModeType
  {
    DeltaMinModeAuto = 0, // the mean of the delta_i (Appendix A)
    DeltaMinModeValue,    // DeltaMin, mm
    DeltaMinMode_Last
  };
  enum ThetaMaxModeType
  {
    ThetaMaxModePercentile = 0, // ThetaMaxPercentile of the log-normal fit (Appendix B)
    ThetaMaxModeDegrees,        // ThetaMaxDegrees as is
    ThetaMaxMode_Last
  };
  /// The core's medialabc::Assignment, the one definition of the assignment methods.
  enum AssignmentType
  {
    AssignmentNearest = int(medialabc::Assignment::Nearest), // exact nearest axis node
    AssignmentPaper = int(medialabc::Assignment::Paper),     // the paper's seed-propagate-resolve heuristic
    Assignment_Last
  };
  /// "Auto"/"Value", "Percentile"/"Degrees", "Nearest"/"Paper"; nullptr for an invalid value.
  static const char* GetDeltaMinModeAsString(int mode);
  static const char* GetThetaMaxModeAsString(int mode);
  static const char* GetAssignmentAsString(int assignment);
  /// Case-sensitive; -1 for an unknown name.
  static int GetDeltaMinModeFromString(const char* name);
  static int GetThetaMaxModeFromString(const char* name);
  static int GetAssignmentFromString(const char* name);

  /// The Slicer node ID (e.g. vtkMRMLScriptedModuleNode1) and display name.
  void SetID(const std::string& id);
  const std::string& GetID() const { return this->ID; }
  void SetName(const std::string& name);
  const std::string& GetName() const { return this->Name; }

  vtkSetClampMacro(DeltaMinMode, int, 0, DeltaMinMode_Last - 1);
  vtkGetMacro(DeltaMinMode, int);
  vtkSetMacro(DeltaMin, double);
  vtkGetMacro(DeltaMin, double);
  vtkSetClampMacro(ThetaMaxMode, int, 0, ThetaMaxMode_Last - 1);
  vtkGetMacro(ThetaMaxMode, int);
  vtkSetMacro(ThetaMaxPercentile, double);
  vtkGetMacro(ThetaMaxPercentile, double);
  vtkSetMacro(ThetaMaxDegrees, double);
  vtkGetMacro(ThetaMaxDegrees, double);
  vtkSetClampMacro(Assignment, int, 0, Assignment_Last - 1);
  vtkGetMacro(Assignment, int);
  vtkSetMacro(Prune, bool);
  vtkGetMacro(Prune, bool);
  vtkBooleanMacro(Prune, bool);
  vtkSetMacro(Recenter, bool);
  vtkGetMacro(Recenter, bool);
  vtkBooleanMacro(Recenter, bool);
  vtkSetMacro(Repair, bool);
  vtkGetMacro(Repair, bool);
  vtkBooleanMacro(Repair, bool);

  /// Global SegmentIds whose axis nodes supply no myocardium (`--no-territory`), kept sorted and unique.
  void SetNoTerritorySegments(const std::vector<int>& segments);
  const std::vector<int>& GetNoTerritorySegments() const { return this->NoTerritorySegments; }
  void AddNoTerritorySegment(int segment);
  void RemoveNoTerritorySegment(int segment);

  /// Node references by role, as in vtkMRMLNode. Setting the n-th reference past the end appends;
  /// an empty ID removes the n-th reference.
  void SetNthNodeReferenceID(const std::string& role, int n, const std::string& id);
  void AddNodeReferenceID(const std::string& role, const std::string& id);
  void SetNodeReferenceID(const std::string& role, const std::string& id) { this->SetNthNodeReferenceID(role, 0, id); }
  void RemoveNodeReferenceIDs(const std::string& role);
  int GetNumberOfNodeReferences(const std::string& role) const;
  /// Empty when there is no n-th reference.
  std::string GetNthNodeReferenceID(const std::string& role, int n) const;
  std::string GetNodeReferenceID(const std::string& role) const { return this->GetNthNodeReferenceID(role, 0); }
  std::vector<std::string> GetReferenceRoles() const;

  /// Writes the node's XML attributes (` name="value"` each, Slicer's ScriptedModule form).
  void WriteXML(ostream& of, int indent);
  /// Reads attributes as an XML parser hands them: name, value, ..., nullptr (values already
  /// entity-decoded). Unknown attributes are ignored, so a scene from a newer version still loads.
  void ReadXMLAttributes(const char** atts);
  /// Copies every property and reference, not the ID or name (Slicer's CopyContent).
  void CopyContent(vtkMRMLMedialABCParameterNode* source);

protected:
  vtkMRMLMedialABCParameterNode() = default;
  ~vtkMRMLMedialABCParameterNode() override = default;

private:
  vtkMRMLMedialABCParameterNode(const vtkMRMLMedialABCParameterNode&) = delete;
  void operator=(const vtkMRMLMedialABCParameterNode&) = delete;

  /// Property name -> value, as the parameterN attributes hold them.
  std::map<std::string, std::string> Parameters() const;
  void SetParameter(const std::string& name, const std::string& value);

  std::string ID, Name = "MedialABC";
  int DeltaMinMode = DeltaMinModeAuto;
  double DeltaMin = 0.0;
  int ThetaMaxMode = ThetaMaxModePercentile;
  double ThetaMaxPercentile = 95.0;
  double ThetaMaxDegrees = 160.0;
  int Assignment = AssignmentNearest;
  bool Prune = true;
  bool Recenter = true;
  bool Repair = false;
  std::vector<int> NoTerritorySegments;
  std::map<std::string, std::vector<std::string>> References;
};

namespace medialabc {

/// Shortest decimal text that reads back to exactly `v`.
std::string FormatDouble(double v);
/// Parses a whole string as a finite double; false on anything else.
bool ParseDouble(const std::string& text, double& v);
/// `&`, `<`, `>`, `"` and `'` as XML entities.
std::string XMLAttributeEncode(const std::string& text);

} // namespace medialabc
