// SPDX-License-Identifier: AGPL-3.0-or-later
// The radiologist's session through the panel's own controls, in the workbench with the MedialABC
// plugin loaded from the modules folder: open the sample meshes, tick the inputs, place the roots
// (one by a click on the surface in the 3D view, one in the spin boxes), Apply and wait, compare the
// segment tree with the core's answer, move the delta_min slider, add an obstruction and compare the
// at-risk volume with the core's TerritoryIndex, save the scene and open it again; open another saved
// scene and check that nothing of the case before is published into it.
#include "HeartPipeline.h"
#include "MedialABCIO.h"
#include "ResultWriter.h"
#include "qMedialABCMainWindow.h"
#include "vtkMRMLMedialABCScene.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCoordinate.h>
#include <vtkMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTable.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

using namespace medialabc;

namespace {

int CountItems(QTreeWidget* tree)
{
  int n = 0;
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    ++n;
  return n;
}

Vec3 JsonPoint(const QJsonValue& v)
{
  const QJsonArray a = v.toArray();
  return {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
}

} // namespace

class MedialABCWidgetTest : public QObject
{
  Q_OBJECT
private slots:
  void initTestCase();
  void session();

private:
  /// Scrolls the module panel to `w` and saves the window as NAME.png in the test output folder.
  void snapshot(QWidget* w, const char* name)
  {
    for (QWidget* p = w; p; p = p->parentWidget())
      if (auto* scroll = qobject_cast<QScrollArea*>(p))
      {
        scroll->ensureWidgetVisible(w, 10, 10);
        break;
      }
    QTest::qWait(50);
    QVERIFY(this->Window->grabWindow().save(QDir(MEDIALABC_TEST_OUTPUT_DIR).filePath(QString(name) + ".png")));
  }
  template <class T>
  T* child(const char* name)
  {
    T* w = this->Window->findChild<T*>(name);
    if (!w)
      qFatal("no widget %s", name);
    return w;
  }
  QString Sample;
  QJsonObject Truth;
  std::unique_ptr<qMedialABCMainWindow> Window;
};

void MedialABCWidgetTest::initTestCase()
{
  this->Sample = QDir(MEDIALABC_TEST_OUTPUT_DIR).filePath("sample-phantom-seed1");
  if (!QFileInfo::exists(this->Sample + "/truth.json"))
  {
    QProcess phantom;
    phantom.start(MEDIALABC_PHANTOM, {"--seed", "1", "--out", this->Sample});
    QVERIFY(phantom.waitForFinished(300000));
    QCOMPARE(phantom.exitCode(), 0);
  }
  QFile truth(this->Sample + "/truth.json");
  QVERIFY(truth.open(QIODevice::ReadOnly));
  this->Truth = QJsonDocument::fromJson(truth.readAll()).object();

  this->Window = std::make_unique<qMedialABCMainWindow>();
  this->Window->resize(1500, 950);
  QCOMPARE(this->Window->loadModules(MEDIALABC_MODULES_DIR), 1);
  QCOMPARE(this->Window->moduleTitles(), QStringList{"MedialABC"});
  this->Window->show();
  QVERIFY(QTest::qWaitForWindowExposed(this->Window.get()));
}

void MedialABCWidgetTest::session()
{
  qMedialABCMainWindow& w = *this->Window;
  for (const char* mesh : {"lca.stl", "rca.stl", "lv.stl"})
  {
    QString error;
    QVERIFY2(w.openMesh(this->Sample + "/" + mesh, &error), qPrintable(error));
  }
  // Inputs: tick lca and rca, choose lv.
  auto* arteries = child<QListWidget>("ArteryList");
  QCOMPARE(arteries->count(), 3);
  for (const char* name : {"lca", "rca"})
  {
    const auto found = arteries->findItems(name, Qt::MatchExactly);
    QCOMPARE(found.size(), 1);
    found[0]->setCheckState(Qt::Checked);
  }
  auto* lvCombo = child<QComboBox>("LVCombo");
  lvCombo->setCurrentIndex(lvCombo->findText("lv"));
  auto* rootArtery = child<QComboBox>("RootArteryCombo");
  QCOMPARE(rootArtery->count(), 2);

  std::vector<Vec3> roots;
  for (const QJsonValue& a : this->Truth.value("arteries").toArray())
    roots.push_back(JsonPoint(a.toObject().value("root_click")));
  QCOMPARE(int(roots.size()), 2);

  // LCA's root by a click on its surface in the 3D view, over a point of the left main's centreline a
  // few mm from the ostium (root_click itself lies off the surface, past the ostium's end).
  rootArtery->setCurrentIndex(rootArtery->findText("lca"));
  QTest::mouseClick(child<QPushButton>("PlaceRootButton"), Qt::LeftButton);
  w.resetView();
  const QJsonObject leftMain = this->Truth.value("arteries").toArray()[0].toObject().value("branches").toArray()[0].toObject();
  const Vec3 target = JsonPoint(leftMain.value("points").toArray()[10]);
  const double radius = leftMain.value("radii").toArray()[10].toDouble();
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  coordinate->SetValue(target[0], target[1], target[2]);
  const int* display = coordinate->GetComputedDisplayValue(w.renderer());
  const int clickX = display[0], clickY = display[1];
  QVTKOpenGLNativeWidget* view = w.view();
  const double ratio = view->devicePixelRatioF();
  const QPoint click(int(clickX / ratio), view->height() - 1 - int(clickY / ratio));
  QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, click);
  const Vec3 picked{child<QDoubleSpinBox>("RootX")->value(), child<QDoubleSpinBox>("RootY")->value(),
                    child<QDoubleSpinBox>("RootZ")->value()};
  qInfo() << "picked LCA root" << picked[0] << picked[1] << picked[2] << "centreline point" << target[0] << target[1]
          << target[2] << "radius" << radius;
  QVERIFY2(Distance(picked, target) < radius + 1.0, "the click did not land on the LCA wall over the left main");
  QVERIFY(!child<QPushButton>("PlaceRootButton")->isChecked()); // one click places one root
  roots[0] = picked; // what the panel holds (spin boxes show 2 decimals, the node the picked point)
  {
    const std::string id = w.scene()->GetParameterNode()->GetNthNodeReferenceID("arteryRoots", 0);
    QVERIFY(w.scene()->GetMarkups(id) && w.scene()->GetMarkups(id)->points.size() == 1);
    roots[0] = w.scene()->GetMarkups(id)->points[0];
  }
  // RCA's root typed into the spin boxes.
  rootArtery->setCurrentIndex(rootArtery->findText("rca"));
  const char* spins[3] = {"RootX", "RootY", "RootZ"};
  for (int k = 0; k < 3; ++k)
    child<QDoubleSpinBox>(spins[k])->setValue(roots[1][k]);
  roots[1] = {child<QDoubleSpinBox>("RootX")->value(), child<QDoubleSpinBox>("RootY")->value(),
              child<QDoubleSpinBox>("RootZ")->value()};

