// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCModule.h"

#include "qSlicerMedialABCModuleWidget.h"

#include <QLabel>

QIcon qSlicerMedialABCModule::icon() const
{
  // The resources are in the panel's static library, whose initialisers the linker may drop.
  Q_INIT_RESOURCE(qSlicerMedialABCModule);
  return QIcon(":/Icons/MedialABC.png");
}

QWidget* qSlicerMedialABCModule::createPanel(qMedialABCHostInterface* host, QWidget* parent)
{
  if (!vtkMRMLMedialABCScene::SafeDownCast(host->scene()))
    return new QLabel("MedialABC needs a host whose scene is a vtkMRMLMedialABCScene", parent);
  this->Host = std::make_unique<qMedialABCHost>(host);
  this->Panel = new qSlicerMedialABCModuleWidget(this->Host.get(), parent);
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

bool qSlicerMedialABCModule::openCase(const QString& dir, QString* error)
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

bool qSlicerMedialABCModule::openSegmentation(const QString& path, QString* error)
{
  if (!this->Panel)
  {
    *error = "the MedialABC panel was not created";
    return false;
  }
  return this->Panel->openSegmentation(path, error);
}

bool qSlicerMedialABCModule::writeReport(const QString& dir, const QString& shownAs, QString* note)
{
  note->clear();
  if (!this->Panel)
    return true;
  if (this->Panel->isBusy())
  {
    *note = "MedialABC: a run is going on: wait for it to end before exporting the report";
    return false;
  }
  const QString why = this->Panel->whyNoReport();
  if (!why.isEmpty())
  {
    *note = "MedialABC: no AHA report: " + why;
    return true;
  }
  if (!this->Panel->writeReport(dir, shownAs, note))
  {
    *note = "MedialABC: " + *note;
    return false;
  }
  return true;
}
