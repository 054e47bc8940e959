// SPDX-License-Identifier: AGPL-3.0-or-later
// File > Open segmentation in the workbench with the MedialABC plugin: a small .seg.nrrd written here
// (two tubes, a thick cup-shaped shell and an aortic cylinder the tubes end in, with Slicer's segment
// names) is opened, the dialog lists its labels with their voxel counts and volumes and preselects them
// by name, the choice is confirmed through the dialog's own controls, and the meshes appear as input
// models, the very meshes the logic makes of those labels; roots typed in, Apply, results; then with the
// aorta, roots at the ostia and Apply at once. Bad files and a label the logic refuses leave the scene
// as it was.
#include "HeartPipeline.h"
#include "qMedialABCMainWindow.h"
#include "vtkMRMLMedialABCParameterNode.h"
#include "vtkMRMLMedialABCScene.h"
#include "vtkSlicerMedialABCLogic.h"

#include <vtkPolyData.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>

using namespace medialabc;

namespace {

// The grid (LPS mm): voxel (i, j, k) at kOrigin + (i, j, k) * kSpacing.
constexpr int kDims[3] = {104, 64, 84};
constexpr double kSpacing[3] = {0.5, 0.5, 0.6};
constexpr double kOrigin[3] = {-26.0, -16.0, -16.0};
constexpr double kTubeX = 16.0, kTubeRadius = 2.0, kTubeBottom = -10.0, kTubeTop = 15.0;

/// 1, 2: tubes along z at x = +-16 (the arteries); 3: a cup, the shell of radii 8 and 13 below z = 4, open
/// at its base as a myocardium is (a closed shell would have a second surface inside); 4: a cylinder
/// along x at z = 18, radius 4, that both tubes end in (the aorta). `border` puts label 3 on the border.
std::vector<std::uint8_t> Labels(bool border)
{
  std::vector<std::uint8_t> labels(std::size_t(kDims[0]) * kDims[1] * kDims[2], 0);
  for (int k = 0; k < kDims[2]; ++k)
    for (int j = 0; j < kDims[1]; ++j)
      for (int i = 0; i < kDims[0]; ++i)
      {
        const double x = kOrigin[0] + i * kSpacing[0], y = kOrigin[1] + j * kSpacing[1], z = kOrigin[2] + k * kSpacing[2];
        const double r = std::sqrt(x * x + y * y + z * z);
        std::uint8_t& v = labels[(std::size_t(k) * kDims[1] + j) * kDims[0] + i];
        if (r >= 8 && r <= 13 && z <= 4)
          v = 3;
        if (std::abs(x) <= 22 && y * y + (z - 18) * (z - 18) <= 16)
          v = 4;
        for (int t = 0; t < 2; ++t)
        {
          const double dx = x - (t == 0 ? kTubeX : -kTubeX);
          if (dx * dx + y * y <= kTubeRadius * kTubeRadius && z >= kTubeBottom && z <= kTubeTop)
            v = std::uint8_t(t + 1);
        }
        if (border && i == 0 && std::abs(y) < 2 && std::abs(z) < 2)
          v = 3;
      }
  return labels;
}

/// A NRRD file as 3D Slicer writes one, header by hand; `segments` adds .seg.nrrd segment keys.
void WriteNrrd(const QString& path, const std::vector<std::uint8_t>& labels, const QStringList& segments)
{
  std::ofstream f(path.toStdString(), std::ios::binary);
  f << "NRRD0004\ntype: uint8\ndimension: 3\nspace: left-posterior-superior\n"
    << "sizes: " << kDims[0] << " " << kDims[1] << " " << kDims[2] << "\n"
    << "space directions: (" << kSpacing[0] << ",0,0) (0," << kSpacing[1] << ",0) (0,0," << kSpacing[2] << ")\n"
    << "kinds: domain domain domain\nendian: little\nencoding: raw\n"
    << "space origin: (" << kOrigin[0] << "," << kOrigin[1] << "," << kOrigin[2] << ")\n";
  for (int s = 0; s < segments.size(); ++s)
    f << "Segment" << s << "_Name:=" << segments[s].toStdString() << "\nSegment" << s << "_LabelValue:=" << s + 1
      << "\nSegment" << s << "_Layer:=0\n";
  f << "\n";
  f.write(reinterpret_cast<const char*>(labels.data()), std::streamsize(labels.size()));
}

int CountItems(QTreeWidget* tree)
{
  int n = 0;
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    ++n;
  return n;
}

} // namespace

