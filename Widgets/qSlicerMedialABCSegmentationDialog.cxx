// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCSegmentationDialog.h"

#include "IO/LabelmapReader.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

using Role = qSlicerMedialABCSegmentationDialog::Role;

std::string qSlicerMedialABCLabel::Argument() const
{
  return this->name.empty() ? std::to_string(this->value) : this->name;
}

std::vector<qSlicerMedialABCLabel> ListLabels(const medialabc::Labelmap& map)
{
  std::map<std::pair<int, int>, std::int64_t> counts; // (layer, value) -> voxels
  const std::size_t layers = std::size_t(std::max(1, map.layers));
  for (std::size_t layer = 0; layer < layers; ++layer)
  {
    std::int32_t run = 0; // labels come in runs along i: count a run, then look it up once
    std::int64_t length = 0;
    for (std::size_t v = layer; v < map.Size(); v += layers)
    {
      const std::int32_t value = map.Value(v);
      if (value == run)
      {
        ++length;
        continue;
      }
      if (run != 0)
        counts[{int(layer), run}] += length;
      run = value;
      length = 1;
    }
    if (run != 0)
      counts[{int(layer), run}] += length;
  }
  const std::array<double, 16>& m = map.indexToLPS;
  const double voxelMm3 = std::abs(m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
                                   m[2] * (m[4] * m[9] - m[5] * m[8]));
  std::vector<qSlicerMedialABCLabel> labels;
  for (const auto& [key, voxels] : counts)
  {
    qSlicerMedialABCLabel label;
    label.layer = key.first;
    label.value = key.second;
    label.voxels = voxels;
    label.volumeMl = double(voxels) * voxelMm3 / 1000.0;
    for (const auto& [name, segment] : map.segments)
      if (segment.label == label.value && segment.layer == label.layer)
        label.name = name;
    labels.push_back(label);
  }
  return labels;
}

Role qSlicerMedialABCSegmentationDialog::RoleForName(const std::string& name)
{
  const QString n = QString::fromStdString(name);
  auto has = [&n](const char* pattern) {
    return QRegularExpression(pattern, QRegularExpression::CaseInsensitiveOption).match(n).hasMatch();
  };
  if (has("aort"))
    return Role::Aorta;
  if (has("myocard|ventric|(^|[^a-z])lv([^a-z]|$)"))
    return Role::LV;
  if (has("coronar|arter|(^|[^a-z])(lca|rca|lad|lcx|lmca)([^a-z]|$)|circumflex"))
    return Role::Artery;
  return Role::Ignored;
}

namespace {

enum Column
{
  ValueColumn,
  NameColumn,
  VoxelsColumn,
  VolumeColumn,
  RoleColumn,
};

} // namespace

