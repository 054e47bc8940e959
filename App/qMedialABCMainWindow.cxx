// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qMedialABCMainWindow.h"

#include "MedialABCIO.h"
#include "OutputFolder.h"
#include "PhantomGenerator.h"
#include "qMedialABCSceneView.h"
#include "vtkMRMLMedialABCScene.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QLabel>
#include <QMouseEvent>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPluginLoader>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabWidget>
#include <QThread>
#include <QToolBar>

#include <iostream>

using namespace medialabc;

namespace {

/// A mesh file as a model node, as Slicer's model reader makes one: the reader of its format (MedialABCIO),
/// the points in LPS and in double precision, so that a module reads back the numbers of the file.
MRMLModel ReadModel(const QString& path)
{
  MRMLModel model;
  model.name = QFileInfo(path).completeBaseName().toStdString();
  model.polyData = PolyDataFromSurface(ReadSurfaceMeshLPS(path.toStdString(), Frame::LPS));
  return model;
}

} // namespace

qMedialABCMainWindow::qMedialABCMainWindow(QWidget* parent)
  : QMainWindow(parent)
  , Scene(vtkSmartPointer<vtkMRMLMedialABCScene>::New())
{
  this->setWindowTitle("MedialABC Workbench");
  this->View = new QVTKOpenGLNativeWidget(this);
  this->View->setObjectName("View3D");
  this->RenderWindow = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  this->View->setRenderWindow(this->RenderWindow);
  this->Renderer = vtkSmartPointer<vtkRenderer>::New();
  // Slicer's 3D view background: a light blue-grey gradient.
  this->Renderer->GradientBackgroundOn();
  this->Renderer->SetBackground(0.48, 0.48, 0.64);
  this->Renderer->SetBackground2(0.76, 0.76, 0.85);
  this->RenderWindow->AddRenderer(this->Renderer);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  this->RenderWindow->GetInteractor()->SetInteractorStyle(style);
  this->SceneView = std::make_unique<qMedialABCSceneView>(this->Renderer);

  this->Picker = vtkSmartPointer<vtkCellPicker>::New();
  this->Picker->SetTolerance(0.0005);
  this->View->installEventFilter(this);
  this->setCentralWidget(this->View);

  auto* dock = new QDockWidget("Modules", this);
  dock->setObjectName("ModuleDock");
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  this->ModuleTabs = new QTabWidget(dock);
  this->ModuleTabs->setObjectName("ModuleTabs");
  dock->setWidget(this->ModuleTabs);
  // A floating dock is a window of its own, with the icon of the module it shows.
  connect(this->ModuleTabs, &QTabWidget::currentChanged, dock,
          [tabs = this->ModuleTabs, dock](int tab) { dock->setWindowIcon(tabs->tabIcon(tab)); });
  this->addDockWidget(Qt::LeftDockWidgetArea, dock);

  this->PickLabel = new QLabel(this);
  this->statusBar()->addPermanentWidget(this->PickLabel);
  this->statusBar()->showMessage("Ready: File > Open mesh, or start with --demo");
  this->createActions();
}

qMedialABCMainWindow::~qMedialABCMainWindow()
{
  // Panels go before the scene view and the renderer they use.
  this->ModuleTabs->clear();
  delete this->ModuleTabs;
  this->ModuleTabs = nullptr;
  this->SceneView.reset();
}

void qMedialABCMainWindow::createActions()
{
  QMenu* file = this->menuBar()->addMenu("&File");
  QAction* openMesh = file->addAction("Open &mesh...", this, &qMedialABCMainWindow::onOpenMesh, QKeySequence::Open);
  file->addAction("Open se&gmentation...", this, &qMedialABCMainWindow::onOpenSegmentation)
    ->setObjectName("OpenSegmentationAction");
  file->addAction("Open &scene...", this, &qMedialABCMainWindow::onOpenScene);
  file->addAction("Save scene &as...", this, &qMedialABCMainWindow::onSaveScene, QKeySequence::SaveAs);
  file->addSeparator();
  file->addAction("&Export report...", this, &qMedialABCMainWindow::onExportReport);
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);
  QMenu* view = this->menuBar()->addMenu("&View");
  QAction* reset = view->addAction("&Reset view", this, [this] { this->resetView(); }, QKeySequence(Qt::Key_R));
  reset->setObjectName("ResetViewAction");
  reset->setShortcutContext(Qt::ApplicationShortcut);
  QMenu* help = this->menuBar()->addMenu("&Help");
  help->addAction("&About modules", this, &qMedialABCMainWindow::onAbout);

  QToolBar* bar = this->addToolBar("Main");
  bar->setObjectName("MainToolBar");
  bar->addAction(openMesh);
  bar->addAction(reset);
}

