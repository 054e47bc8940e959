// SPDX-License-Identifier: AGPL-3.0-or-later
// The contract between the workbench (the host) and its loadable modules, as Slicer's
// qSlicerLoadableModule is between Slicer and a module: the host finds shared libraries in its modules
// folder, loads them with QPluginLoader and asks each for a panel. Header only, Qt and VTK types only:
// a module links nothing of the host and the host nothing of a module, they only see these two
// abstract classes.
#pragma once

#include <QIcon>
#include <QString>
#include <QtPlugin>

#include <functional>
#include <string>

class QWidget;
class vtkActor;
class vtkObject;
class vtkRenderer;

/// What the host offers a module: the scene, the 3D view, picking and the status bar.
class qMedialABCHostInterface
{
public:
  virtual ~qMedialABCHostInterface() = default;

  /// The one scene of the session, which the host reads meshes and scene folders into, draws and saves.
  /// Its class is the data model the host and its modules share (for the MedialABC suite the MRML scene
  /// container); a module takes it with its class's SafeDownCast.
  virtual vtkObject* scene() = 0;
  /// Call after adding, removing or changing scene nodes: the host brings the 3D view up to date.
  virtual void sceneModified() = 0;
  /// The actor the host draws a scene node with, nullptr if there is none.
  virtual vtkActor* actorForNode(const std::string& nodeID) = 0;
  virtual vtkRenderer* renderer() = 0;
  virtual void render() = 0;
  virtual void resetView() = 0;
  virtual void showStatusMessage(const QString& message) = 0;

  /// A left click (press and release without dragging) on a surface of the 3D view: the point (LPS mm,
  /// the scene's frame) and the scene node hit. One handler at a time; an empty function removes it.
  using PickHandler = std::function<void(const double point[3], const std::string& nodeID)>;
  virtual void setPickHandler(PickHandler handler) = 0;
};

/// A loadable module: a panel in the host's module dock.
class qMedialABCModuleInterface
{
public:
  virtual ~qMedialABCModuleInterface() = default;

  virtual QString title() const = 0;
  /// Shown beside the title where the host lists its modules (the module dock's tab), as Slicer's
  /// qSlicerAbstractModule::icon(); typically from the module's Qt resources.
  virtual QIcon icon() const = 0;
  /// Called once; the panel belongs to `parent`.
  virtual QWidget* createPanel(qMedialABCHostInterface* host, QWidget* parent) = 0;
  /// The host replaced the scene or added nodes to it (File > Open mesh, Open scene).
  virtual void sceneChanged() = 0;
  /// The host replaced the scene (Open scene), before sceneChanged(): the module drops what it holds of
  /// the previous one (a computation going on, its results).
  virtual void sceneReplaced() = 0;
  /// Before File > Save scene: the module writes what its panel holds into the scene.
  virtual void sceneAboutToBeSaved() = 0;
  /// The host opened the meshes of the case folder `dir` into the scene: the module takes them (and
  /// whatever else of the folder it reads) as its inputs and starts its computation. False, with the
  /// reason in `error`, when the module cannot use the folder.
  virtual bool openCase(const QString& dir, QString* error) = 0;
  /// Whether a computation is running (the host waits for it before closing or grabbing the view).
  virtual bool isBusy() const = 0;
  /// Why the module's last computation failed, empty when it did not.
  virtual QString lastError() const = 0;
  /// The module's tables for File > Export report, as tab-separated text with a title line per table.
  virtual QString reportTables() const = 0;
  /// File > Open segmentation (since 2.2; a module that does not read segmentations keeps these
  /// defaults). Whether the module opens labelmaps:
  virtual bool opensSegmentations() const { return false; }
  /// The module reads the labelmap `path`, asks the user which label is which, adds what it makes of
  /// them to the scene and takes them as its inputs. False when nothing was added: with the reason in
  /// `error`, or with `error` empty when the user cancelled.
  virtual bool openSegmentation(const QString& path, QString* error)
  {
    (void)path;
    *error = "this module does not open segmentations";
    return false;
  }
  /// File > Export report (since 2.3): the module writes its report files into the existing folder `dir`
  /// (the one the export is assembled in), naming it `shownAs` (where it will be) inside them. True with
  /// `note` empty when it wrote them, true with the reason in `note` when it has nothing to report (the
  /// export goes on without), false with the reason in `note` when writing failed (the export fails).
  virtual bool writeReport(const QString& dir, const QString& shownAs, QString* note)
  {
    (void)dir, (void)shownAs;
    note->clear();
    return true;
  }
};

#define qMedialABCModuleInterface_iid "org.medialabc.Workbench.ModuleInterface/2.3"
Q_DECLARE_INTERFACE(qMedialABCModuleInterface, qMedialABCModuleInterface_iid)
