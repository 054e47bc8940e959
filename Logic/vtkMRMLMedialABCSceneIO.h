// SPDX-License-Identifier: AGPL-3.0-or-later
// A session's scene folder from and to the logic facade, for Python and the host application: what
// `medialabc run --scene` writes and `--from-scene` re-opens, with failures as false + one message
// (the scene class itself throws, which must not cross into Python).
#pragma once

#include <vtkObject.h>

#include <string>

class vtkPoints;
class vtkSlicerMedialABCLogic;

class vtkMRMLMedialABCSceneIO : public vtkObject
{
public:
  static vtkMRMLMedialABCSceneIO* New();
  vtkTypeMacro(vtkMRMLMedialABCSceneIO, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Saves `logic`'s inputs (its meshes as given, roots, parameters), `obstructions` (LPS mm; may be
  /// null) and its results, with the at-risk models when there are obstructions, as a 3D Slicer scene
  /// folder `dir` (Scene.mrml + Data/), atomically. The logic must have run (Update()). An existing
  /// `dir` must be empty or a MedialABC output folder; with `force`, a folder with other files gets
  /// MedialABC's files and keeps its own. A folder holding an input file is refused.
  bool Save(vtkSlicerMedialABCLogic* logic, vtkPoints* obstructions, const char* dir);
  bool Save(vtkSlicerMedialABCLogic* logic, vtkPoints* obstructions, const char* dir, bool force);

  /// Hands a saved scene's input models, roots and parameters to `logic`, which must hold no artery
  /// yet, and its obstruction points to `obstructions` (may be null). Call logic->Update() next: the
  /// CDTs are recomputed from the stored models.
  bool Load(const char* dir, vtkSlicerMedialABCLogic* logic, vtkPoints* obstructions);

  /// The reason the last Save or Load failed, one line.
  const char* GetLastErrorMessage() { return this->LastErrorMessage.c_str(); }

protected:
  vtkMRMLMedialABCSceneIO() = default;
  ~vtkMRMLMedialABCSceneIO() override = default;

private:
  vtkMRMLMedialABCSceneIO(const vtkMRMLMedialABCSceneIO&) = delete;
  void operator=(const vtkMRMLMedialABCSceneIO&) = delete;

  std::string LastErrorMessage;
};