QString qMedialABCMainWindow::defaultModulesDirectory()
{
  const QByteArray env = qgetenv("MEDIALABC_MODULES_PATH");
  if (!env.isEmpty())
    return QString::fromLocal8Bit(env);
  return QDir(QCoreApplication::applicationDirPath()).absoluteFilePath("../lib/MedialABCWorkbench/modules");
}

int qMedialABCMainWindow::loadModules(const QString& dir)
{
  const QDir modules(dir);
  if (!modules.exists())
  {
    this->LoadErrors << QString("modules folder %1 does not exist").arg(dir);
    std::cerr << "MedialABCWorkbench: " << this->LoadErrors.last().toStdString() << "\n";
    return 0;
  }
  int loaded = 0;
  for (const QFileInfo& f : modules.entryInfoList(QDir::Files, QDir::Name))
  {
    if (!QLibrary::isLibrary(f.fileName()))
      continue;
    QPluginLoader loader(f.absoluteFilePath());
    QObject* instance = loader.instance();
    auto* module = qobject_cast<qMedialABCModuleInterface*>(instance);
    if (!module)
    {
      this->LoadErrors << QString("%1: %2").arg(f.fileName(), instance ? "not a MedialABC module" : loader.errorString());
      std::cerr << "MedialABCWorkbench: " << this->LoadErrors.last().toStdString() << "\n";
      continue;
    }
    auto* scroll = new QScrollArea(this->ModuleTabs);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(module->createPanel(this, scroll));
    const QIcon icon = module->icon();
    this->ModuleTabs->addTab(scroll, icon, module->title());
    if (this->windowIcon().isNull())
      this->setWindowIcon(icon); // the workbench has no icon of its own: its first module's
    this->Modules.push_back(module);
    ++loaded;
  }
  if (auto* dock = this->findChild<QDockWidget*>("ModuleDock"))
    this->resizeDocks({dock}, {std::max(560, this->width() * 2 / 5)}, Qt::Horizontal);
  this->statusBar()->showMessage(QString("%1 module(s) loaded from %2").arg(loaded).arg(dir), 5000);
  return loaded;
}

QStringList qMedialABCMainWindow::moduleTitles() const
{
  QStringList titles;
  for (const qMedialABCModuleInterface* m : this->Modules)
    titles << m->title();
  return titles;
}

void qMedialABCMainWindow::notifySceneChanged()
{
  for (qMedialABCModuleInterface* m : this->Modules)
    m->sceneChanged();
}

bool qMedialABCMainWindow::openMesh(const QString& path, QString* error)
{
  try
  {
    MRMLModel model = ReadModel(path);
    model.display.color = {0.9, 0.8, 0.7};
    this->Scene->AddModel(std::move(model));
  }
  catch (const std::exception& e)
  {
    if (error)
      *error = QString::fromStdString(e.what());
    return false;
  }
  this->sceneModified();
  this->notifySceneChanged();
  if (!this->CameraSet)
    this->resetView();
  this->statusBar()->showMessage(QString("Opened %1").arg(path), 5000);
  return true;
}

bool qMedialABCMainWindow::openSegmentation(const QString& path, QString* error)
{
  if (this->Modules.empty())
  {
    *error = "no module is loaded to open a segmentation (modules folder " + defaultModulesDirectory() + ")";
    return false;
  }
  // The labelmap is the module's to read: the workbench knows meshes and scenes, the module what its labels are for.
  for (qMedialABCModuleInterface* m : this->Modules)
    if (m->opensSegmentations())
    {
      if (!m->openSegmentation(path, error))
        return false;
      this->sceneModified();
      this->notifySceneChanged();
      if (!this->CameraSet)
        this->resetView();
      this->statusBar()->showMessage(QString("Opened segmentation %1").arg(path), 5000);
      return true;
    }
  *error = "none of the loaded modules (" + this->moduleTitles().join(", ") + ") opens segmentations";
  return false;
}

bool qMedialABCMainWindow::openScene(const QString& dir, QString* error)
{
  try
  {
    this->Scene->Read(dir.toStdString());
  }
  catch (const std::exception& e)
  {
    if (error)
      *error = QString::fromStdString(e.what());
    return false;
  }
  for (qMedialABCModuleInterface* m : this->Modules)
    m->sceneReplaced();
  this->sceneModified();
  this->notifySceneChanged();
  this->resetView();
  this->statusBar()->showMessage(QString("Opened scene %1").arg(dir), 5000);
  return true;
}

bool qMedialABCMainWindow::saveScene(const QString& dir, QString* error)
{
  for (qMedialABCModuleInterface* m : this->Modules)
    m->sceneAboutToBeSaved();
  try
  {
    WriteOutputFolder(dir.toStdString(), "medialabc workbench",
                      [this](const std::string& tmp) { this->Scene->Write(tmp); });
  }
  catch (const std::exception& e)
  {
    if (error)
      *error = QString::fromStdString(e.what());
    return false;
  }
  this->statusBar()->showMessage(QString("Saved scene %1").arg(dir), 5000);
  return true;
}

