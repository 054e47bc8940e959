// SPDX-License-Identifier: AGPL-3.0-or-later
// `MedialABCWorkbench --demo --screenshot FILE.png`: the PNG exists, has the window's size, and shows
// the result: the 3D view is not uniform and holds the LV territory colours of the first segments.
#include <QColor>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

class MedialABCScreenshotTest : public QObject
{
  Q_OBJECT
private slots:
  void demoScreenshot();
  void demoWithoutModules();
};

void MedialABCScreenshotTest::demoScreenshot()
{
  const QString out = QDir(MEDIALABC_TEST_OUTPUT_DIR).filePath("workbench-demo.png");
  QFile::remove(out);
  QProcess app;
  app.setProcessChannelMode(QProcess::ForwardedChannels);
  app.start(MEDIALABC_WORKBENCH, {"--demo", "--demo-dir", QDir(MEDIALABC_TEST_OUTPUT_DIR).filePath("sample-phantom-seed1"),
                                  "--screenshot", out, "--size", "1500x950"});
  QVERIFY(app.waitForFinished(900000));
  QCOMPARE(app.exitStatus(), QProcess::NormalExit);
  QCOMPARE(app.exitCode(), 0);
  QVERIFY2(QFileInfo::exists(out), qPrintable(out));

  const QImage image(out);
  QVERIFY(!image.isNull());
  QCOMPARE(image.size(), QSize(1500, 950));

  // The 3D view is the window's right part (the module dock is on the left).
  QMap<QRgb, int> colours;
  int hueCount[3] = {0, 0, 0}; // saturated red, green, blue: segments 0, 1, 2 of the palette
  int dark = 0;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = image.width() / 2; x < image.width(); x += 2)
    {
      const QColor c = QColor::fromRgb(image.pixel(x, y));
      colours[c.rgb() & 0xf0f0f0]++;
      dark += c.value() < 8;
      if (c.hsvSaturation() < 150 || c.value() < 60)
        continue;
      const int h = c.hsvHue();
      if (h <= 8 || h >= 352)
        ++hueCount[0];
      else if (h >= 110 && h <= 130)
        ++hueCount[1];
      else if (h >= 230 && h <= 250)
        ++hueCount[2];
    }
  qInfo() << "distinct colours" << colours.size() << "red/green/blue pixels" << hueCount[0] << hueCount[1] << hueCount[2]
          << "black" << dark;
  QVERIFY2(colours.size() > 100, "the view looks uniform");
  QVERIFY2(dark < (image.width() / 4) * (image.height() / 2) / 10, "the view is mostly black: the 3D content was not captured");
  for (int k = 0; k < 3; ++k)
    QVERIFY2(hueCount[k] > 100, qPrintable(QString("territory colour %1 of the palette is missing from the view").arg(k)));
}

void MedialABCScreenshotTest::demoWithoutModules()
{
  // --modules overrides where the modules are looked for; with none, --demo says so and fails.
  QTemporaryDir empty;
  QProcess app;
  app.start(MEDIALABC_WORKBENCH, {"--modules", empty.path(), "--demo", "--demo-dir",
                                  QDir(MEDIALABC_TEST_OUTPUT_DIR).filePath("sample-phantom-seed1"), "--screenshot",
                                  empty.filePath("never.png")});
  QVERIFY(app.waitForFinished(900000));
  QCOMPARE(app.exitCode(), 1);
  const QString err = QString::fromLocal8Bit(app.readAllStandardError());
  QVERIFY2(err.contains("no module is loaded"), qPrintable(err));
  QVERIFY(!QFileInfo::exists(empty.filePath("never.png")));
}

QTEST_GUILESS_MAIN(MedialABCScreenshotTest)
#include "MedialABCScreenshotTest.moc"