  // Apply, then Cancel at once: the run stops after the first artery and shows nothing.
  auto* tree = child<QTreeWidget>("SegmentTree");
  QTest::mouseClick(child<QPushButton>("ApplyButton"), Qt::LeftButton);
  QVERIFY(child<QPushButton>("CancelButton")->isEnabled()); // the run is off the GUI thread
  QTest::mouseClick(child<QPushButton>("CancelButton"), Qt::LeftButton);
  QVERIFY(w.waitForModules(900000));
  QVERIFY(child<QLabel>("ProgressLabel")->text().startsWith("cancelled"));
  QCOMPARE(CountItems(tree), 0);

  QTest::mouseClick(child<QPushButton>("ApplyButton"), Qt::LeftButton);
  QVERIFY(w.waitForModules(900000));

  // The core's answer for the same inputs.
  HeartPipeline heart;
  const char* files[2] = {"lca.stl", "rca.stl"};
  for (int a = 0; a < 2; ++a)
  {
    const std::string path = (this->Sample + "/" + files[a]).toStdString();
    ArteryParameters p;
    p.rootPoints = {roots[a]};
    heart.AddArtery("artery" + std::to_string(a), path, ReadSurfaceMeshLPS(path, Frame::LPS)).SetParameters(p);
  }
  const std::string lvPath = (this->Sample + "/lv.stl").toStdString();
  heart.SetLV(lvPath, ReadSurfaceMeshLPS(lvPath, Frame::LPS));
  heart.Update();
  const int segments = int(heart.Forest().segmentEnd.size());
  qInfo() << "segments after Apply" << CountItems(tree) << "core" << segments;
  QCOMPARE(CountItems(tree), segments);
  QCOMPARE(tree->topLevelItemCount(), 2); // a tree per artery: segments hang from their parents