bool qMedialABCMainWindow::exportReport(const QString& dir, QString* error)
{
  for (const qMedialABCModuleInterface* m : this->Modules)
    if (m->isBusy())
    {
      if (error)
        *error = m->title() + " is computing: export the report when it is done";
      return false;
    }
  this->render();
  const QImage view = this->View->grabFramebuffer();
  QString tables;
  for (const qMedialABCModuleInterface* m : this->Modules)
    tables += m->reportTables();
  QStringList notes;
  try
  {
    // Assembled in a fresh sibling and put in place when complete: a failure leaves no half report, and
    // a folder of the user's is never written into.
    WriteOutputFolder(dir.toStdString(), "medialabc workbench", [&](const std::string& tmp) {
      const QString folder = QString::fromStdString(tmp);
      if (!view.save(folder + "/view.png"))
        throw Error(dir.toStdString() + "/view.png: cannot write the image");
      QFile tsv(folder + "/tables.tsv");
      if (!tsv.open(QIODevice::WriteOnly | QIODevice::Text) || tsv.write(tables.toUtf8()) < 0 || !tsv.flush())
        throw Error(dir.toStdString() + "/tables.tsv: " + tsv.errorString().toStdString());
      for (qMedialABCModuleInterface* m : this->Modules)
      {
        QString note;
        if (!m->writeReport(folder, dir, &note))
          throw Error(note.toStdString());
        if (!note.isEmpty())
          notes << note;
      }
    });
  }
  catch (const std::exception& e)
  {
    if (error)
      *error = QString::fromStdString(e.what());
    return false;
  }
  this->statusBar()->showMessage(QString("Report written in %1%2").arg(dir, notes.isEmpty() ? QString() : "; " + notes.join("; ")),
                                 10000);
  return true;
}

bool qMedialABCMainWindow::openDemo(const QString& cacheDir, QString* error)
{
  const QDir dir(cacheDir);
  if (!QFileInfo::exists(dir.filePath("truth.json")))
  {
    this->statusBar()->showMessage("Making the sample case (phantom seed 1)...");
    try
    {
      phantom::WritePhantom(phantom::GeneratePhantom(phantom::PhantomOptions{}), cacheDir.toStdString());
    }
    catch (const std::exception& e)
    {
      *error = QString("cannot make the sample case in %1: %2").arg(cacheDir, e.what());
      return false;
    }
  }
  for (const char* mesh : {"lca.stl", "rca.stl", "lv.stl"})
    if (!this->openMesh(dir.filePath(mesh), error))
      return false;
  if (this->Modules.empty())
  {
    *error = "no module is loaded (modules folder " + defaultModulesDirectory() + ")";
    return false;
  }
  for (qMedialABCModuleInterface* m : this->Modules)
    if (!m->openCase(cacheDir, error))
      return false;
  return true;
}

QString qMedialABCMainWindow::moduleErrors() const
{
  QStringList errors;
  for (const qMedialABCModuleInterface* m : this->Modules)
    if (!m->lastError().isEmpty())
      errors << m->title() + ": " + m->lastError();
  return errors.join("; ");
}

bool qMedialABCMainWindow::waitForModules(int timeoutMs)
{
  QElapsedTimer timer;
  timer.start();
  auto busy = [this] {
    for (const qMedialABCModuleInterface* m : this->Modules)
      if (m->isBusy())
        return true;
    return false;
  };
  while (busy())
  {
    if (timer.elapsed() > timeoutMs)
      return false;
    QApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(10);
  }
  QApplication::processEvents();
  return true;
}

QImage qMedialABCMainWindow::grabWindow()
{
  this->render();
  QImage window = this->grab().toImage().convertToFormat(QImage::Format_RGB32);
  // QOpenGLWidget content comes from its framebuffer; paint it over the widget's place in the window.
  const QImage view = this->View->grabFramebuffer();
  QPainter painter(&window);
  const QPoint at = this->View->mapTo(this, QPoint(0, 0));
  painter.drawImage(QRect(at, this->View->size()), view);
  painter.end();
  return window;
}

vtkMRMLMedialABCScene* qMedialABCMainWindow::scene()
{
  return this->Scene;
}

void qMedialABCMainWindow::sceneModified()
{
  this->SceneView->update(this->Scene);
  this->render();
}

vtkActor* qMedialABCMainWindow::actorForNode(const std::string& nodeID)
{
  return this->SceneView->actor(nodeID);
}

vtkRenderer* qMedialABCMainWindow::renderer()
{
  return this->Renderer;
}

void qMedialABCMainWindow::render()
{
  this->RenderWindow->Render();
  this->View->update();
}

