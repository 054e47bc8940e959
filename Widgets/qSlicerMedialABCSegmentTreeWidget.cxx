// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCSegmentTreeWidget.h"
#include "ui_qSlicerMedialABCSegmentTreeWidget.h"

#include "qSlicerMedialABCModule.h"
#include "vtkMRMLMedialABCScene.h"

#include <vtkActor.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkAbstractArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>
#include <vtkThreshold.h>

#include <QHeaderView>
#include <QPainter>
#include <QPixmap>
#include <QSignalBlocker>

#include <algorithm>
#include <map>

using namespace medialabc;
using Node = vtkMRMLMedialABCParameterNode;

namespace {

QIcon Swatch(const std::array<int, 4>& rgba)
{
  QPixmap pixmap(14, 14);
  pixmap.fill(QColor(rgba[0], rgba[1], rgba[2]));
  QPainter p(&pixmap);
  p.setPen(QColor(60, 60, 60));
  p.drawRect(0, 0, 13, 13);
  return QIcon(pixmap);
}

double Value(vtkTable* table, const char* column, vtkIdType row)
{
  vtkAbstractArray* a = table->GetColumnByName(column);
  return a ? a->GetVariantValue(row).ToDouble() : 0.0;
}

} // namespace

qSlicerMedialABCSegmentTreeWidget::qSlicerMedialABCSegmentTreeWidget(QWidget* parent)
  : qSlicerMedialABCCollapsibleSection(parent)
  , UI(new Ui::qSlicerMedialABCSegmentTreeWidget)
{
  this->UI->setupUi(this);
  this->UI->SegmentTree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  connect(this->UI->SegmentTree, &QTreeWidget::itemChanged, this, &qSlicerMedialABCSegmentTreeWidget::segmentTicked);
  connect(this->UI->SegmentTree, &QTreeWidget::itemSelectionChanged, this, [this] {
    this->updateHighlight();
    this->Host->render();
  });
  connect(this->UI->SplitPointButton, &QPushButton::toggled, this, &qSlicerMedialABCSegmentTreeWidget::splitPointToggled);
  connect(this->UI->ClearSplitPointsButton, &QPushButton::clicked, this,
          &qSlicerMedialABCSegmentTreeWidget::clearSplitPointsClicked);
}

qSlicerMedialABCSegmentTreeWidget::~qSlicerMedialABCSegmentTreeWidget()
{
  if (vtkRenderer* r = this->Host ? this->Host->renderer() : nullptr)
  {
    r->RemoveActor(this->HighlightCenterline);
    r->RemoveActor(this->HighlightArtery);
  }
}

void qSlicerMedialABCSegmentTreeWidget::setHost(qMedialABCHost* host)
{
  this->Host = host;
}

std::vector<int> qSlicerMedialABCSegmentTreeWidget::noTerritorySegments() const
{
  std::vector<int> segments;
  for (QTreeWidgetItemIterator it(this->UI->SegmentTree); *it; ++it)
    if ((*it)->checkState(0) == Qt::Unchecked)
      segments.push_back((*it)->data(0, Qt::UserRole).toInt());
  return segments;
}

void qSlicerMedialABCSegmentTreeWidget::setSplitPointChecked(bool checked)
{
  const QSignalBlocker block(this->UI->SplitPointButton);
  this->UI->SplitPointButton->setChecked(checked);
}

