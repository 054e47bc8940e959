// SPDX-License-Identifier: AGPL-3.0-or-later
// The panel's Obstructions section: obstruction points typed or clicked on an artery, and the table of
// the myocardium at risk behind each (segment, volume, bifurcation lesion), their union last.
#pragma once

#include "qSlicerMedialABCCollapsibleSection.h"

#include "Types.h"

#include <memory>

class qMedialABCHost;
namespace Ui {
class qSlicerMedialABCObstructionsWidget;
}

class qSlicerMedialABCObstructionsWidget : public qSlicerMedialABCCollapsibleSection
{
  Q_OBJECT
public:
  explicit qSlicerMedialABCObstructionsWidget(QWidget* parent = nullptr);
  ~qSlicerMedialABCObstructionsWidget() override;
  void setHost(qMedialABCHost* host);

  /// Refills the table from the parameter node's obstruction points and, when it answers them, its
  /// at-risk table.
  void updateGUIFromMRML();
  /// The point typed in the X, Y, Z boxes.
  medialabc::Vec3 typedPoint() const;
  /// The selected table row, -1 when none.
  int currentRow() const;
  void selectRow(int row);
  /// The number in a cell; false when it is not one.
  bool cellValue(int row, int column, double* value) const;
  void setMessage(const QString& text);
  /// No message, and no line kept for it (an empty text would keep one).
  void clearMessage();
  void setPlaceChecked(bool checked);
  void setMoveChecked(bool checked);

signals:
  void placeToggled(bool on);
  void moveToggled(bool on);
  void addClicked();
  void removeClicked();
  /// The user edited a cell.
  void cellEdited(int row, int column);

private:
  std::unique_ptr<Ui::qSlicerMedialABCObstructionsWidget> UI;
  qMedialABCHost* Host = nullptr;
};
