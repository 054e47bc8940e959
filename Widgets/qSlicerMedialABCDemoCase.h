// SPDX-License-Identifier: AGPL-3.0-or-later
// A sample case's truth.json, as the phantom generator writes it: each artery's mesh and the root click
// at its ostium, and the LV's mesh. The panel finds the meshes among the loaded models by name.
#pragma once

#include "Types.h"

#include <QString>

#include <vector>

struct qSlicerMedialABCDemoCase
{
  struct Artery
  {
    QString name;
    QString mesh; // the mesh file's base name: the model's name once loaded
    bool hasRootClick = false;
    medialabc::Vec3 rootClick{0, 0, 0}; // LPS mm
  };
  QString file; // truth.json's path, for messages
  std::vector<Artery> arteries;
  QString lvMesh;

  /// Reads DIR/truth.json; false, with `error` set, when it cannot be opened.
  static bool Read(const QString& dir, qSlicerMedialABCDemoCase* demo, QString* error);
};
