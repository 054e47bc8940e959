// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCDemoCase.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

bool qSlicerMedialABCDemoCase::Read(const QString& dir, qSlicerMedialABCDemoCase* demo, QString* error)
{
  QFile file(dir + "/truth.json");
  if (!file.open(QIODevice::ReadOnly))
  {
    *error = file.fileName() + ": " + file.errorString();
    return false;
  }
  const QJsonObject truth = QJsonDocument::fromJson(file.readAll()).object();
  demo->file = file.fileName();
  demo->arteries.clear();
  for (const QJsonValue& a : truth.value("arteries").toArray())
  {
    const QJsonObject artery = a.toObject();
    Artery entry;
    entry.name = artery.value("name").toString();
    entry.mesh = QFileInfo(artery.value("file").toString()).completeBaseName();
    const QJsonArray click = artery.value("root_click").toArray();
    entry.hasRootClick = click.size() == 3;
    if (entry.hasRootClick)
      entry.rootClick = {click[0].toDouble(), click[1].toDouble(), click[2].toDouble()};
    demo->arteries.push_back(entry);
  }
  demo->lvMesh = QFileInfo(truth.value("lv").toObject().value("file").toString()).completeBaseName();
  return true;
}
