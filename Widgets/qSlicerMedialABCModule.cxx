// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCModule.h"

#include "qSlicerMedialABCModuleWidget.h"

QWidget* qSlicerMedialABCModule::createPanel(qMedialABCHost* host, QWidget* parent)
{
  this->Panel = new qSlicerMedialABCModuleWidget(host, parent);
  return this->Panel;
}

void qSlicerMedialABCModule::sceneChanged()
{
  if (this->Panel)
    this->Panel->updateGUIFromMRML();
}

void qSlicerMedialABCModule::sceneReplaced()
{
  if (this->Panel)
    this->Panel->sceneReplaced();
}

void qSlicerMedialABCModule::sceneAboutToBeSaved()
{
  if (this->Panel)
    this->Panel->updateMRMLFromGUI();
}

bool qSlicerMedialABCModule::openSampleCase(const QString& dir, QString* error)
{
  if (!this->Panel)
  {
    *error = "the MedialABC panel was not created";
    return false;
  }
  return this->Panel->openSampleCase(dir, error);
}

bool qSlicerMedialABCModule::isBusy() const
{
  return this->Panel && this->Panel->isBusy();
}

QString qSlicerMedialABCModule::lastError() const
{
  return this->Panel ? this->Panel->lastRunError() : QString();
}

QString qSlicerMedialABCModule::reportTables() const
{
  return this->Panel ? this->Panel->reportTables() : QString();
}
