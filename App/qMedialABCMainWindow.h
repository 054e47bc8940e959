// SPDX-License-Identifier: AGPL-3.0-or-later
// The workbench window: a 3D view (QVTKOpenGLNativeWidget, trackball camera, surface picking), the
// module dock filled by the plugins of the modules folder, File > Open mesh / Open segmentation / Open
// scene / Save scene / Export report, and a status bar. It is the qMedialABCHostInterface the modules see.
#pragma once

#include "qMedialABCHostInterface.h"
#include "vtkMRMLMedialABCScene.h"

#include <vtkSmartPointer.h>

#include <QMainWindow>
#include <QPoint>
#include <QStringList>

#include <memory>
#include <vector>

class QLabel;
class QTabWidget;
class QVTKOpenGLNativeWidget;
class qMedialABCSceneView;
class vtkCellPicker;
class vtkGenericOpenGLRenderWindow;

class qMedialABCMainWindow : public QMainWindow, public qMedialABCHostInterface
{
  Q_OBJECT
public:
  explicit qMedialABCMainWindow(QWidget* parent = nullptr);
  ~qMedialABCMainWindow() override;

  /// Loads every plugin of `dir` that implements qMedialABCModuleInterface; returns how many. What
  /// could not be loaded is reported on stderr and in loadErrors().
  int loadModules(const QString& dir);
  /// The modules folder: --modules, else $MEDIALABC_MODULES_PATH, else lib/MedialABCWorkbench/modules
  /// beside the executable's bin/ folder.
  static QString defaultModulesDirectory();
  const QStringList& loadErrors() const { return this->LoadErrors; }
  QStringList moduleTitles() const;

  /// File > Open mesh without the dialog; false (and a message box unless quiet) on failure.
  bool openMesh(const QString& path, QString* error = nullptr);
  /// File > Open segmentation without the file dialog: the first module that opens segmentations reads
  /// the labelmap and asks which label is which (qMedialABCModuleInterface::openSegmentation). False
  /// with the reason in `error`, or with `error` empty when the user cancelled.
  bool openSegmentation(const QString& path, QString* error);
  bool openScene(const QString& dir, QString* error = nullptr);
  bool saveScene(const QString& dir, QString* error = nullptr);
  /// The folder `dir` (new, empty, or an earlier export): view.png (the 3D view), tables.tsv (the
  /// modules' tables) and each module's report files (MedialABC's: report.pdf, bullseye.png, aha17.tsv,
  /// result/), written in a sibling and put in place when complete. False with the reason in `error`.
  bool exportReport(const QString& dir, QString* error = nullptr);

  /// The sample case (phantom seed 1) in `cacheDir`, made with the phantom library when absent, loaded
  /// and handed to the modules. False with the reason in `error`.
  bool openDemo(const QString& cacheDir, QString* error);
  /// Waits (processing events) until no module is busy; false after `timeoutMs`.
  bool waitForModules(int timeoutMs);
  /// The modules' lastError()s, "title: error" joined by "; ", empty when none failed.
  QString moduleErrors() const;
  /// The whole window with the 3D view's content, as it is on screen.
  QImage grabWindow();

  QVTKOpenGLNativeWidget* view() const { return this->View; }

  // qMedialABCHostInterface; the scene is MedialABC's MRML scene container.
  vtkMRMLMedialABCScene* scene() override;
  void sceneModified() override;
  vtkActor* actorForNode(const std::string& nodeID) override;
  vtkRenderer* renderer() override;
  void render() override;
  void resetView() override;
  void showStatusMessage(const QString& message) override;
  void setPickHandler(PickHandler handler) override;

private slots:
  void onOpenMesh();
  void onOpenSegmentation();
  void onOpenScene();
  void onSaveScene();
  void onExportReport();
  void onAbout();

private:
  void createActions();
  void notifySceneChanged();
  bool eventFilter(QObject* watched, QEvent* event) override;
  void pickAt(int x, int y);

  QVTKOpenGLNativeWidget* View = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> RenderWindow;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkMRMLMedialABCScene> Scene;
  std::unique_ptr<qMedialABCSceneView> SceneView;
  vtkSmartPointer<vtkCellPicker> Picker;
  QPoint PressPosition;
  PickHandler Pick;
  QTabWidget* ModuleTabs = nullptr;
  QLabel* PickLabel = nullptr;
  std::vector<qMedialABCModuleInterface*> Modules;
  QStringList LoadErrors;
  bool CameraSet = false;
};
