// SPDX-License-Identifier: AGPL-3.0-or-later
// Draws the scene's models and markups in a renderer, as Slicer's displayable managers do: one actor
// per node, kept in step with the node's display properties (colour, opacity, visibility, scalar
// colouring through the scene's colour table, line width; markups as spheres).
#pragma once

#include <vtkSmartPointer.h>

#include <map>
#include <string>

class vtkActor;
class vtkMRMLMedialABCScene;
class vtkRenderer;

class qMedialABCSceneView
{
public:
  qMedialABCSceneView(vtkRenderer* renderer);
  ~qMedialABCSceneView();

  /// Adds, updates and removes actors so that they match `scene`.
  void update(vtkMRMLMedialABCScene* scene);
  /// nullptr for an unknown node.
  vtkActor* actor(const std::string& nodeID) const;
  /// The node drawn by `actor`, empty if none.
  std::string nodeID(vtkActor* actor) const;

private:
  struct Item;
  vtkRenderer* Renderer;
  std::map<std::string, Item> Items;
};