  // A segment marked as supplying no myocardium: its territory goes to the others (segment-lv only).
  QTreeWidgetItem* first = tree->topLevelItem(0);
  tree->setCurrentItem(first); // highlighted in the 3D view
  first->setCheckState(0, Qt::Unchecked);
  QVERIFY(w.waitForModules(900000));
  QCOMPARE(w.scene()->GetParameterNode()->GetNoTerritorySegments(), std::vector<int>{0});
  first = tree->topLevelItem(0);
  QCOMPARE(first->checkState(0), Qt::Unchecked);
  QCOMPARE(first->text(4), QString("0.00"));
  HeartParameters noTerritory;
  noTerritory.noTerritorySegments = {0};
  heart.SetParameters(noTerritory);
  heart.Update();
  const std::vector<SegmentRow> rows = BuildSegmentRows(heart);
  QCOMPARE(int(rows.size()), segments);
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
  {
    const int s = (*it)->data(0, Qt::UserRole).toInt();
    QCOMPARE((*it)->text(4), QString::number(rows[s].territoryVolumeMm3 / 1000.0, 'f', 2));
  }
  snapshot(tree, "workbench-segments");

  // delta_min by the slider: far to the right keeps only the main paths.
  auto* slider = child<QSlider>("DeltaMinSlider");
  slider->setValue(900);
  QVERIFY(!child<QCheckBox>("DeltaMinAutoCheck")->isChecked());
  QVERIFY(w.waitForModules(900000));
  const double deltaMin = w.scene()->GetParameterNode()->GetDeltaMin();
  for (int a = 0; a < 2; ++a)
  {
    ArteryParameters p = heart.Artery(a).Parameters();
    p.deltaMin = deltaMin;
    heart.Artery(a).SetParameters(p);
  }
  heart.Update();
  const int fewer = int(heart.Forest().segmentEnd.size());
  qInfo() << "delta_min" << deltaMin << "segments" << CountItems(tree) << "core" << fewer;
  QVERIFY2(fewer != segments, "the slider position chosen does not change the segment count");
  QCOMPARE(CountItems(tree), fewer);
  // The stage cache: the slider re-ran from `shave`; the CDT, the graph and the LV mesh were kept.
  auto* stages = child<QTreeWidget>("StageTree");
  auto stageText = [&](int artery, const char* stage) {
    QTreeWidgetItem* a = stages->topLevelItem(artery);
    for (int k = 0; a && k < a->childCount(); ++k)
      if (a->child(k)->text(0) == stage)
        return a->child(k)->text(1);
    return QString("missing");
  };
  for (int a = 0; a < 2; ++a)
  {
    for (const char* cached : {"check", "cdt", "graph", "forward", "backward", "outrageous"})
      QCOMPARE(stageText(a, cached), QString("cached"));
    QVERIFY(stageText(a, "shave") != "cached" && stageText(a, "shave") != "missing");
  }
  QCOMPARE(stageText(2, "tets-lv"), QString("cached"));