void qSlicerMedialABCSegmentTreeWidget::updateGUIFromMRML()
{
  QTreeWidget* tree = this->UI->SegmentTree;
  const QSignalBlocker block(tree);
  const int selected = tree->currentItem() ? tree->currentItem()->data(0, Qt::UserRole).toInt() : -1;
  tree->clear();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  Node* node = scene->GetParameterNode();
  const MRMLTable* table = scene->GetTable(node->GetNodeReferenceID(Node::SegmentTableRole()));
  const MRMLColorTable* colors = scene->GetColorTable(node->GetNodeReferenceID(Node::SegmentColorTableRole()));
  if (!table || !table->table)
  {
    this->UI->SegmentCountLabel->setText("No result yet: choose the inputs, place the roots, Apply.");
    return;
  }
  vtkTable* t = table->table;
  const std::vector<int>& noTerritory = node->GetNoTerritorySegments();
  QStringList arteryNames;
  for (int n = 0; n < node->GetNumberOfNodeReferences(Node::ArteryModelRole()); ++n)
  {
    const MRMLModel* m = scene->GetModel(node->GetNthNodeReferenceID(Node::ArteryModelRole(), n));
    arteryNames << (m ? QString::fromStdString(m->name) : QString::number(n));
  }
  const bool withLV = t->GetColumnByName("TerritoryVolume_mm3") != nullptr;
  std::map<int, QTreeWidgetItem*> items;
  std::vector<std::pair<int, int>> parents;
  double total = 0;
  for (vtkIdType r = 0; r < t->GetNumberOfRows(); ++r)
  {
    const int segment = int(Value(t, "SegmentId", r));
    const int artery = int(Value(t, "ArteryId", r));
    auto* item = new QTreeWidgetItem;
    item->setText(0, QString::number(segment));
    item->setData(0, Qt::UserRole, segment);
    if (colors)
      for (const MRMLColorTable::Entry& e : colors->entries)
        if (e.index == segment)
          item->setIcon(0, Swatch(e.rgba));
    item->setText(1, artery < arteryNames.size() ? arteryNames[artery] : QString::number(artery));
    item->setText(2, QString::number(Value(t, "Length_mm", r), 'f', 1));
    item->setText(3, QString::number(Value(t, "MeanRadius_mm", r), 'f', 2));
    if (withLV)
    {
      item->setText(4, QString::number(Value(t, "TerritoryVolume_mm3", r) / 1000.0, 'f', 2));
      item->setText(5, QString::number(100.0 * Value(t, "TerritoryFraction", r), 'f', 1));
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(0, std::count(noTerritory.begin(), noTerritory.end(), segment) ? Qt::Unchecked : Qt::Checked);
      total += Value(t, "TerritoryVolume_mm3", r);
    }
    for (int c = 2; c <= 5; ++c)
      item->setTextAlignment(c, Qt::AlignRight | Qt::AlignVCenter);
    items[segment] = item;
    parents.emplace_back(segment, int(Value(t, "ParentSegmentId", r)));
  }
  for (const auto& [segment, parent] : parents)
  {
    const auto it = items.find(parent);
    if (parent >= 0 && it != items.end())
      it->second->addChild(items[segment]);
    else
      tree->addTopLevelItem(items[segment]);
  }
  tree->expandAll();
  if (items.count(selected))
    tree->setCurrentItem(items[selected]);
  this->UI->SegmentCountLabel->setText(withLV ? QString("%1 segments; territories %2 mL in all (untick: supplies no myocardium)")
                                                  .arg(t->GetNumberOfRows())
                                                  .arg(total / 1000.0, 0, 'f', 1)
                                              : QString("%1 segments (no LV chosen)").arg(t->GetNumberOfRows()));
  this->updateHighlight();
}

void qSlicerMedialABCSegmentTreeWidget::updateHighlight()
{
  vtkRenderer* renderer = this->Host->renderer();
  renderer->RemoveActor(this->HighlightCenterline);
  renderer->RemoveActor(this->HighlightArtery);
  this->HighlightCenterline = nullptr;
  this->HighlightArtery = nullptr;
  QTreeWidgetItem* item = this->UI->SegmentTree->currentItem();
  if (!item)
    return;
  const int segment = item->data(0, Qt::UserRole).toInt();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  Node* node = scene->GetParameterNode();
  auto extract = [&](const char* role, double width, double opacity) -> vtkSmartPointer<vtkActor> {
    const MRMLModel* m = scene->GetModel(node->GetNodeReferenceID(role));
    if (!m || !m->polyData)
      return nullptr;
    vtkNew<vtkThreshold> threshold;
    threshold->SetInputData(m->polyData);
    threshold->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "SegmentId");
    threshold->SetLowerThreshold(segment - 0.5);
    threshold->SetUpperThreshold(segment + 0.5);
    threshold->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputConnection(threshold->GetOutputPort());
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(surface->GetOutputPort());
    mapper->ScalarVisibilityOff();
    mapper->SetResolveCoincidentTopologyToPolygonOffset();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->PickableOff();
    actor->GetProperty()->SetColor(1.0, 1.0, 0.3);
    actor->GetProperty()->SetLineWidth(float(width));
    actor->GetProperty()->SetOpacity(opacity);
    actor->GetProperty()->SetAmbient(0.4);
    renderer->AddActor(actor);
    return actor;
  };
  this->HighlightCenterline = extract(Node::CenterlineModelRole(), 7.0, 1.0);
  // The artery part as a yellow mesh over its own colour: a tint would read as another segment colour.
  this->HighlightArtery = extract(Node::ArteryTerritoriesModelRole(), 1.0, 0.9);
  if (this->HighlightArtery)
    this->HighlightArtery->GetProperty()->SetRepresentationToWireframe();
}