class MedialABCSegmentationTest : public QObject
{
  Q_OBJECT
private slots:
  void initTestCase();
  void badFiles();
  void openRunAndShow();
  void aortaGivesTheRoots();
  void refusedLabelLoadsNothing();

private:
  /// Opens `path` through the window as File > Open segmentation does; `answer` gets the dialog (its
  /// controls found by object name, as a user finds them by sight) and closes it.
  bool open(const QString& path, QString* error, const std::function<void(QDialog*)>& answer)
  {
    bool answered = false;
    QTimer poll;
    connect(&poll, &QTimer::timeout, this, [&] {
      auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
      if (!dialog || dialog->objectName() != "SegmentationDialog")
        return;
      poll.stop();
      answered = true;
      answer(dialog);
      if (dialog->isVisible())
        dialog->reject(); // a check in `answer` failed: do not hang in exec()
    });
    poll.start(50);
    const bool ok = this->Window->openSegmentation(path, error);
    poll.stop();
    if (!answered && error->isEmpty())
      *error = "the dialog never appeared";
    return ok;
  }
  static void choose(QDialog* dialog, int row, const char* role)
  {
    auto* combo = dialog->findChild<QComboBox*>(QString("Role%1").arg(row));
    QVERIFY(combo);
    QVERIFY(combo->findText(role) >= 0);
    combo->setCurrentIndex(combo->findText(role));
  }
  template <class T>
  T* child(const char* name)
  {
    T* w = this->Window->findChild<T*>(name);
    if (!w)
      qFatal("no widget %s", name);
    return w;
  }
  std::unique_ptr<QTemporaryDir> Dir;
  QString Case, Border, Notes;
  std::unique_ptr<qMedialABCMainWindow> Window;
};

void MedialABCSegmentationTest::initTestCase()
{
  this->Dir = std::make_unique<QTemporaryDir>();
  this->Case = this->Dir->filePath("case.seg.nrrd");
  this->Border = this->Dir->filePath("border.nrrd");
  this->Notes = this->Dir->filePath("notes.nrrd");
  WriteNrrd(this->Case, Labels(false), {"LCA", "RCA", "Myocardium", "Aorta"});
  WriteNrrd(this->Border, Labels(true), {});
  std::ofstream(this->Notes.toStdString()) << "my notes, not an image\n";

  this->Window = std::make_unique<qMedialABCMainWindow>();
  this->Window->resize(1500, 950);
  QCOMPARE(this->Window->loadModules(MEDIALABC_MODULES_DIR), 1);
  this->Window->show();
  QVERIFY(QTest::qWaitForWindowExposed(this->Window.get()));
  QVERIFY(this->Window->findChild<QAction*>("OpenSegmentationAction"));
}

void MedialABCSegmentationTest::badFiles()
{
  // One line, the reader's, and nothing in the scene; no dialog for a file that cannot be read.
  for (const auto& [path, message] : {std::pair{this->Notes, QString("not a NRRD file")},
                                      std::pair{this->Dir->filePath("missing.nii.gz"), QString("no such file")}})
  {
    QString error;
    QVERIFY(!this->open(path, &error, [](QDialog* d) { d->reject(); }));
    qInfo() << "error:" << error;
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY(!error.contains('\n'));
    QVERIFY(this->Window->scene()->GetModels().empty());
  }
  // Cancel: false with no error, nothing added.
  QString error = "unset";
  QVERIFY(!this->open(this->Case, &error, [](QDialog* d) { d->reject(); }));
  QVERIFY2(error.isEmpty(), qPrintable(error));
  QVERIFY(this->Window->scene()->GetModels().empty());
}

