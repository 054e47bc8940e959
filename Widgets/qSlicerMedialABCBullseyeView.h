// SPDX-License-Identifier: AGPL-3.0-or-later
// The panel's live AHA 17-segment bull's-eye: the report's own drawing (Report/Bullseye), redrawn
// whenever the results or the obstruction points change; a segment's tooltip gives its name, volume,
// supplying branch and share at risk.
#pragma once

#include "AhaReport.h"

#include <QWidget>

class qSlicerMedialABCBullseyeView : public QWidget
{
  Q_OBJECT
  // For scripted tests, which see the view through QObject (the class is the module plugin's).
  Q_PROPERTY(bool hasTable READ hasTable)
  Q_PROPERTY(bool withRisk READ withRisk)
  Q_PROPERTY(double atRiskMm3 READ atRiskMm3)
public:
  explicit qSlicerMedialABCBullseyeView(QWidget* parent = nullptr);
  QSize sizeHint() const override { return {360, 470}; }
  QSize minimumSizeHint() const override { return {220, 300}; }

  void setTable(const medialabc::AhaTable& table);
  /// No table: the view says why.
  void clear(const QString& why);
  bool hasTable() const { return this->HasTable; }
  const medialabc::AhaTable& table() const { return this->Table; }
  bool withRisk() const { return this->HasTable && this->Table.withRisk; }
  /// The segments' at-risk volumes summed (the union's), mm^3.
  double atRiskMm3() const;
  /// The segment (1-17) drawn under a point of the widget, 0 if none.
  int segmentAt(const QPointF& point) const;

protected:
  void paintEvent(QPaintEvent*) override;
  bool event(QEvent* e) override;

private:
  QRectF bullseyeRect() const;
  QRectF legendRect() const;
  double fontPixels() const;

  medialabc::AhaTable Table;
  bool HasTable = false;
  QString Why;
};