  // theta_max in degrees: the spin box drives the node, and the segments follow the core's answer.
  child<QComboBox>("ThetaMaxModeCombo")->setCurrentIndex(1);
  child<QDoubleSpinBox>("ThetaMaxSpinBox")->setValue(20.0);
  QVERIFY(w.waitForModules(900000));
  QCOMPARE(w.scene()->GetParameterNode()->GetThetaMaxMode(), int(vtkMRMLMedialABCParameterNode::ThetaMaxModeDegrees));
  QCOMPARE(w.scene()->GetParameterNode()->GetThetaMaxDegrees(), 20.0);
  for (int a = 0; a < 2; ++a)
  {
    ArteryParameters p = heart.Artery(a).Parameters();
    p.thetaMaxDegrees = 20.0;
    heart.Artery(a).SetParameters(p);
  }
  heart.Update();
  const int straightened = int(heart.Forest().segmentEnd.size());
  qInfo() << "theta_max 20 degrees: segments" << CountItems(tree) << "core" << straightened;
  QCOMPARE(CountItems(tree), straightened);
  QCOMPARE(stageText(0, "shave"), QString("cached"));
  QVERIFY(stageText(0, "straighten") != "cached");
  // Back to the 95th percentile for the rest of the session.
  child<QComboBox>("ThetaMaxModeCombo")->setCurrentIndex(0);
  child<QDoubleSpinBox>("ThetaMaxSpinBox")->setValue(95.0);
  QVERIFY(w.waitForModules(900000));
  for (int a = 0; a < 2; ++a)
  {
    ArteryParameters p = heart.Artery(a).Parameters();
    p.thetaMaxDegrees.reset();
    p.thetaMaxPercentile = 95.0;
    heart.Artery(a).SetParameters(p);
  }
  heart.Update();
  QCOMPARE(CountItems(tree), fewer);