void MedialABCSegmentationTest::openRunAndShow()
{
  qMedialABCMainWindow& w = *this->Window;
  const std::vector<std::uint8_t> labels = Labels(false);
  std::map<int, long long> voxels;
  for (std::uint8_t v : labels)
    if (v)
      ++voxels[v];
  const double voxelMl = kSpacing[0] * kSpacing[1] * kSpacing[2] / 1000.0;

  QString error;
  const bool ok = this->open(this->Case, &error, [&](QDialog* dialog) {
    auto* table = dialog->findChild<QTableWidget*>("SegmentationTable");
    QVERIFY(table);
    QCOMPARE(table->rowCount(), 4);
    const char* names[4] = {"LCA", "RCA", "Myocardium", "Aorta"};
    for (int row = 0; row < 4; ++row)
    {
      QCOMPARE(table->item(row, 0)->text(), QString::number(row + 1));
      QCOMPARE(table->item(row, 1)->text(), QString(names[row]));
      QCOMPARE(table->item(row, 2)->text().toLongLong(), voxels[row + 1]);
      QVERIFY(std::abs(table->item(row, 3)->text().toDouble() - voxels[row + 1] * voxelMl) < 0.06);
    }
    // Preselected from the names: two arteries, the LV and the aorta. This first time without the aorta:
    // the roots are picked as for meshes.
    auto role = [dialog](int row) { return dialog->findChild<QComboBox*>(QString("Role%1").arg(row))->currentText(); };
    QCOMPARE(role(0), QString("artery"));
    QCOMPARE(role(1), QString("artery"));
    QCOMPARE(role(2), QString("LV"));
    QCOMPARE(role(3), QString("aorta"));
    choose(dialog, 3, "ignored");
    // The LV is one label: choosing it for another row takes it from the first.
    choose(dialog, 3, "LV");
    QCOMPARE(role(2), QString("ignored"));
    QCOMPARE(role(3), QString("LV"));
    choose(dialog, 2, "LV");
    choose(dialog, 3, "ignored");
    choose(dialog, 0, "ignored");
    auto* okButton = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    choose(dialog, 1, "ignored");
    QVERIFY(!okButton->isEnabled()); // no artery
    choose(dialog, 0, "artery");
    choose(dialog, 1, "artery");
    QVERIFY(okButton->isEnabled());
    qInfo() << "summary:" << dialog->findChild<QLabel*>("SegmentationSummary")->text();
    QVERIFY(dialog->grab().save(QDir(MEDIALABC_TEST_OUTPUT_DIR).filePath("workbench-segmentation-dialog.png")));
    QTest::mouseClick(okButton, Qt::LeftButton);
  });
  QVERIFY2(ok, qPrintable(error));

  // The inputs: the logic's meshes of those labels, as models named after the file's stem and the label.
  vtkMRMLMedialABCScene* scene = w.scene();
  QCOMPARE(int(scene->GetModels().size()), 3);
  vtkNew<vtkSlicerMedialABCLogic> reference;
  const std::string path = this->Case.toStdString();
  const char* used[3] = {"LCA", "RCA", "Myocardium"};
  for (int m = 0; m < 3; ++m)
  {
    const MRMLModel& model = scene->GetModels()[std::size_t(m)];
    QCOMPARE(QString::fromStdString(model.name), QString("case.seg#") + used[m]);
    const SurfaceMesh& made = m < 2 ? (reference->AddArteryFromLabelmap(path.c_str(), used[m]) >= 0
                                         ? reference->GetPipeline().Artery(m).Input()
                                         : SurfaceMesh{})
                                    : (reference->SetLVSurfaceFromLabelmap(path.c_str(), used[m])
                                         ? reference->GetPipeline().LVInput()
                                         : SurfaceMesh{});
    QVERIFY2(!made.points.empty(), reference->GetLastErrorMessage());
    QCOMPARE(model.polyData->GetNumberOfPoints(), vtkIdType(made.points.size()));
    QCOMPARE(model.polyData->GetNumberOfCells(), vtkIdType(made.triangles.size()));
    double p[3];
    model.polyData->GetPoint(vtkIdType(made.points.size() / 2), p);
    for (int c = 0; c < 3; ++c)
      QCOMPARE(p[c], made.points[made.points.size() / 2][c]);
  }
  // In LPS: the first tube lies at x = +16 (a flip of x or y would put it at -16).
  double bounds[6];
  scene->GetModels()[0].polyData->GetBounds(bounds);
  QVERIFY2(std::abs((bounds[0] + bounds[1]) / 2 - kTubeX) < 0.3 && std::abs((bounds[2] + bounds[3]) / 2) < 0.3,
           "the LCA tube is not where the labelmap puts it");

  auto* arteries = child<QListWidget>("ArteryList");
  QCOMPARE(arteries->count(), 2); // the model chosen as the LV is not offered as an artery
  for (int a = 0; a < 2; ++a)
  {
    QCOMPARE(arteries->item(a)->text(), QString("case.seg#") + used[a]);
    QCOMPARE(arteries->item(a)->checkState(), Qt::Checked);
  }
  QCOMPARE(child<QComboBox>("LVCombo")->currentText(), QString("case.seg#Myocardium"));

  // Roots typed in as for meshes: the top of each tube, inside the aorta's wall.
  auto* rootArtery = child<QComboBox>("RootArteryCombo");
  QCOMPARE(rootArtery->count(), 2);
  const Vec3 roots[2] = {{kTubeX, 0, kTubeTop - 1}, {-kTubeX, 0, kTubeTop - 1}};
  const char* spins[3] = {"RootX", "RootY", "RootZ"};
  for (int a = 0; a < 2; ++a)
  {
    rootArtery->setCurrentIndex(a);
    for (int k = 0; k < 3; ++k)
      child<QDoubleSpinBox>(spins[k])->setValue(roots[a][k]);
  }
  QTest::mouseClick(child<QPushButton>("ApplyButton"), Qt::LeftButton);
  QVERIFY(w.waitForModules(900000));
  QVERIFY2(w.moduleErrors().isEmpty(), qPrintable(w.moduleErrors()));

  // The same answer as the logic's own run on the labels.
  for (int a = 0; a < 2; ++a)
    QVERIFY(reference->AddRootPoint(a, roots[a][0], roots[a][1], roots[a][2]));
  QVERIFY2(reference->Update(), reference->GetLastErrorMessage());
  auto* tree = child<QTreeWidget>("SegmentTree");
  qInfo() << "segments" << CountItems(tree) << "logic" << reference->GetNumberOfSegments() << "LV"
          << reference->GetLVVolume() / 1000.0 << "mL, voxels" << voxels[3] * voxelMl << "mL";
  QVERIFY(reference->GetNumberOfSegments() >= 2);
  QCOMPARE(CountItems(tree), reference->GetNumberOfSegments());
  QVERIFY(std::abs(reference->GetLVVolume() / 1000.0 - voxels[3] * voxelMl) < 0.03 * voxels[3] * voxelMl);
  const std::string centerline = scene->GetParameterNode()->GetNodeReferenceID("centerlineModel");
  QVERIFY(!centerline.empty() && scene->GetModel(centerline) && scene->GetModel(centerline)->polyData->GetNumberOfCells() > 0);
  QVERIFY(!scene->GetParameterNode()->GetNodeReferenceID("lvTerritoriesModel").empty());
}

