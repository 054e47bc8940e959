// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCInputsWidget.h"
#include "ui_qSlicerMedialABCInputsWidget.h"

#include <QHeaderView>
#include <QSignalBlocker>

using namespace medialabc;

qSlicerMedialABCInputsWidget::qSlicerMedialABCInputsWidget(QWidget* parent)
  : qSlicerMedialABCCollapsibleSection(parent)
  , UI(new Ui::qSlicerMedialABCInputsWidget)
{
  this->UI->setupUi(this);
  this->UI->StageTree->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  connect(this->UI->ArteryList, &QListWidget::itemChanged, this, &qSlicerMedialABCInputsWidget::inputsChanged);
  connect(this->UI->LVCombo, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &qSlicerMedialABCInputsWidget::inputsChanged);
  connect(this->UI->RootArteryCombo, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &qSlicerMedialABCInputsWidget::rootArteryChanged);
  for (QDoubleSpinBox* spin : {this->UI->RootX, this->UI->RootY, this->UI->RootZ})
    connect(spin, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, &qSlicerMedialABCInputsWidget::rootEdited);
  connect(this->UI->PlaceRootButton, &QPushButton::toggled, this, &qSlicerMedialABCInputsWidget::placeRootToggled);
  connect(this->UI->ApplyButton, &QPushButton::clicked, this, &qSlicerMedialABCInputsWidget::applyClicked);
  connect(this->UI->CancelButton, &QPushButton::clicked, this, &qSlicerMedialABCInputsWidget::cancelClicked);
}

qSlicerMedialABCInputsWidget::~qSlicerMedialABCInputsWidget() = default;

void qSlicerMedialABCInputsWidget::setModels(const std::vector<Model>& inputs, const std::set<std::string>& arteries,
                                             const std::string& lv)
{
  const QSignalBlocker blockList(this->UI->ArteryList);
  const QSignalBlocker blockLV(this->UI->LVCombo);
  this->UI->ArteryList->clear();
  this->UI->LVCombo->clear();
  this->UI->LVCombo->addItem("(none)", QString());
  for (const Model& model : inputs)
  {
    const QString name = QString::fromStdString(model.name);
    this->UI->LVCombo->addItem(name, QString::fromStdString(model.id));
    if (model.id == lv)
    {
      this->UI->LVCombo->setCurrentIndex(this->UI->LVCombo->count() - 1);
      continue; // the LV is not offered as an artery
    }
    auto* item = new QListWidgetItem(name, this->UI->ArteryList);
    item->setData(Qt::UserRole, QString::fromStdString(model.id));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(arteries.count(model.id) ? Qt::Checked : Qt::Unchecked);
  }
}

std::vector<std::string> qSlicerMedialABCInputsWidget::checkedArteries() const
{
  std::vector<std::string> ids;
  for (int i = 0; i < this->UI->ArteryList->count(); ++i)
  {
    const QListWidgetItem* item = this->UI->ArteryList->item(i);
    if (item->checkState() == Qt::Checked)
      ids.push_back(item->data(Qt::UserRole).toString().toStdString());
  }
  return ids;
}

std::string qSlicerMedialABCInputsWidget::lvModel() const
{
  return this->UI->LVCombo->currentData().toString().toStdString();
}

void qSlicerMedialABCInputsWidget::setRootArteries(const std::vector<Model>& arteries)
{
  const QSignalBlocker block(this->UI->RootArteryCombo);
  const QString previous = this->UI->RootArteryCombo->currentData().toString();
  this->UI->RootArteryCombo->clear();
  for (const Model& m : arteries)
    this->UI->RootArteryCombo->addItem(QString::fromStdString(m.name), QString::fromStdString(m.id));
  const int keep = this->UI->RootArteryCombo->findData(previous);
  if (keep >= 0)
    this->UI->RootArteryCombo->setCurrentIndex(keep);
}

std::string qSlicerMedialABCInputsWidget::currentRootArtery() const
{
  return this->UI->RootArteryCombo->currentData().toString().toStdString();
}

void qSlicerMedialABCInputsWidget::setRoot(const std::vector<Vec3>& roots)
{
  const bool artery = !this->currentRootArtery().empty();
  QDoubleSpinBox* spins[3] = {this->UI->RootX, this->UI->RootY, this->UI->RootZ};
  for (int k = 0; k < 3; ++k)
  {
    const QSignalBlocker block(spins[k]);
    spins[k]->setEnabled(artery);
    spins[k]->setValue(roots.empty() ? 0.0 : roots[0][k]);
  }
  this->UI->PlaceRootButton->setEnabled(artery);
}

Vec3 qSlicerMedialABCInputsWidget::root() const
{
  return {this->UI->RootX->value(), this->UI->RootY->value(), this->UI->RootZ->value()};
}

void qSlicerMedialABCInputsWidget::setPlaceRootChecked(bool checked)
{
  const QSignalBlocker block(this->UI->PlaceRootButton);
  this->UI->PlaceRootButton->setChecked(checked);
}

void qSlicerMedialABCInputsWidget::setRunControls(bool canApply, bool canCancel)
{
  this->UI->ApplyButton->setEnabled(canApply);
  this->UI->CancelButton->setEnabled(canCancel);
}

void qSlicerMedialABCInputsWidget::setProgress(int step, int steps, const QString& what)
{
  this->UI->ProgressBar->setRange(0, steps);
  this->UI->ProgressBar->setValue(step);
  this->UI->ProgressLabel->setText(what.isEmpty() ? QString() : "running: " + what);
}

void qSlicerMedialABCInputsWidget::setMessage(const QString& text)
{
  this->UI->ProgressLabel->setText(text);
}

void qSlicerMedialABCInputsWidget::clearMessage()
{
  this->UI->ProgressLabel->clear();
}

void qSlicerMedialABCInputsWidget::clearStages()
{
  this->UI->StageTree->clear();
}

void qSlicerMedialABCInputsWidget::addStages(const QString& group, const std::vector<Stage>& stages, bool greyCached)
{
  auto* parent = new QTreeWidgetItem(this->UI->StageTree, {group});
  double total = 0;
  for (const Stage& r : stages)
  {
    total += r.ran ? r.milliseconds : 0;
    auto* item = new QTreeWidgetItem(parent, {r.name, r.ran ? QString::number(r.milliseconds, 'f', 0) : "cached",
                                              QString::number(r.size)});
    if (greyCached)
      item->setForeground(1, r.ran ? QBrush(Qt::black) : QBrush(Qt::gray));
  }
  parent->setText(1, total > 0 ? QString::number(total, 'f', 0) : "cached");
}
