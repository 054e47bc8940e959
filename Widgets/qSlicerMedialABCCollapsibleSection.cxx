// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCCollapsibleSection.h"

qSlicerMedialABCCollapsibleSection::qSlicerMedialABCCollapsibleSection(QWidget* parent)
  : QGroupBox(parent)
{
  this->setCheckable(true);
  this->setChecked(true);
  connect(this, &QGroupBox::toggled, this, [this](bool open) {
    for (QWidget* w : this->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
      w->setVisible(open);
  });
}