qSlicerMedialABCSegmentationDialog::qSlicerMedialABCSegmentationDialog(const QString& file,
                                                                       std::vector<qSlicerMedialABCLabel> labels,
                                                                       bool aorta, QWidget* parent)
  : QDialog(parent)
  , Labels(std::move(labels))
  , AortaOffered(aorta)
  , Table(new QTableWidget(int(this->Labels.size()), 5, this))
  , Summary(new QLabel(this))
{
  this->setObjectName("SegmentationDialog");
  this->setWindowTitle("Open segmentation");
  auto* layout = new QVBoxLayout(this);
  auto* title = new QLabel(QString("<b>%1</b>: which label is which? Arteries get a medial axis each; the LV "
                                   "is split into their territories.")
                             .arg(QFileInfo(file).fileName().toHtmlEscaped()),
                           this);
  title->setWordWrap(true);
  layout->addWidget(title);

  this->Table->setObjectName("SegmentationTable");
  this->Table->setHorizontalHeaderLabels({"Value", "Segment", "Voxels", "Volume (mL)", "Use as"});
  this->Table->verticalHeader()->hide();
  this->Table->setSelectionMode(QAbstractItemView::NoSelection);
  this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  bool lvTaken = false, aortaTaken = false;
  for (int row = 0; row < this->rowCount(); ++row)
  {
    const qSlicerMedialABCLabel& l = this->label(row);
    auto item = [this, row](int column, const QString& text, Qt::Alignment align = Qt::AlignRight | Qt::AlignVCenter) {
      auto* it = new QTableWidgetItem(text);
      it->setTextAlignment(int(align));
      this->Table->setItem(row, column, it);
    };
    item(ValueColumn, l.layer > 0 ? QString("%1 (layer %2)").arg(l.value).arg(l.layer) : QString::number(l.value));
    item(NameColumn, QString::fromStdString(l.name), Qt::AlignLeft | Qt::AlignVCenter);
    item(VoxelsColumn, QString::number(l.voxels));
    item(VolumeColumn, QString::number(l.volumeMl, 'f', l.volumeMl < 1 ? 3 : 1));

    auto* combo = new QComboBox(this->Table);
    combo->setObjectName(QString("Role%1").arg(row));
    combo->addItem("ignored", int(Role::Ignored));
    combo->addItem("artery", int(Role::Artery));
    combo->addItem("LV", int(Role::LV));
    if (aorta)
      combo->addItem("aorta", int(Role::Aorta));
    // The first name of each kind suggests the LV and the aorta; every artery name an artery.
    Role guess = RoleForName(l.name);
    if ((guess == Role::LV && lvTaken) || (guess == Role::Aorta && (aortaTaken || !aorta)))
      guess = Role::Ignored;
    lvTaken |= guess == Role::LV;
    aortaTaken |= guess == Role::Aorta;
    combo->setCurrentIndex(combo->findData(int(guess)));
    connect(combo, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this, row] { this->onRoleChanged(row); });
    this->Table->setCellWidget(row, RoleColumn, combo);
  }
  this->Table->resizeColumnsToContents();
  this->Table->horizontalHeader()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
  this->Table->setMinimumWidth(560);
  layout->addWidget(this->Table);

  this->Summary->setObjectName("SegmentationSummary");
  this->Summary->setWordWrap(true);
  layout->addWidget(this->Summary);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  this->OkButton = buttons->button(QDialogButtonBox::Ok);
  this->OkButton->setText("Make the meshes");
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  this->updateSummary();
}

Role qSlicerMedialABCSegmentationDialog::role(int row) const
{
  const auto* combo = qobject_cast<QComboBox*>(this->Table->cellWidget(row, RoleColumn));
  return Role(combo->currentData().toInt());
}

void qSlicerMedialABCSegmentationDialog::setRole(int row, Role role)
{
  auto* combo = qobject_cast<QComboBox*>(this->Table->cellWidget(row, RoleColumn));
  combo->setCurrentIndex(std::max(0, combo->findData(int(role))));
}

void qSlicerMedialABCSegmentationDialog::onRoleChanged(int row)
{
  const Role chosen = this->role(row);
  if (chosen == Role::LV || chosen == Role::Aorta)
    for (int other = 0; other < this->rowCount(); ++other)
      if (other != row && this->role(other) == chosen)
        this->setRole(other, Role::Ignored);
  this->updateSummary();
}

qSlicerMedialABCSegmentationChoice qSlicerMedialABCSegmentationDialog::choice() const
{
  qSlicerMedialABCSegmentationChoice choice;
  for (int row = 0; row < this->rowCount(); ++row)
    switch (this->role(row))
    {
    case Role::Artery:
      choice.arteries.push_back(this->label(row).Argument());
      break;
    case Role::LV:
      choice.lv = this->label(row).Argument();
      break;
    case Role::Aorta:
      choice.aorta = this->label(row).Argument();
      break;
    case Role::Ignored:
      break;
    }
  return choice;
}

void qSlicerMedialABCSegmentationDialog::updateSummary()
{
  const qSlicerMedialABCSegmentationChoice c = this->choice();
  QString text;
  if (c.arteries.empty())
    text = "Choose at least one artery.";
  else
  {
    text = QString("%1 arter%2").arg(c.arteries.size()).arg(c.arteries.size() == 1 ? "y" : "ies");
    text += c.lv.empty() ? ", no LV (no territories)" : ", the LV";
    if (!c.aorta.empty())
      text += "; the roots are found where each artery touches the aorta.";
    else
      text += "; after OK, pick each artery's root (its ostium) as for meshes.";
  }
  this->Summary->setText(text);
  this->OkButton->setEnabled(!c.arteries.empty());
}