  // A manual split point (§5.1) clicked on the LAD at 60 % of its length: one segment more.
  auto branchPoint = [&](const char* name, double at) {
    for (const QJsonValue& b : this->Truth.value("arteries").toArray()[0].toObject().value("branches").toArray())
      if (b.toObject().value("name").toString() == name)
      {
        const QJsonArray points = b.toObject().value("points").toArray();
        return JsonPoint(points[int(at * (points.size() - 1))]);
      }
    return Vec3{};
  };
  QTest::mouseClick(child<QPushButton>("SplitPointButton"), Qt::LeftButton);
  w.resetView();
  const Vec3 splitTarget = branchPoint("LAD", 0.6);
  coordinate->SetValue(splitTarget[0], splitTarget[1], splitTarget[2]);
  display = coordinate->GetComputedDisplayValue(w.renderer());
  QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(int(display[0] / ratio), view->height() - 1 - int(display[1] / ratio)));
  QVERIFY(w.waitForModules(900000));
  std::vector<Vec3> splits;
  for (const MRMLMarkups& m : w.scene()->GetMarkupsNodes())
    if (m.name == "MedialABC split points")
      splits = m.points;
  QCOMPARE(int(splits.size()), 1);
  {
    ArteryParameters p = heart.Artery(0).Parameters();
    p.splitPoints = splits;
    heart.Artery(0).SetParameters(p);
  }
  heart.Update();
  const int split = int(heart.Forest().segmentEnd.size());
  qInfo() << "split point" << splits[0][0] << splits[0][1] << splits[0][2] << "segments" << CountItems(tree) << "core" << split;
  QCOMPARE(split, fewer + 1);
  QCOMPARE(CountItems(tree), split);

  // An obstruction on the LAD at 30 % of its length, typed in and added.
  const Vec3 lad = branchPoint("LAD", 0.3);
  const char* obstruction[3] = {"ObstructionX", "ObstructionY", "ObstructionZ"};
  for (int k = 0; k < 3; ++k)
    child<QDoubleSpinBox>(obstruction[k])->setValue(lad[k]);
  const Vec3 typed{child<QDoubleSpinBox>("ObstructionX")->value(), child<QDoubleSpinBox>("ObstructionY")->value(),
                   child<QDoubleSpinBox>("ObstructionZ")->value()};
  QTest::mouseClick(child<QPushButton>("AddObstructionButton"), Qt::LeftButton);
  auto* table = child<QTableWidget>("ObstructionTable");
  QCOMPARE(table->rowCount(), 2); // the point and the union
  const AtRisk answer = heart.Index().Query(typed);
  const double shown = table->item(0, 5)->data(Qt::UserRole).toDouble();
  qInfo() << "at risk" << shown << "mm3, core" << answer.volumeMm3;
  QVERIFY(answer.volumeMm3 > 0);
  QVERIFY(std::abs(shown - answer.volumeMm3) <= 1e-9 * answer.volumeMm3);
  QCOMPARE(table->item(0, 5)->text(), QString::number(answer.volumeMm3 / 1000.0, 'f', 2));
  QCOMPARE(table->item(1, 6)->text(), QString::number(100.0 * answer.fraction, 'f', 1));
  // The bifurcation columns say what the core says (the LAD's 30 % point is clear of every diagonal).
  QCOMPARE(table->columnCount(), 9);
  QCOMPARE(table->item(0, 7)->text(), answer.bifurcation.lesion ? QString("lesion") : QString());
  QCOMPARE(table->item(0, 8)->text().isEmpty(), !answer.bifurcation.lesion);

  // A click on the first diagonal, shaved off the axis at this delta_min: refused (more than 5 mm from
  // every axis node), the answer shown stays.
  QTest::mouseClick(child<QPushButton>("PlaceObstructionButton"), Qt::LeftButton);
  w.resetView();
  auto clickOn = [&](const Vec3& p) {
    coordinate->SetValue(p[0], p[1], p[2]);
    const int* d = coordinate->GetComputedDisplayValue(w.renderer());
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(int(d[0] / ratio), view->height() - 1 - int(d[1] / ratio)));
  };
  clickOn(branchPoint("D1", 0.5));
  QCOMPARE(table->rowCount(), 2);
  QCOMPARE(table->item(0, 5)->data(Qt::UserRole).toDouble(), shown);
  QVERIFY(child<QLabel>("ObstructionMessage")->text().startsWith("not added"));

  // A second obstruction by a click on the proximal RCA (10 %, in sight of the anterior view): its own
  // row, and the union of the two. The button stays down: each click adds a point.
  QVERIFY(child<QPushButton>("PlaceObstructionButton")->isChecked());
  Vec3 rca{};
  for (const QJsonValue& b : this->Truth.value("arteries").toArray()[1].toObject().value("branches").toArray())
    if (b.toObject().value("name").toString() == "RCA")
    {
      const QJsonArray points = b.toObject().value("points").toArray();
      rca = JsonPoint(points[int(0.1 * (points.size() - 1))]);
    }
  clickOn(rca);
  const Vec3 rcaPoint = rca;
  QCOMPARE(table->rowCount(), 3);
  const Vec3 clicked{table->item(1, 1)->text().toDouble(), table->item(1, 2)->text().toDouble(), table->item(1, 3)->text().toDouble()};
  qInfo() << "clicked" << clicked[0] << clicked[1] << clicked[2] << Distance(clicked, rcaPoint) << "mm from the RCA centreline point";
  QVERIFY2(Distance(clicked, rcaPoint) < 4.0, "the click did not land on the RCA");
  const std::string obstructionsID = w.scene()->GetParameterNode()->GetNodeReferenceID("obstructionPoints");
  const Vec3 stored = w.scene()->GetMarkups(obstructionsID)->points[1];
  const AtRisk second = heart.Index().Query(stored);
  const AtRisk both = heart.Index().Union({answer, second});
  qInfo() << "second obstruction" << table->item(1, 5)->data(Qt::UserRole).toDouble() << "core" << second.volumeMm3 << "union"
          << table->item(2, 5)->data(Qt::UserRole).toDouble() << "core" << both.volumeMm3;
  QVERIFY(std::abs(table->item(1, 5)->data(Qt::UserRole).toDouble() - second.volumeMm3) <= 1e-9 * second.volumeMm3);
  QVERIFY(std::abs(table->item(2, 5)->data(Qt::UserRole).toDouble() - both.volumeMm3) <= 1e-9 * both.volumeMm3);
  QVERIFY(both.volumeMm3 > answer.volumeMm3 && both.volumeMm3 > second.volumeMm3);
  // ... moved by selecting its row and clicking its new place (the RCA at 20 %) ...
  table->selectRow(1);
  QTest::mouseClick(child<QPushButton>("MoveObstructionButton"), Qt::LeftButton);
  QVERIFY(!child<QPushButton>("PlaceObstructionButton")->isChecked());
  Vec3 rca20{};
  for (const QJsonValue& b : this->Truth.value("arteries").toArray()[1].toObject().value("branches").toArray())
    if (b.toObject().value("name").toString() == "RCA")
    {
      const QJsonArray points = b.toObject().value("points").toArray();
      rca20 = JsonPoint(points[int(0.2 * (points.size() - 1))]);
    }
  clickOn(rca20);
  QCOMPARE(table->rowCount(), 3);
  const Vec3 movedTo = w.scene()->GetMarkups(obstructionsID)->points[1];
  qInfo() << "moved to" << movedTo[0] << movedTo[1] << movedTo[2] << Distance(movedTo, rca20) << "mm from the RCA centreline point";
  QVERIFY(Distance(movedTo, rca20) < 4.0);
  QVERIFY(std::abs(table->item(1, 5)->data(Qt::UserRole).toDouble() - heart.Index().Query(movedTo).volumeMm3) <=
          1e-9 * heart.Index().Query(movedTo).volumeMm3);
  QTest::mouseClick(child<QPushButton>("MoveObstructionButton"), Qt::LeftButton); // done moving

  // ... and removed again.
  table->selectRow(1);
  QTest::mouseClick(child<QPushButton>("RemoveObstructionButton"), Qt::LeftButton);
  QCOMPARE(table->rowCount(), 2);
  QCOMPARE(table->item(1, 5)->data(Qt::UserRole).toDouble(), table->item(0, 5)->data(Qt::UserRole).toDouble());

  // Moving the point (editing its Y) follows at once.
  table->item(0, 2)->setText(QString::number(typed[1] + 1.0, 'f', 2));
  const Vec3 moved{table->item(0, 1)->text().toDouble(), table->item(0, 2)->text().toDouble(), table->item(0, 3)->text().toDouble()};
  QCOMPARE(table->item(0, 5)->data(Qt::UserRole).toDouble(), heart.Index().Query(moved).volumeMm3);

  // The live bull's-eye follows the obstruction: the share at risk it shows is the at-risk table's.
  // (Read through Qt properties: the view's class lives in the module plugin, which the test does not link.)
  auto* bullseye = child<QWidget>("BullseyeView");
  QVERIFY(bullseye->property("hasTable").toBool());
  QVERIFY(bullseye->property("withRisk").toBool());
  const double bullseyeRisk = bullseye->property("atRiskMm3").toDouble();
  QVERIFY(std::abs(bullseyeRisk - heart.Index().Query(moved).volumeMm3) <= 1e-6 * heart.Index().Query(moved).volumeMm3);
  auto* summary = child<QLabel>("ReportSummary");
  QVERIFY2(summary->text().contains("not swept"), qPrintable(summary->text()));
  QTest::mouseClick(child<QPushButton>("SweepButton"), Qt::LeftButton); // 25 settings on the GUI thread
  QVERIFY2(summary->text().contains("obstruction 1: ") && summary->text().contains("over the sweep"), qPrintable(summary->text()));
  QCOMPARE(table->item(0, 5)->data(Qt::UserRole).toDouble(), heart.Index().Query(moved).volumeMm3); // the answer is back
  snapshot(bullseye, "workbench-bullseye");

  // File > Export report: a folder with the view, the tables and the AHA report with the result it was
  // made from; `medialabc report` on that result writes the same table and the same page.
  const QString report = QDir(MEDIALABC_TEST_OUTPUT_DIR).filePath("workbench-report"); // kept as a test artefact
  QString reportError;
  QVERIFY2(w.exportReport(report, &reportError), qPrintable(reportError));
  QVERIFY(!QImage(report + "/view.png").isNull());
  QVERIFY(!QImage(report + "/bullseye.png").isNull());
  QVERIFY(!QImage(report + "/sensitivity.png").isNull());
  QVERIFY(QFileInfo(report + "/report.pdf").size() > 1000);
  QVERIFY(QFileInfo::exists(report + "/result/sensitivity.tsv"));
  QFile tsv(report + "/tables.tsv");
  QVERIFY(tsv.open(QIODevice::ReadOnly | QIODevice::Text));
  const QStringList lines = QString::fromUtf8(tsv.readAll()).split('\n');
  QCOMPARE(lines[0], QString("# MedialABC segments"));
  QVERIFY(lines[1].startsWith("SegmentId\t"));
  QCOMPARE(lines[2 + split], QString());
  QVERIFY(lines[3 + split].startsWith("# MedialABC at risk"));
  QVERIFY(lines[6 + split].startsWith("union\t"));
  {
    // A folder of the user's is refused and left as it was.
    QTemporaryDir mine;
    QFile notes(mine.filePath("notes.txt"));
    QVERIFY(notes.open(QIODevice::WriteOnly) && notes.write("keep") == 4);
    notes.close();
    QString mineError;
    QVERIFY(!w.exportReport(mine.path(), &mineError));
    QVERIFY2(mineError.contains("not a MedialABC output folder"), qPrintable(mineError));
    QCOMPARE(QDir(mine.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries), QStringList{"notes.txt"});
  }
  {
    QTemporaryDir cliDir;
    const Vec3 p = w.scene()->GetMarkups(obstructionsID)->points[0];
    const QString point = QString::asprintf("%.17g,%.17g,%.17g", p[0], p[1], p[2]);
    QProcess cli;
    cli.start(MEDIALABC_CLI, {"report", "--result", report + "/result", "--obstruction", point, "--out", cliDir.filePath("r")});
    QVERIFY(cli.waitForFinished(300000));
    QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    auto bytes = [](const QString& file) {
      QFile f(file);
      return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("(unreadable)");
    };
    QCOMPARE(bytes(report + "/aha17.tsv"), bytes(cliDir.filePath("r/aha17.tsv")));
    QVERIFY(bytes(report + "/aha17.tsv").contains("AtRisk"));
    if (QStandardPaths::findExecutable("pdftotext").isEmpty())
      qWarning("pdftotext (poppler-utils) is not installed: the two PDFs' text is not compared");
    else
    {
      auto text = [](const QString& pdf) {
        QProcess p;
        p.start("pdftotext", {"-layout", pdf, "-"});
        p.waitForFinished(60000);
        return p.readAllStandardOutput();
      };
      const QByteArray workbench = text(report + "/report.pdf");
      QVERIFY2(workbench.contains("over the sweep"), workbench.constData());
      QVERIFY2(workbench.contains(QDir::cleanPath(report + "/result").toUtf8()) ||
                 workbench.contains((report + "/result").toUtf8()),
               workbench.constData());
      QCOMPARE(workbench, text(cliDir.filePath("r/report.pdf")));
    }
  }

  // Save, clear by opening the saved scene again: the segment tree and the answer come back.
  QTemporaryDir tmp;
  const QString sceneDir = tmp.filePath("scene");
  QString error;
  QVERIFY2(w.saveScene(sceneDir, &error), qPrintable(error));
  QVERIFY(QFileInfo::exists(sceneDir + "/Scene.mrml"));
  QVERIFY2(w.openScene(sceneDir, &error), qPrintable(error));
  QCOMPARE(CountItems(tree), split);
  QCOMPARE(table->rowCount(), 2);
  QCOMPARE(table->item(0, 5)->text(), QString::number(heart.Index().Query(moved).volumeMm3 / 1000.0, 'f', 2));

  snapshot(table, "workbench-obstruction");

  // View: the LV layer's visibility and opacity go to the model drawn for it (here the myocardium at
  // risk), and the clipping plane to its mapper.
  vtkMRMLMedialABCParameterNode* node = w.scene()->GetParameterNode();
  const std::string myocardium = node->GetNthNodeReferenceID("atRiskModel", 0);
  QVERIFY(w.actorForNode(myocardium) && w.actorForNode(myocardium)->GetVisibility());
  child<QSlider>("LVLayerOpacity")->setValue(40);
  QCOMPARE(w.actorForNode(myocardium)->GetProperty()->GetOpacity(), 0.4);
  child<QCheckBox>("LVLayerVisible")->setChecked(false);
  QVERIFY(!w.actorForNode(myocardium)->GetVisibility());
  child<QCheckBox>("LVLayerVisible")->setChecked(true);
  child<QSlider>("LVLayerOpacity")->setValue(100);
  QVERIFY(w.actorForNode(myocardium)->GetVisibility());
  QCOMPARE(w.actorForNode(myocardium)->GetMapper()->GetNumberOfClippingPlanes(), 0);
  child<QCheckBox>("ClipLVCheck")->setChecked(true);
  QCOMPARE(w.actorForNode(myocardium)->GetMapper()->GetNumberOfClippingPlanes(), 1);
  snapshot(child<QCheckBox>("ClipLVCheck"), "workbench-clipped");

  // Opening a different scene drops the pipeline of the case before: neither an obstruction nor a
  // slider change writes its results into the opened scene, whose own results stay as loaded.
  auto segmentRows = [&] {
    const MRMLTable* t = w.scene()->GetTable(w.scene()->GetParameterNode()->GetNodeReferenceID("segmentTable"));
    return t && t->table ? int(t->table->GetNumberOfRows()) : -1;
  };
  QTest::mouseClick(child<QPushButton>("ApplyButton"), Qt::LeftButton);
  QVERIFY(w.waitForModules(900000));
  slider->setValue(600);
  QVERIFY(w.waitForModules(900000));
  const int other = CountItems(tree);
  const QString otherDir = tmp.filePath("other");
  QVERIFY2(w.saveScene(otherDir, &error), qPrintable(error));
  slider->setValue(900);
  QVERIFY(w.waitForModules(900000));
  qInfo() << "saved scene" << other << "segments, the pipeline then" << CountItems(tree);
  QVERIFY2(CountItems(tree) != other, "the slider positions chosen do not change the segment count");
  QVERIFY2(w.openScene(otherDir, &error), qPrintable(error));
  QCOMPARE(CountItems(tree), other);
  QCOMPARE(segmentRows(), other);
  const int obstructionRows = table->rowCount();
  QTest::mouseClick(child<QPushButton>("AddObstructionButton"), Qt::LeftButton);
  QCOMPARE(table->rowCount(), obstructionRows); // refused: no results to check it against
  QVERIFY(child<QLabel>("ObstructionMessage")->text().contains("run first"));
  QCOMPARE(CountItems(tree), other);
  QCOMPARE(segmentRows(), other);
  slider->setValue(700);
  QVERIFY(w.waitForModules(900000));
  QCOMPARE(CountItems(tree), other);
  QCOMPARE(segmentRows(), other);
}

int main(int argc, char** argv)
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  MedialABCWidgetTest test;
  return QTest::qExec(&test, argc, argv);
}
#include "MedialABCWidgetTest.moc"
