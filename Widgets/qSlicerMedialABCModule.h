// SPDX-License-Identifier: AGPL-3.0-or-later
// The MedialABC loadable module: the plugin the workbench finds in its modules folder.
#pragma once

#include "qMedialABCModuleInterface.h"

#include <QObject>
#include <QPointer>

class qSlicerMedialABCModuleWidget;

class qSlicerMedialABCModule : public QObject, public qMedialABCModuleInterface
{
  Q_OBJECT
  Q_PLUGIN_METADATA(IID qMedialABCModuleInterface_iid FILE "qSlicerMedialABCModule.json")
  Q_INTERFACES(qMedialABCModuleInterface)
public:
  QString title() const override { return "MedialABC"; }
  QWidget* createPanel(qMedialABCHost* host, QWidget* parent) override;
  void sceneChanged() override;
  void sceneReplaced() override;
  void sceneAboutToBeSaved() override;
  bool openSampleCase(const QString& dir, QString* error) override;
  bool isBusy() const override;
  QString lastError() const override;
  QString reportTables() const override;

private:
  QPointer<qSlicerMedialABCModuleWidget> Panel;
};
