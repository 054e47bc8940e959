// SPDX-License-Identifier: AGPL-3.0-or-later
// A section of the panel that folds away when its title is unticked, as Slicer's collapsible buttons
// do. The section widgets derive from it; their .ui files have a QGroupBox at the top.
#pragma once

#include <QGroupBox>

class qSlicerMedialABCCollapsibleSection : public QGroupBox
{
  Q_OBJECT
public:
  explicit qSlicerMedialABCCollapsibleSection(QWidget* parent = nullptr);
};
