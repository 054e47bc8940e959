// SPDX-License-Identifier: AGPL-3.0-or-later
#include "OffscreenGui.h"

#include <QGuiApplication>
#include <QString>

#include <iostream>
#include <string>

namespace medialabc::cli {

namespace {
std::string messagePrefix;
}

void EnsureOffscreenGui(const char* who)
{
  messagePrefix = who;
  if (QGuiApplication::instance())
    return;
  static int argc = 1;
  static char name[] = "medialabc";
  static char* argv[] = {name, nullptr};
  qputenv("QT_QPA_PLATFORM", "offscreen"); // nothing is shown: no display needed
  qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& message) {
    if (type == QtCriticalMsg || type == QtFatalMsg)
      std::cerr << messagePrefix << ": Qt: " << message.toStdString() << std::endl;
  });
  new QGuiApplication(argc, argv);
}

} // namespace medialabc::cli
