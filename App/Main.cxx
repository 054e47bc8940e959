// SPDX-License-Identifier: AGPL-3.0-or-later
// MedialABCWorkbench [--modules DIR] [--demo [--screenshot FILE.png] [--size WxH]] [MESH ...]
#include "qMedialABCMainWindow.h"
#include "ProcessAllocator.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QImage>
#include <QStandardPaths>
#include <QSurfaceFormat>

#include <iostream>

int main(int argc, char* argv[])
{
  medialabc::ConfigureProcessAllocator();
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("MedialABCWorkbench");
  QApplication::setOrganizationName("MedialABC");

  QCommandLineParser parser;
  parser.setApplicationDescription("MedialABC Workbench: coronary territories after Medial-ABC");
  parser.addHelpOption();
  const QCommandLineOption modules("modules", "Load the modules of DIR (default: $MEDIALABC_MODULES_PATH, else "
                                              "lib/MedialABCWorkbench/modules beside bin/).", "DIR");
  const QCommandLineOption demo("demo", "Open the sample case (phantom seed 1) and run it.");
  const QCommandLineOption demoDir("demo-dir", "Where the sample case is kept (default: the user's cache folder).", "DIR");
  const QCommandLineOption screenshot("screenshot", "With --demo: save the window as FILE.png once the run is done, and exit.", "FILE");
  const QCommandLineOption size("size", "Window size (default 1600x1000).", "WxH", "1600x1000");
  parser.addOptions({modules, demo, demoDir, screenshot, size});
  parser.addPositionalArgument("mesh", "Meshes to open (STL, OBJ, PLY, VTP, VTK, OFF).", "[MESH...]");
  parser.process(app);

  qMedialABCMainWindow window;
  const QStringList wh = parser.value(size).split('x');
  if (wh.size() != 2 || wh[0].toInt() < 200 || wh[1].toInt() < 200)
  {
    std::cerr << "MedialABCWorkbench: --size " << parser.value(size).toStdString() << ": expected WxH, e.g. 1600x1000\n";
    return 2;
  }
  window.resize(wh[0].toInt(), wh[1].toInt());
  const QString modulesDir = parser.isSet(modules) ? parser.value(modules) : qMedialABCMainWindow::defaultModulesDirectory();
  window.loadModules(modulesDir);
  window.show();
  for (const QString& mesh : parser.positionalArguments())
  {
    QString error;
    if (!window.openMesh(mesh, &error))
      std::cerr << "MedialABCWorkbench: " << error.toStdString() << "\n";
  }
  if (parser.isSet(screenshot) && !parser.isSet(demo))
  {
    std::cerr << "MedialABCWorkbench: --screenshot needs --demo\n";
    return 2;
  }
  if (!parser.isSet(demo))
    return app.exec();

  QString cache = parser.value(demoDir);
  if (cache.isEmpty())
    cache = QDir(QStandardPaths::writableLocation(QStandardPaths::CacheLocation)).filePath("sample-phantom-seed1");
  QString error;
  if (!window.openDemo(cache, &error))
  {
    std::cerr << "MedialABCWorkbench: --demo: " << error.toStdString() << "\n";
    return 1;
  }
  if (!parser.isSet(screenshot))
    return app.exec();
  if (!window.waitForModules(600000))
  {
    std::cerr << "MedialABCWorkbench: --demo: the run did not finish within 10 minutes\n";
    return 1;
  }
  window.waitForModules(1000); // let the panel's result handlers and the view settle
  if (const QString failed = window.moduleErrors(); !failed.isEmpty())
  {
    std::cerr << "MedialABCWorkbench: --demo: the run failed: " << failed.toStdString() << "\n";
    return 1;
  }
  if (!window.view()->isValid())
  {
    std::cerr << "MedialABCWorkbench: --screenshot: the 3D view has no OpenGL context (QT_QPA_PLATFORM=offscreen has "
                 "none here; run under an X server, e.g. xvfb-run -a)\n";
    return 1;
  }
  const QImage image = window.grabWindow();
  if (!image.save(parser.value(screenshot)))
  {
    std::cerr << "MedialABCWorkbench: " << parser.value(screenshot).toStdString() << ": cannot write the PNG\n";
    return 1;
  }
  return 0;
}