void qMedialABCMainWindow::resetView()
{
  // From the front (anterior: -y in LPS), superior up, as Slicer's 3D view starts.
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, -1, 0);
  camera->SetViewUp(0, 0, 1);
  this->Renderer->ResetCamera();
  this->Renderer->ResetCameraClippingRange();
  this->CameraSet = this->Renderer->VisibleActorCount() > 0;
  this->render();
}

void qMedialABCMainWindow::showStatusMessage(const QString& message)
{
  this->statusBar()->showMessage(message, 8000);
}

void qMedialABCMainWindow::setPickHandler(PickHandler handler)
{
  this->Pick = std::move(handler);
}

bool qMedialABCMainWindow::eventFilter(QObject* watched, QEvent* event)
{
  // Clicks are told from camera drags here, in Qt: once the trackball style has the mouse (it grabs
  // the interactor's focus on a button press), VTK delivers the release to the style alone.
  if (watched == this->View && (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseButtonRelease))
  {
    auto* mouse = static_cast<QMouseEvent*>(event);
    if (mouse->button() == Qt::LeftButton && mouse->modifiers() == Qt::NoModifier)
    {
      if (event->type() == QEvent::MouseButtonPress)
        this->PressPosition = mouse->pos();
      else if ((mouse->pos() - this->PressPosition).manhattanLength() <= 3)
      {
        const double ratio = this->View->devicePixelRatioF();
        this->pickAt(int(mouse->pos().x() * ratio), int((this->View->height() - mouse->pos().y() - 1) * ratio));
      }
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

void qMedialABCMainWindow::pickAt(int x, int y)
{
  if (!this->Picker->Pick(x, y, 0, this->Renderer) || this->Picker->GetCellId() < 0)
  {
    this->PickLabel->clear();
    return;
  }
  double point[3];
  this->Picker->GetPickPosition(point);
  const std::string id = this->SceneView->nodeID(this->Picker->GetActor());
  const MRMLModel* model = this->Scene->GetModel(id);
  this->PickLabel->setText(QString("%1 (%2, %3, %4) mm LPS")
                             .arg(model ? QString::fromStdString(model->name) : QString("?"))
                             .arg(point[0], 0, 'f', 1)
                             .arg(point[1], 0, 'f', 1)
                             .arg(point[2], 0, 'f', 1));
  if (this->Pick)
    this->Pick(point, id);
}

void qMedialABCMainWindow::onOpenMesh()
{
  const QStringList files = QFileDialog::getOpenFileNames(this, "Open mesh", QString(),
                                                          "Meshes (*.stl *.obj *.ply *.vtp *.vtk *.off);;All files (*)");
  for (const QString& f : files)
  {
    QString error;
    if (!this->openMesh(f, &error))
      QMessageBox::warning(this, "Open mesh", error);
  }
}

void qMedialABCMainWindow::onOpenSegmentation()
{
  const QString file = QFileDialog::getOpenFileName(
    this, "Open segmentation", QString(),
    "Labelmaps (*.nii *.nii.gz *.nrrd *.seg.nrrd *.mha *.mhd);;All files (*)");
  QString error;
  if (!file.isEmpty() && !this->openSegmentation(file, &error) && !error.isEmpty())
    QMessageBox::warning(this, "Open segmentation", error);
}

void qMedialABCMainWindow::onOpenScene()
{
  const QString dir = QFileDialog::getExistingDirectory(this, "Open scene folder (Scene.mrml + Data/)");
  QString error;
  if (!dir.isEmpty() && !this->openScene(dir, &error))
    QMessageBox::warning(this, "Open scene", error);
}

void qMedialABCMainWindow::onSaveScene()
{
  const QString dir = QFileDialog::getSaveFileName(this, "Save scene folder", "MedialABC-scene", QString(), nullptr,
                                                   QFileDialog::ShowDirsOnly);
  QString error;
  if (!dir.isEmpty() && !this->saveScene(dir, &error))
    QMessageBox::warning(this, "Save scene", error);
}

void qMedialABCMainWindow::onExportReport()
{
  const QString dir = QFileDialog::getSaveFileName(this, "Export report folder", "MedialABC-report", QString(), nullptr,
                                                   QFileDialog::ShowDirsOnly);
  QString error;
  if (!dir.isEmpty() && !this->exportReport(dir, &error))
    QMessageBox::warning(this, "Export report", error);
}

void qMedialABCMainWindow::onAbout()
{
  QString text = "Modules folder: " + defaultModulesDirectory() + "\nLoaded: " + this->moduleTitles().join(", ");
  if (!this->LoadErrors.isEmpty())
    text += "\nNot loaded:\n" + this->LoadErrors.join("\n");
  QMessageBox::information(this, "MedialABC Workbench", text);
}