void MedialABCSegmentationTest::aortaGivesTheRoots()
{
  // The same file with the aorta as preselected: the roots are the ostia, shown in the roots lists.
  qMedialABCMainWindow& w = *this->Window;
  vtkMRMLMedialABCScene* scene = w.scene();
  QString error;
  QVERIFY2(this->open(this->Case, &error, [](QDialog* dialog) {
    QCOMPARE(dialog->findChild<QComboBox*>("Role3")->currentText(), QString("aorta"));
    const QString summary = dialog->findChild<QLabel*>("SegmentationSummary")->text();
    QVERIFY2(summary.contains("aorta"), qPrintable(summary));
    dialog->accept();
  }), qPrintable(error));
  vtkMRMLMedialABCParameterNode* node = scene->GetParameterNode();
  QCOMPARE(node->GetNumberOfNodeReferences("arteryRoots"), 2);
  vtkNew<vtkSlicerMedialABCLogic> reference;
  const std::string path = this->Case.toStdString();
  QVERIFY(reference->AddArteryFromLabelmap(path.c_str(), "LCA") == 0);
  QVERIFY(reference->AddArteryFromLabelmap(path.c_str(), "RCA") == 1);
  QVERIFY(reference->SetLVSurfaceFromLabelmap(path.c_str(), "Myocardium"));
  QVERIFY(reference->SetAortaFromLabelmap(path.c_str(), "Aorta"));
  for (int a = 0; a < 2; ++a)
  {
    const MRMLMarkups* roots = scene->GetMarkups(node->GetNthNodeReferenceID("arteryRoots", a));
    QVERIFY(roots && roots->points.size() == 1);
    Vec3 ostium;
    QVERIFY(reference->GetAutomaticRoot(a, ostium.data()));
    qInfo() << "artery" << a << "root" << roots->points[0][0] << roots->points[0][1] << roots->points[0][2];
    QCOMPARE(roots->points[0], ostium);
    QVERIFY(std::abs(ostium[0] - (a == 0 ? kTubeX : -kTubeX)) < 0.5 && ostium[2] > 13 && ostium[2] < kTubeTop + 0.5);
  }
  const QString message = child<QLabel>("ProgressLabel")->text();
  QVERIFY2(message.contains("touch the aorta"), qPrintable(message));

  // Apply at once: the logic's run from its automatic roots.
  QTest::mouseClick(child<QPushButton>("ApplyButton"), Qt::LeftButton);
  QVERIFY(w.waitForModules(900000));
  QVERIFY2(w.moduleErrors().isEmpty(), qPrintable(w.moduleErrors()));
  QVERIFY2(reference->Update(), reference->GetLastErrorMessage());
  auto* tree = child<QTreeWidget>("SegmentTree");
  QCOMPARE(CountItems(tree), reference->GetNumberOfSegments());
  QTest::qWait(50);
  QVERIFY(w.grabWindow().save(QDir(MEDIALABC_TEST_OUTPUT_DIR).filePath("workbench-segmentation.png")));
}

void MedialABCSegmentationTest::refusedLabelLoadsNothing()
{
  // Label 1 can be made, label 3 touches the image border: the logic refuses it, and the tube made
  // before it is not added either.
  const std::size_t before = this->Window->scene()->GetModels().size();
  QString error;
  QVERIFY(!this->open(this->Border, &error, [](QDialog* dialog) {
    choose(dialog, 0, "artery");
    choose(dialog, 2, "LV");
    dialog->accept();
  }));
  qInfo() << "error:" << error;
  QVERIFY2(error.startsWith(this->Border + ": label 3 touches the image border"), qPrintable(error));
  QVERIFY(!error.contains('\n'));
  QCOMPARE(this->Window->scene()->GetModels().size(), before);
}

QTEST_MAIN(MedialABCSegmentationTest)
#include "MedialABCSegmentationTest.moc"
