// SPDX-License-Identifier: AGPL-3.0-or-later
// The MedialABC loadable module: the plugin the workbench finds in its modules folder.
#pragma once

#include "qMedialABCHostInterface.h"
#include "vtkMRMLMedialABCScene.h"

#include <QObject>
#include <QPointer>

#include <memory>

class qSlicerMedialABCModuleWidget;

/// The host as the MedialABC panel sees it: the host interface, with the host's scene taken as
/// MedialABC's MRML scene.
class qMedialABCHost
{
public:
  explicit qMedialABCHost(qMedialABCHostInterface* host)
    : Host(host)
  {
  }

  /// Never nullptr: the module makes no panel for a host whose scene is of another class.
  vtkMRMLMedialABCScene* scene() { return vtkMRMLMedialABCScene::SafeDownCast(this->Host->scene()); }
  void sceneModified() { this->Host->sceneModified(); }
  vtkActor* actorForNode(const std::string& nodeID) { return this->Host->actorForNode(nodeID); }
  vtkRenderer* renderer() { return this->Host->renderer(); }
  void render() { this->Host->render(); }
  void resetView() { this->Host->resetView(); }
  void showStatusMessage(const QString& message) { this->Host->showStatusMessage(message); }
  using PickHandler = qMedialABCHostInterface::PickHandler;
  void setPickHandler(PickHandler handler) { this->Host->setPickHandler(std::move(handler)); }

private:
  qMedialABCHostInterface* Host;
};

class qSlicerMedialABCModule : public QObject, public qMedialABCModuleInterface
{
  Q_OBJECT
  Q_PLUGIN_METADATA(IID qMedialABCModuleInterface_iid FILE "qSlicerMedialABCModule.json")
  Q_INTERFACES(qMedialABCModuleInterface)
public:
  QString title() const override { return "MedialABC"; }
  /// Resources/Icons/MedialABC.png.
  QIcon icon() const override;
  /// A message in place of the panel when the host's scene is not a vtkMRMLMedialABCScene.
  QWidget* createPanel(qMedialABCHostInterface* host, QWidget* parent) override;
  void sceneChanged() override;
  void sceneReplaced() override;
  void sceneAboutToBeSaved() override;
  /// The sample case folder (lca.stl, rca.stl, lv.stl, truth.json): roots from truth.json, then the run.
  bool openCase(const QString& dir, QString* error) override;
  bool isBusy() const override;
  QString lastError() const override;
  QString reportTables() const override;
  /// The labelmap's labels in a dialog, then the chosen artery, LV (and aorta) meshes made by the logic.
  bool opensSegmentations() const override { return true; }
  bool openSegmentation(const QString& path, QString* error) override;
  /// The AHA report (report.pdf, bullseye.png, aha17.tsv, the result it was made from), as the panel's
  /// Export report writes it; nothing, with the reason, without results with an LV.
  bool writeReport(const QString& dir, const QString& shownAs, QString* note) override;

private:
  std::unique_ptr<qMedialABCHost> Host;
  QPointer<qSlicerMedialABCModuleWidget> Panel;
};
