// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCObstructionsWidget.h"
#include "ui_qSlicerMedialABCObstructionsWidget.h"

#include "qSlicerMedialABCModule.h"
#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkMRMLMedialABCScene.h"

#include <vtkAbstractArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <QHeaderView>
#include <QSignalBlocker>

using namespace medialabc;
using Node = vtkMRMLMedialABCParameterNode;

namespace {

double Value(vtkTable* table, const char* column, vtkIdType row)
{
  vtkAbstractArray* a = table->GetColumnByName(column);
  return a ? a->GetVariantValue(row).ToDouble() : 0.0;
}

} // namespace

qSlicerMedialABCObstructionsWidget::qSlicerMedialABCObstructionsWidget(QWidget* parent)
  : qSlicerMedialABCCollapsibleSection(parent)
  , UI(new Ui::qSlicerMedialABCObstructionsWidget)
{
  this->UI->setupUi(this);
  this->UI->ObstructionTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  connect(this->UI->PlaceObstructionButton, &QPushButton::toggled, this, &qSlicerMedialABCObstructionsWidget::placeToggled);
  connect(this->UI->MoveObstructionButton, &QPushButton::toggled, this, &qSlicerMedialABCObstructionsWidget::moveToggled);
  connect(this->UI->AddObstructionButton, &QPushButton::clicked, this, &qSlicerMedialABCObstructionsWidget::addClicked);
  connect(this->UI->RemoveObstructionButton, &QPushButton::clicked, this, &qSlicerMedialABCObstructionsWidget::removeClicked);
  connect(this->UI->ObstructionTable, &QTableWidget::cellChanged, this, &qSlicerMedialABCObstructionsWidget::cellEdited);
}

qSlicerMedialABCObstructionsWidget::~qSlicerMedialABCObstructionsWidget() = default;

void qSlicerMedialABCObstructionsWidget::setHost(qMedialABCHost* host)
{
  this->Host = host;
}

Vec3 qSlicerMedialABCObstructionsWidget::typedPoint() const
{
  return {this->UI->ObstructionX->value(), this->UI->ObstructionY->value(), this->UI->ObstructionZ->value()};
}

int qSlicerMedialABCObstructionsWidget::currentRow() const
{
  return this->UI->ObstructionTable->currentRow();
}

void qSlicerMedialABCObstructionsWidget::selectRow(int row)
{
  this->UI->ObstructionTable->selectRow(row);
}

bool qSlicerMedialABCObstructionsWidget::cellValue(int row, int column, double* value) const
{
  bool ok = false;
  *value = this->UI->ObstructionTable->item(row, column)->text().toDouble(&ok);
  return ok;
}

void qSlicerMedialABCObstructionsWidget::setMessage(const QString& text)
{
  this->UI->ObstructionMessage->setText(text);
}

void qSlicerMedialABCObstructionsWidget::clearMessage()
{
  this->UI->ObstructionMessage->clear();
}

void qSlicerMedialABCObstructionsWidget::setPlaceChecked(bool checked)
{
  const QSignalBlocker block(this->UI->PlaceObstructionButton);
  this->UI->PlaceObstructionButton->setChecked(checked);
}

void qSlicerMedialABCObstructionsWidget::setMoveChecked(bool checked)
{
  const QSignalBlocker block(this->UI->MoveObstructionButton);
  this->UI->MoveObstructionButton->setChecked(checked);
}

void qSlicerMedialABCObstructionsWidget::updateGUIFromMRML()
{
  QTableWidget* table = this->UI->ObstructionTable;
  const QSignalBlocker block(table);
  table->setRowCount(0);
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  Node* node = scene->GetParameterNode();
  const std::string id = node->GetNodeReferenceID(Node::ObstructionPointsRole());
  const MRMLMarkups* markups = id.empty() ? nullptr : scene->GetMarkups(id);
  const MRMLTable* atRisk = scene->GetTable(node->GetNodeReferenceID(Node::AtRiskTableRole()));
  const std::vector<Vec3> points = markups ? PointsFromMarkups(*markups) : std::vector<Vec3>{};
  vtkTable* t = atRisk && atRisk->table ? atRisk->table.Get() : nullptr;
  const bool answered = t && t->GetNumberOfRows() == vtkIdType(points.size() + 1);
  const int rows = int(points.size()) + (answered ? 1 : 0);
  table->setRowCount(rows);
  auto cell = [&](int r, int c, const QString& text, bool editable) {
    auto* item = new QTableWidgetItem(text);
    if (!editable)
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    if (c >= 1)
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table->setItem(r, c, item);
    return item;
  };
  for (int r = 0; r < rows; ++r)
  {
    const bool isUnion = r == int(points.size());
    cell(r, 0, isUnion ? "union" : QString::fromStdString(markups->labels.size() > std::size_t(r) ? markups->labels[r] : "") , false);
    for (int k = 0; k < 3; ++k)
      cell(r, k + 1, isUnion ? QString() : QString::number(points[r][k], 'f', 2), !isUnion);
    if (answered)
    {
      const double volume = Value(t, "AtRiskVolume_mm3", r);
      cell(r, 4, isUnion ? QString() : QString::number(int(Value(t, "SegmentId", r))), false);
      QTableWidgetItem* v = cell(r, 5, QString::number(volume / 1000.0, 'f', 2), false);
      v->setData(Qt::UserRole, volume);
      cell(r, 6, QString::number(100.0 * Value(t, "AtRiskFraction", r), 'f', 1), false);
      const bool lesion = Value(t, "BifurcationLesion", r) > 0.5;
      cell(r, 7, lesion ? "lesion" : QString(), false)
        ->setToolTip("a branch point within max(2 mm, the vessel's radius) along the axis");
      cell(r, 8,
           lesion ? QString("%1 / %2")
                      .arg(Value(t, "AtRiskWithSideBranch_mm3", r) / 1000.0, 0, 'f', 2)
                      .arg(Value(t, "AtRiskWithoutSideBranch_mm3", r) / 1000.0, 0, 'f', 2)
                  : QString(),
           false);
      if (isUnion)
        for (int c = 0; c < 9; ++c)
        {
          QFont f = table->item(r, c)->font();
          f.setBold(true);
          table->item(r, c)->setFont(f);
        }
    }
  }
  this->UI->RemoveObstructionButton->setEnabled(!points.empty());
  this->UI->MoveObstructionButton->setEnabled(!points.empty());
}
