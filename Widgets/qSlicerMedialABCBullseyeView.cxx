// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCBullseyeView.h"

#include "Bullseye.h"
#include "ReportData.h"

#include <QHelpEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>

using namespace medialabc;

qSlicerMedialABCBullseyeView::qSlicerMedialABCBullseyeView(QWidget* parent)
  : QWidget(parent)
{
  this->setMouseTracking(true);
  this->clear("no results with an LV yet");
}

void qSlicerMedialABCBullseyeView::setTable(const AhaTable& table)
{
  this->Table = table;
  this->HasTable = table.rows.size() == 17;
  this->Why = this->HasTable ? QString() : QString("the AHA table has %1 rows, not 17").arg(table.rows.size());
  this->update();
}

void qSlicerMedialABCBullseyeView::clear(const QString& why)
{
  this->Table = AhaTable();
  this->HasTable = false;
  this->Why = why;
  this->update();
}

double qSlicerMedialABCBullseyeView::atRiskMm3() const
{
  double sum = 0;
  for (const AhaRow& r : this->Table.rows)
    sum += r.atRiskMm3;
  return sum;
}

double qSlicerMedialABCBullseyeView::fontPixels() const
{
  return std::clamp(this->width() / 30.0, 9.0, 14.0);
}

QRectF qSlicerMedialABCBullseyeView::bullseyeRect() const
{
  const double legend = (std::max<std::size_t>(1, this->Table.branches.size() + (this->Table.withRisk ? 1 : 0))) *
                        1.5 * this->fontPixels();
  const double side = std::max(0.0, std::min<double>(this->width(), this->height() - legend - 4));
  return QRectF((this->width() - side) / 2, 0, side, side);
}

QRectF qSlicerMedialABCBullseyeView::legendRect() const
{
  const QRectF b = this->bullseyeRect();
  return QRectF(4, b.bottom() + 4, this->width() - 8, this->height() - b.bottom() - 4);
}

int qSlicerMedialABCBullseyeView::segmentAt(const QPointF& point) const
{
  return this->HasTable ? BullseyeSegmentAt(this->bullseyeRect(), point) : 0;
}

void qSlicerMedialABCBullseyeView::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.fillRect(this->rect(), Qt::white);
  if (!this->HasTable)
  {
    p.setPen(Qt::darkGray);
    p.drawText(this->rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, "AHA 17 segments: " + this->Why);
    return;
  }
  DrawBullseye(p, this->bullseyeRect(), this->legendRect(), this->Table, this->fontPixels());
}

bool qSlicerMedialABCBullseyeView::event(QEvent* e)
{
  if (e->type() != QEvent::ToolTip)
    return QWidget::event(e);
  auto* help = static_cast<QHelpEvent*>(e);
  const int s = this->segmentAt(help->pos());
  if (s == 0)
  {
    QToolTip::hideText();
    e->ignore();
    return true;
  }
  const AhaRow& r = this->Table.rows[s - 1];
  QString text = QString("%1 %2: %3 mL (%4 % of the LV)")
                   .arg(s)
                   .arg(AhaSegmentName(s))
                   .arg(QString::fromStdString(Fixed(r.volumeMm3 / 1000, 2)))
                   .arg(QString::fromStdString(Fixed(100 * r.volumeMm3 / std::max(1e-12, this->Table.lvVolumeMm3), 1)));
  if (r.supplying >= 0)
    text += QString("\nsupplied mostly by %1 (%2 %)")
              .arg(QString::fromStdString(this->Table.branches[r.supplying].label))
              .arg(QString::fromStdString(Fixed(100 * r.branchMm3[r.supplying] / r.volumeMm3, 0)));
  if (this->Table.withRisk)
    text += QString("\nat risk %1 mL (%2 %)")
              .arg(QString::fromStdString(Fixed(r.atRiskMm3 / 1000, 2)))
              .arg(QString::fromStdString(Fixed(r.volumeMm3 > 0 ? 100 * r.atRiskMm3 / r.volumeMm3 : 0.0, 0)));
  QToolTip::showText(help->globalPos(), text, this);
  return true;
}
