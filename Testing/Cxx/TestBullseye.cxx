// SPDX-License-Identifier: AGPL-3.0-or-later
// Report/Bullseye: the segment under a point of the bull's-eye is the segment drawn there (the standard's
// layout seen from the apex: 1 anterior at the top, the septum left, 17 in the middle), checked against
// the pixels DrawBullseye paints when every segment has a colour of its own.
#include "Bullseye.h"

#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QImage>
#include <QPainter>

#include <cmath>
#include <cstdlib>
#include <utility>

using namespace medialabc;

namespace {

QGuiApplication& App()
{
  static int argc = 1;
  static char name[] = "TestBullseye";
  static char* argv[] = {name, nullptr};
  setenv("QT_QPA_PLATFORM", "offscreen", 0);
  static QGuiApplication app(argc, argv);
  return app;
}

TEST(Bullseye, SegmentAtFollowsTheStandardsLayout)
{
  const QRectF square(0, 0, 400, 400);
  const QPointF c = square.center();
  const double R = 200 * 0.86;
  auto at = [&](double degrees, double fraction) { // counter-clockwise from 3 o'clock, fraction of R
    const double a = degrees * 3.14159265358979323846 / 180;
    return BullseyeSegmentAt(square, QPointF(c.x() + fraction * R * std::cos(a), c.y() - fraction * R * std::sin(a)));
  };
  EXPECT_EQ(at(0, 0.0), 17);
  EXPECT_EQ(at(90, 0.9), 1);   // basal anterior at the top
  EXPECT_EQ(at(150, 0.9), 2);  // basal anteroseptal, upper left
  EXPECT_EQ(at(210, 0.9), 3);  // basal inferoseptal
  EXPECT_EQ(at(270, 0.9), 4);  // basal inferior at the bottom
  EXPECT_EQ(at(330, 0.9), 5);  // basal inferolateral
  EXPECT_EQ(at(30, 0.9), 6);   // basal anterolateral
  EXPECT_EQ(at(90, 0.6), 7);
  EXPECT_EQ(at(30, 0.6), 12);
  EXPECT_EQ(at(90, 0.4), 13);  // apical anterior
  EXPECT_EQ(at(180, 0.4), 14); // apical septal
  EXPECT_EQ(at(270, 0.4), 15);
  EXPECT_EQ(at(0, 0.4), 16);   // apical lateral
  EXPECT_EQ(at(45, 1.01), 0);  // outside
  EXPECT_EQ(BullseyeSegmentAt(QRectF(), c), 0);
}

TEST(Bullseye, SegmentAtIsTheSegmentDrawnThere)
{
  App();
  // Ten branch colours: segments s and s + 10 share one, so each is told by its colour and its ring.
  AhaTable t;
  for (int s = 1; s <= 17; ++s)
  {
    AhaRow r;
    r.segment = s;
    r.volumeMm3 = 1000;
    r.branchMm3.assign(10, 0.0);
    r.supplying = (s - 1) % 10;
    r.branchMm3[r.supplying] = 1000;
    t.rows.push_back(r);
  }
  t.branches.resize(10);
  t.lvVolumeMm3 = 17000;
  QImage image(420, 420, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  const QRectF square(10, 10, 400, 400);
  DrawBullseye(p, square, QRectF(), t, 1); // 1 px text: the numbers hide almost nothing
  p.end();
  int checked = 0, agree = 0;
  for (int y = 0; y < 420; y += 3)
    for (int x = 0; x < 420; x += 3)
    {
      const int s = BullseyeSegmentAt(square, QPointF(x + 0.5, y + 0.5));
      const QColor drawn = image.pixelColor(x, y);
      bool inside = s != 0; // away from the white borders between segments
      for (const auto& [dx, dy] : {std::pair{-3, 0}, {3, 0}, {0, -3}, {0, 3}})
        inside = inside && BullseyeSegmentAt(square, QPointF(x + dx + 0.5, y + dy + 0.5)) == s;
      if (!inside)
        continue;
      ++checked;
      agree += drawn == BranchColor((s - 1) % 10);
    }
  ASSERT_GT(checked, 8000);
  EXPECT_GT(double(agree) / checked, 0.995) << agree << " of " << checked; // the rest: the tiny numbers
}

} // namespace
