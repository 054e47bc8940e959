// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCModuleWidget.h"

#include "qSlicerMedialABCModule.h"
#include "qSlicerMedialABCPipelineRunner.h"
#include "qSlicerMedialABCPlotWidgets.h"
#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkMRMLMedialABCScene.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkMapper.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkThreshold.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QTextStream>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <set>

using namespace medialabc;
using Node = vtkMRMLMedialABCParameterNode;

namespace {

const char* kSplitPointsName = "MedialABC split points";
const char* kObstructionsName = "Obstructions";

QDoubleSpinBox* CoordinateSpinBox(const QString& name, QWidget* parent)
{
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(name);
  s->setRange(-5000, 5000);
  s->setDecimals(2);
  s->setSingleStep(0.5);
  s->setKeyboardTracking(false);
  return s;
}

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

QString TableAsTSV(const MRMLTable& t)
{
  QString text;
  QTextStream out(&text);
  out << "# " << QString::fromStdString(t.name) << "\n";
  for (vtkIdType c = 0; c < t.table->GetNumberOfColumns(); ++c)
    out << (c ? "\t" : "") << t.table->GetColumnName(c);
  out << "\n";
  for (vtkIdType r = 0; r < t.table->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < t.table->GetNumberOfColumns(); ++c)
      out << (c ? "\t" : "") << QString::fromStdString(t.table->GetValue(r, c).ToString());
    out << "\n";
  }
  out << "\n";
  return text;
}

/// A section of the panel that folds away, as Slicer's collapsible buttons do.
QGroupBox* Section(const QString& title, const QString& name, QWidget* parent)
{
  auto* box = new QGroupBox(title, parent);
  box->setObjectName(name);
  box->setCheckable(true);
  box->setChecked(true);
  QObject::connect(box, &QGroupBox::toggled, box, [box](bool open) {
    for (QWidget* w : box->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
      w->setVisible(open);
  });
  return box;
}

} // namespace

qSlicerMedialABCModuleWidget::qSlicerMedialABCModuleWidget(qMedialABCHost* host, QWidget* parent)
  : QWidget(parent)
  , Host(host)
  , Runner(new qSlicerMedialABCPipelineRunner(this))
  , RunTimer(new QTimer(this))
  , ClipPlane(vtkSmartPointer<vtkPlane>::New())
{
  this->setObjectName("MedialABCModuleWidget");
  auto* layout = new QVBoxLayout(this);
  this->buildInputs(layout);
  this->buildThresholds(layout);
  this->buildSegments(layout);
  this->buildObstructions(layout);
  this->buildView(layout);
  layout->addStretch(1);

  this->RunTimer->setSingleShot(true);
  this->RunTimer->setInterval(120);
  connect(this->RunTimer, &QTimer::timeout, this, &qSlicerMedialABCModuleWidget::startRun);
  connect(this->Runner, &qSlicerMedialABCPipelineRunner::progress, this, [this](int step, int steps, const QString& what) {
    this->Progress->setRange(0, steps);
    this->Progress->setValue(step);
    this->ProgressLabel->setText(what.isEmpty() ? QString() : "running: " + what);
  });
  connect(this->Runner, &qSlicerMedialABCPipelineRunner::finished, this, &qSlicerMedialABCModuleWidget::onRunFinished);
  this->Host->setPickHandler([this](const double p[3], const std::string& id) { this->onPick(p, id); });
  this->updateGUIFromMRML();
}

qSlicerMedialABCModuleWidget::~qSlicerMedialABCModuleWidget()
{
  this->Host->setPickHandler({});
  if (vtkRenderer* r = this->Host->renderer())
  {
    r->RemoveActor(this->HighlightCenterline);
    r->RemoveActor(this->HighlightArtery);
  }
}

// --- building the panel -------------------------------------------------------------------------------

void qSlicerMedialABCModuleWidget::buildInputs(QVBoxLayout* layout)
{
  auto* box = Section("Inputs", "InputsSection", this);
  auto* form = new QFormLayout(box);
  this->ArteryList = new QListWidget(box);
  this->ArteryList->setObjectName("ArteryList");
  this->ArteryList->setMaximumHeight(80);
  this->ArteryList->setToolTip("Tick the artery surfaces (each needs a root point at its ostium)");
  form->addRow("Arteries:", this->ArteryList);
  this->LVCombo = new QComboBox(box);
  this->LVCombo->setObjectName("LVCombo");
  form->addRow("LV myocardium:", this->LVCombo);

  this->RootArteryCombo = new QComboBox(box);
  this->RootArteryCombo->setObjectName("RootArteryCombo");
  form->addRow("Root of:", this->RootArteryCombo);
  auto* rootRow = new QHBoxLayout;
  const char* axes[3] = {"RootX", "RootY", "RootZ"};
  for (int k = 0; k < 3; ++k)
  {
    this->RootSpin[k] = CoordinateSpinBox(axes[k], box);
    rootRow->addWidget(this->RootSpin[k]);
    connect(this->RootSpin[k], QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
            &qSlicerMedialABCModuleWidget::onRootSpinBoxChanged);
  }
  this->PlaceRootButton = new QPushButton("Place", box);
  this->PlaceRootButton->setObjectName("PlaceRootButton");
  this->PlaceRootButton->setCheckable(true);
  this->PlaceRootButton->setToolTip("Click the ostium of the artery on its surface in the 3D view");
  rootRow->addWidget(this->PlaceRootButton);
  form->addRow("Root (LPS mm):", rootRow);

  auto* run = new QHBoxLayout;
  this->ApplyButton = new QPushButton("Apply", box);
  this->ApplyButton->setObjectName("ApplyButton");
  this->ApplyButton->setDefault(true);
  this->CancelButton = new QPushButton("Cancel", box);
  this->CancelButton->setObjectName("CancelButton");
  this->CancelButton->setEnabled(false);
  this->Progress = new QProgressBar(box);
  this->Progress->setObjectName("ProgressBar");
  this->Progress->setRange(0, 1);
  this->Progress->setValue(0);
  run->addWidget(this->ApplyButton);
  run->addWidget(this->CancelButton);
  run->addWidget(this->Progress, 1);
  form->addRow(run);
  this->ProgressLabel = new QLabel(box);
  this->ProgressLabel->setObjectName("ProgressLabel");
  this->ProgressLabel->setWordWrap(true);
  form->addRow(this->ProgressLabel);
  this->StageTree = new QTreeWidget(box);
  this->StageTree->setObjectName("StageTree");
  this->StageTree->setHeaderLabels({"stage", "ms", "size"});
  this->StageTree->setRootIsDecorated(true);
  this->StageTree->setMaximumHeight(120);
  this->StageTree->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  form->addRow(this->StageTree);
  layout->addWidget(box);

  connect(this->ArteryList, &QListWidget::itemChanged, this, [this] {
    if (!this->Updating)
    {
      this->updateMRMLFromGUI();
      this->updateGUIFromMRML();
    }
  });
  connect(this->LVCombo, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
    if (this->Updating)
      return;
    this->updateMRMLFromGUI();
    this->updateGUIFromMRML();
  });
  connect(this->RootArteryCombo, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
    if (!this->Updating)
      this->updateGUIFromMRML();
  });
  connect(this->PlaceRootButton, &QPushButton::toggled, this, [this](bool on) { this->setPickMode(on ? 1 : 0); });
  connect(this->ApplyButton, &QPushButton::clicked, this, &qSlicerMedialABCModuleWidget::apply);
  connect(this->CancelButton, &QPushButton::clicked, this, &qSlicerMedialABCModuleWidget::cancel);
}

void qSlicerMedialABCModuleWidget::buildThresholds(QVBoxLayout* layout)
{
  auto* box = Section("Thresholds", "ThresholdsSection", this);
  auto* form = new QFormLayout(box);
  this->PlotArteryCombo = new QComboBox(box);
  this->PlotArteryCombo->setObjectName("PlotArteryCombo");
  form->addRow("Plots of:", this->PlotArteryCombo);

  auto* delta = new QHBoxLayout;
  this->DeltaMinAuto = new QCheckBox("auto (mean δ)", box);
  this->DeltaMinAuto->setObjectName("DeltaMinAutoCheck");
  this->DeltaMinSlider = new QSlider(Qt::Horizontal, box);
  this->DeltaMinSlider->setObjectName("DeltaMinSlider");
  this->DeltaMinSlider->setRange(0, 1000);
  this->DeltaMinSlider->setToolTip("δ_min, log scale over the δ_i of the arteries");
  this->DeltaMinSpin = new QDoubleSpinBox(box);
  this->DeltaMinSpin->setObjectName("DeltaMinSpinBox");
  this->DeltaMinSpin->setDecimals(4);
  this->DeltaMinSpin->setRange(0, 1e6);
  this->DeltaMinSpin->setSuffix(" mm");
  this->DeltaMinSpin->setKeyboardTracking(false);
  delta->addWidget(this->DeltaMinAuto);
  delta->addWidget(this->DeltaMinSlider, 1);
  delta->addWidget(this->DeltaMinSpin);
  form->addRow("δ_min:", delta);
  this->DeltaPlot = new qSlicerMedialABCDeltaProfilePlot(box);
  this->DeltaPlot->setObjectName("DeltaProfilePlot");
  form->addRow(this->DeltaPlot);

  auto* theta = new QHBoxLayout;
  this->ThetaMaxMode = new QComboBox(box);
  this->ThetaMaxMode->setObjectName("ThetaMaxModeCombo");
  this->ThetaMaxMode->addItems({"percentile", "degrees"});
  this->ThetaMaxSlider = new QSlider(Qt::Horizontal, box);
  this->ThetaMaxSlider->setObjectName("ThetaMaxSlider");
  this->ThetaMaxSpin = new QDoubleSpinBox(box);
  this->ThetaMaxSpin->setObjectName("ThetaMaxSpinBox");
  this->ThetaMaxSpin->setDecimals(1);
  this->ThetaMaxSpin->setKeyboardTracking(false);
  theta->addWidget(this->ThetaMaxMode);
  theta->addWidget(this->ThetaMaxSlider, 1);
  theta->addWidget(this->ThetaMaxSpin);
  form->addRow("θ_max:", theta);
  this->AnglePlot = new qSlicerMedialABCAngleHistogramPlot(box);
  this->AnglePlot->setObjectName("AngleHistogramPlot");
  form->addRow(this->AnglePlot);
  layout->addWidget(box);

  connect(this->PlotArteryCombo, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { this->updatePlots(); });
  connect(this->DeltaMinAuto, &QCheckBox::toggled, this, &qSlicerMedialABCModuleWidget::onThresholdControlsChanged);
  connect(this->DeltaMinSlider, &QSlider::valueChanged, this, &qSlicerMedialABCModuleWidget::onDeltaSliderMoved);
  connect(this->DeltaMinSpin, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] {
    if (this->Updating)
      return;
    this->DeltaMinAuto->blockSignals(true);
    this->DeltaMinAuto->setChecked(false);
    this->DeltaMinAuto->blockSignals(false);
    this->onThresholdControlsChanged();
  });
  connect(this->ThetaMaxMode, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &qSlicerMedialABCModuleWidget::onThresholdControlsChanged);
  connect(this->ThetaMaxSlider, &QSlider::valueChanged, this, &qSlicerMedialABCModuleWidget::onThetaSliderMoved);
  connect(this->ThetaMaxSpin, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          &qSlicerMedialABCModuleWidget::onThresholdControlsChanged);
}

void qSlicerMedialABCModuleWidget::buildSegments(QVBoxLayout* layout)
{
  auto* box = Section("Segments", "SegmentsSection", this);
  auto* v = new QVBoxLayout(box);
  this->SegmentCountLabel = new QLabel(box);
  this->SegmentCountLabel->setObjectName("SegmentCountLabel");
  v->addWidget(this->SegmentCountLabel);
  this->SegmentTree = new QTreeWidget(box);
  this->SegmentTree->setObjectName("SegmentTree");
  this->SegmentTree->setHeaderLabels({"segment", "artery", "length mm", "radius mm", "territory mL", "% LV"});
  this->SegmentTree->setToolTip("Untick a segment that supplies no myocardium (e.g. an aortic part)");
  this->SegmentTree->setMinimumHeight(180);
  this->SegmentTree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  v->addWidget(this->SegmentTree);
  auto* row = new QHBoxLayout;
  this->SplitPointButton = new QPushButton("Add split point", box);
  this->SplitPointButton->setObjectName("SplitPointButton");
  this->SplitPointButton->setCheckable(true);
  this->SplitPointButton->setToolTip("Click on an artery: its medial axis is split at the nearest node (§5.1)");
  this->ClearSplitPointsButton = new QPushButton("Clear split points", box);
  this->ClearSplitPointsButton->setObjectName("ClearSplitPointsButton");
  row->addWidget(this->SplitPointButton);
  row->addWidget(this->ClearSplitPointsButton);
  row->addStretch(1);
  v->addLayout(row);
  layout->addWidget(box);

  connect(this->SegmentTree, &QTreeWidget::itemChanged, this, &qSlicerMedialABCModuleWidget::onSegmentItemChanged);
  connect(this->SegmentTree, &QTreeWidget::itemSelectionChanged, this, &qSlicerMedialABCModuleWidget::onSegmentSelectionChanged);
  connect(this->SplitPointButton, &QPushButton::toggled, this, [this](bool on) { this->setPickMode(on ? 3 : 0); });
  connect(this->ClearSplitPointsButton, &QPushButton::clicked, this, [this] {
    const std::string id = this->splitPointsNode(false);
    if (id.empty())
      return;
    this->Host->scene()->RemoveNode(id);
    this->Host->sceneModified();
    this->requestRun();
  });
}

void qSlicerMedialABCModuleWidget::buildObstructions(QVBoxLayout* layout)
{
  auto* box = Section("Obstructions: myocardium at risk", "ObstructionsSection", this);
  auto* v = new QVBoxLayout(box);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel("LPS mm:", box));
  this->PlaceObstructionButton = new QPushButton("Click to add", box);
  this->PlaceObstructionButton->setObjectName("PlaceObstructionButton");
  this->PlaceObstructionButton->setCheckable(true);
  this->PlaceObstructionButton->setToolTip("Click on an artery in the 3D view to obstruct it there");
  const char* names[3] = {"ObstructionX", "ObstructionY", "ObstructionZ"};
  for (int k = 0; k < 3; ++k)
  {
    this->ObstructionSpin[k] = CoordinateSpinBox(names[k], box);
    row->addWidget(this->ObstructionSpin[k]);
  }
  this->AddObstructionButton = new QPushButton("Add", box);
  this->AddObstructionButton->setObjectName("AddObstructionButton");
  row->addWidget(this->AddObstructionButton);
  row->addWidget(this->PlaceObstructionButton);
  v->addLayout(row);
  this->ObstructionTable = new QTableWidget(0, 9, box);
  this->ObstructionTable->setObjectName("ObstructionTable");
  this->ObstructionTable->setHorizontalHeaderLabels(
    {"point", "X", "Y", "Z", "segment", "at risk mL", "% LV", "bifurcation", "with / without side mL"});
  this->ObstructionTable->verticalHeader()->hide();
  this->ObstructionTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  this->ObstructionTable->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->ObstructionTable->setMinimumHeight(110);
  this->ObstructionTable->setToolTip("Edit X, Y, Z to move a point; the last row is their union");
  v->addWidget(this->ObstructionTable);
  auto* row2 = new QHBoxLayout;
  this->RemoveObstructionButton = new QPushButton("Remove selected", box);
  this->RemoveObstructionButton->setObjectName("RemoveObstructionButton");
  row2->addWidget(this->RemoveObstructionButton);
  this->MoveObstructionButton = new QPushButton("Move selected", box);
  this->MoveObstructionButton->setObjectName("MoveObstructionButton");
  this->MoveObstructionButton->setCheckable(true);
  this->MoveObstructionButton->setToolTip("Select a point in the table, then click its new place on an artery");
  row2->addWidget(this->MoveObstructionButton);
  this->ObstructionMessage = new QLabel(box);
  this->ObstructionMessage->setObjectName("ObstructionMessage");
  this->ObstructionMessage->setWordWrap(true);
  row2->addWidget(this->ObstructionMessage, 1);
  v->addLayout(row2);
  layout->addWidget(box);

  connect(this->PlaceObstructionButton, &QPushButton::toggled, this, [this](bool on) { this->setPickMode(on ? 2 : 0); });
  connect(this->AddObstructionButton, &QPushButton::clicked, this, [this] {
    this->addObstruction({this->ObstructionSpin[0]->value(), this->ObstructionSpin[1]->value(), this->ObstructionSpin[2]->value()});
  });
  connect(this->MoveObstructionButton, &QPushButton::toggled, this, [this](bool on) { this->setPickMode(on ? 4 : 0); });
  connect(this->RemoveObstructionButton, &QPushButton::clicked, this, &qSlicerMedialABCModuleWidget::removeSelectedObstruction);
  connect(this->ObstructionTable, &QTableWidget::cellChanged, this, &qSlicerMedialABCModuleWidget::onObstructionEdited);
}

void qSlicerMedialABCModuleWidget::buildView(QVBoxLayout* layout)
{
  auto* box = Section("View", "ViewSection", this);
  auto* form = new QFormLayout(box);
  auto layer = [&](const QString& label, const QString& name, Layer& l, int opacity) {
    auto* row = new QHBoxLayout;
    l.visible = new QCheckBox("show", box);
    l.visible->setObjectName(name + "Visible");
    l.visible->setChecked(true);
    l.opacity = new QSlider(Qt::Horizontal, box);
    l.opacity->setObjectName(name + "Opacity");
    l.opacity->setRange(0, 100);
    l.opacity->setValue(opacity);
    l.opacity->setToolTip("opacity");
    row->addWidget(l.visible);
    row->addWidget(new QLabel("opacity", box));
    row->addWidget(l.opacity, 1);
    form->addRow(label, row);
    connect(l.visible, &QCheckBox::toggled, this, [this] { this->applyViewSettings(); });
    connect(l.opacity, &QSlider::valueChanged, this, [this] { this->applyViewSettings(); });
  };
  layer("Arteries:", "ArteryLayer", this->ArteryLayer, 100);
  layer("Centerline:", "CenterlineLayer", this->CenterlineLayer, 100);
  layer("LV territories:", "LVLayer", this->LVLayer, 100);
  auto* clip = new QHBoxLayout;
  this->ClipCheck = new QCheckBox("clip LV", box);
  this->ClipCheck->setObjectName("ClipLVCheck");
  this->ClipAxis = new QComboBox(box);
  this->ClipAxis->setObjectName("ClipAxisCombo");
  this->ClipAxis->addItems({"L-R", "P-A", "I-S"});
  this->ClipAxis->setCurrentIndex(1);
  this->ClipSlider = new QSlider(Qt::Horizontal, box);
  this->ClipSlider->setObjectName("ClipSlider");
  this->ClipSlider->setRange(0, 100);
  this->ClipSlider->setValue(50);
  clip->addWidget(this->ClipCheck);
  clip->addWidget(this->ClipAxis);
  clip->addWidget(this->ClipSlider, 1);
  form->addRow("Clipping:", clip);
  layout->addWidget(box);
  for (QObject* o : std::initializer_list<QObject*>{this->ClipCheck, this->ClipAxis, this->ClipSlider})
  {
    if (auto* c = qobject_cast<QCheckBox*>(o))
      connect(c, &QCheckBox::toggled, this, [this] { this->updateClipping(); });
    else if (auto* b = qobject_cast<QComboBox*>(o))
      connect(b, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { this->updateClipping(); });
    else if (auto* s = qobject_cast<QSlider*>(o))
      connect(s, &QSlider::valueChanged, this, [this] { this->updateClipping(); });
  }
}

// --- scene and parameter node ---------------------------------------------------------------------------

vtkMRMLMedialABCParameterNode* qSlicerMedialABCModuleWidget::parameterNode() const
{
  return this->Host->scene()->GetParameterNode();
}

std::vector<std::string> qSlicerMedialABCModuleWidget::inputModelIDs() const
{
  Node* node = this->parameterNode();
  std::set<std::string> outputs;
  for (const char* role : {Node::CenterlineModelRole(), Node::ArteryTerritoriesModelRole(), Node::LVTerritoriesModelRole(),
                           Node::AtRiskModelRole()})
    for (int n = 0; n < node->GetNumberOfNodeReferences(role); ++n)
      outputs.insert(node->GetNthNodeReferenceID(role, n));
  std::vector<std::string> ids;
  for (const MRMLModel& m : this->Host->scene()->GetModels())
    if (!outputs.count(m.id))
      ids.push_back(m.id);
  return ids;
}

std::string qSlicerMedialABCModuleWidget::rootsNodeFor(const std::string& modelID)
{
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const QString known = this->RootsOfModel.value(QString::fromStdString(modelID));
  if (!known.isEmpty() && scene->GetMarkups(known.toStdString()))
    return known.toStdString();
  const MRMLModel* model = scene->GetModel(modelID);
  MRMLMarkups roots = MarkupsFromPoints({}, (model ? model->name : modelID) + " roots", (model ? model->name : modelID) + "-root");
  roots.display.color = {1.0, 0.85, 0.0};
  const std::string id = scene->AddMarkups(std::move(roots));
  this->RootsOfModel[QString::fromStdString(modelID)] = QString::fromStdString(id);
  return id;
}

std::string qSlicerMedialABCModuleWidget::obstructionsNode(bool create)
{
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const std::string id = node->GetNodeReferenceID(Node::ObstructionPointsRole());
  if (!id.empty() && scene->GetMarkups(id))
    return id;
  if (!create)
    return {};
  MRMLMarkups o = MarkupsFromPoints({}, kObstructionsName, "obstruction");
  o.display.color = {1.0, 0.0, 1.0};
  o.glyphScale = 5.0; // mm: wider than a coronary lumen, so a point on the axis still shows
  const std::string newID = scene->AddMarkups(std::move(o));
  node->SetNodeReferenceID(Node::ObstructionPointsRole(), newID);
  return newID;
}

std::string qSlicerMedialABCModuleWidget::splitPointsNode(bool create)
{
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  for (const MRMLMarkups& m : scene->GetMarkupsNodes())
    if (m.name == kSplitPointsName)
      return m.id;
  if (!create)
    return {};
  MRMLMarkups s = MarkupsFromPoints({}, kSplitPointsName, "split");
  s.display.color = {0.1, 0.9, 0.9};
  return scene->AddMarkups(std::move(s));
}

std::string qSlicerMedialABCModuleWidget::currentRootArtery() const
{
  return this->RootArteryCombo->currentData().toString().toStdString();
}

void qSlicerMedialABCModuleWidget::updateMRMLFromGUI()
{
  if (this->Updating)
    return;
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  // Inputs: the ticked arteries in list order, each with its roots list.
  node->RemoveNodeReferenceIDs(Node::ArteryModelRole());
  node->RemoveNodeReferenceIDs(Node::ArteryRootsRole());
  for (int i = 0; i < this->ArteryList->count(); ++i)
  {
    QListWidgetItem* item = this->ArteryList->item(i);
    if (item->checkState() != Qt::Checked)
      continue;
    const std::string model = item->data(Qt::UserRole).toString().toStdString();
    node->AddNodeReferenceID(Node::ArteryModelRole(), model);
    node->AddNodeReferenceID(Node::ArteryRootsRole(), this->rootsNodeFor(model));
  }
  node->RemoveNodeReferenceIDs(Node::LVModelRole());
  const std::string lv = this->LVCombo->currentData().toString().toStdString();
  if (!lv.empty() && scene->GetModel(lv))
    node->SetNodeReferenceID(Node::LVModelRole(), lv);

  node->SetDeltaMinMode(this->DeltaMinAuto->isChecked() ? Node::DeltaMinModeAuto : Node::DeltaMinModeValue);
  if (!this->DeltaMinAuto->isChecked())
    node->SetDeltaMin(this->DeltaMinSpin->value());
  const bool percentile = this->ThetaMaxMode->currentIndex() == 0;
  node->SetThetaMaxMode(percentile ? Node::ThetaMaxModePercentile : Node::ThetaMaxModeDegrees);
  if (percentile)
    node->SetThetaMaxPercentile(this->ThetaMaxSpin->value());
  else
    node->SetThetaMaxDegrees(this->ThetaMaxSpin->value());

  std::vector<int> noTerritory;
  for (QTreeWidgetItemIterator it(this->SegmentTree); *it; ++it)
    if ((*it)->checkState(0) == Qt::Unchecked)
      noTerritory.push_back((*it)->data(0, Qt::UserRole).toInt());
  node->SetNoTerritorySegments(noTerritory);
}

void qSlicerMedialABCModuleWidget::updateGUIFromMRML()
{
  this->Updating = true;
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const std::vector<std::string> inputs = this->inputModelIDs();

  std::set<std::string> arteries;
  for (int n = 0; n < node->GetNumberOfNodeReferences(Node::ArteryModelRole()); ++n)
  {
    arteries.insert(node->GetNthNodeReferenceID(Node::ArteryModelRole(), n));
    const std::string roots = node->GetNthNodeReferenceID(Node::ArteryRootsRole(), n);
    if (!roots.empty())
      this->RootsOfModel[QString::fromStdString(node->GetNthNodeReferenceID(Node::ArteryModelRole(), n))] = QString::fromStdString(roots);
  }
  const std::string lv = node->GetNodeReferenceID(Node::LVModelRole());
  this->ArteryList->clear();
  const QString previousRoot = this->RootArteryCombo->currentData().toString();
  this->RootArteryCombo->clear();
  this->LVCombo->clear();
  this->LVCombo->addItem("(none)", QString());
  for (const std::string& id : inputs)
  {
    const QString name = QString::fromStdString(scene->GetModel(id)->name);
    this->LVCombo->addItem(name, QString::fromStdString(id));
    if (id == lv)
    {
      this->LVCombo->setCurrentIndex(this->LVCombo->count() - 1);
      continue; // the LV is not offered as an artery
    }
    auto* item = new QListWidgetItem(name, this->ArteryList);
    item->setData(Qt::UserRole, QString::fromStdString(id));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(arteries.count(id) ? Qt::Checked : Qt::Unchecked);
  }
  for (int n = 0; n < node->GetNumberOfNodeReferences(Node::ArteryModelRole()); ++n)
    if (const MRMLModel* m = scene->GetModel(node->GetNthNodeReferenceID(Node::ArteryModelRole(), n)))
      this->RootArteryCombo->addItem(QString::fromStdString(m->name), QString::fromStdString(m->id));
  const int keep = this->RootArteryCombo->findData(previousRoot);
  if (keep >= 0)
    this->RootArteryCombo->setCurrentIndex(keep);
  const MRMLMarkups* roots = nullptr;
  const std::string rootArtery = this->currentRootArtery();
  if (!rootArtery.empty() && this->RootsOfModel.contains(QString::fromStdString(rootArtery)))
    roots = scene->GetMarkups(this->RootsOfModel.value(QString::fromStdString(rootArtery)).toStdString());
  const std::vector<Vec3> rootPoints = roots ? PointsFromMarkups(*roots) : std::vector<Vec3>{};
  for (int k = 0; k < 3; ++k)
  {
    this->RootSpin[k]->setEnabled(!rootArtery.empty());
    this->RootSpin[k]->setValue(rootPoints.empty() ? 0.0 : rootPoints[0][k]);
  }
  this->PlaceRootButton->setEnabled(!rootArtery.empty());

  const bool busy = this->Runner->isBusy();
  this->ApplyButton->setEnabled(!busy && !arteries.empty());
  this->CancelButton->setEnabled(busy);

  this->DeltaMinAuto->setChecked(node->GetDeltaMinMode() == Node::DeltaMinModeAuto);
  const bool percentile = node->GetThetaMaxMode() == Node::ThetaMaxModePercentile;
  this->ThetaMaxMode->setCurrentIndex(percentile ? 0 : 1);
  this->ThetaMaxSpin->setRange(percentile ? 50.0 : 1.0, percentile ? 99.9 : 180.0);
  this->ThetaMaxSpin->setSuffix(percentile ? " %" : "°");
  this->ThetaMaxSlider->setRange(percentile ? 500 : 10, percentile ? 999 : 1800);
  const double theta = percentile ? node->GetThetaMaxPercentile() : node->GetThetaMaxDegrees();
  this->ThetaMaxSpin->setValue(theta);
  this->ThetaMaxSlider->setValue(int(std::lround(theta * 10)));
  // delta_min: the value used by the last run where it is automatic.
  double delta = node->GetDeltaMin();
  if (node->GetDeltaMinMode() == Node::DeltaMinModeAuto && this->Runner->hasResults() &&
      this->Runner->pipeline().ArteryCount() > 0)
    delta = this->Runner->pipeline().Artery(0).Result().deltaMin;
  this->DeltaMinSpin->setValue(delta);
  this->DeltaMinSlider->setValue(this->deltaToSlider(delta));

  const int plotArtery = std::max(this->PlotArteryCombo->currentIndex(), 0);
  this->PlotArteryCombo->clear();
  for (int n = 0; n < node->GetNumberOfNodeReferences(Node::ArteryModelRole()); ++n)
    if (const MRMLModel* m = scene->GetModel(node->GetNthNodeReferenceID(Node::ArteryModelRole(), n)))
      this->PlotArteryCombo->addItem(QString::fromStdString(m->name));
  this->PlotArteryCombo->setCurrentIndex(std::min(plotArtery, this->PlotArteryCombo->count() - 1));
  this->Updating = false;

  this->updateSegmentTree();
  this->updateObstructionTable();
  this->updatePlots();
}

// --- running --------------------------------------------------------------------------------------------

bool qSlicerMedialABCModuleWidget::isBusy() const
{
  return this->Runner->isBusy() || this->RunTimer->isActive() || this->RunPending;
}

void qSlicerMedialABCModuleWidget::apply()
{
  this->updateMRMLFromGUI();
  this->startRun();
}

void qSlicerMedialABCModuleWidget::cancel()
{
  this->RunPending = false;
  this->RunTimer->stop();
  this->Runner->cancel();
  this->ProgressLabel->setText("cancelling: the run stops before its next stage");
}

void qSlicerMedialABCModuleWidget::sceneReplaced()
{
  this->RunPending = false;
  this->RunTimer->stop();
  this->Runner->reset();
  this->LastRunError.clear();
  this->ObstructionMessage->clear();
  this->updateStageTree();
}

void qSlicerMedialABCModuleWidget::requestRun()
{
  // Before the first Apply (or while a run of a replaced scene is discarded), controls only set
  // parameters; after a cancelled re-run, a change runs again.
  if (!this->Runner->hasComputed() && !(this->Runner->isBusy() && !this->Runner->isDiscarding()))
    return;
  this->RunTimer->start();
}

void qSlicerMedialABCModuleWidget::startRun()
{
  if (this->Runner->isBusy())
  {
    this->RunPending = true; // once more when this run is done, with the latest parameters
    return;
  }
  RunInputs inputs;
  try
  {
    inputs = GetSceneInputs(this->Host->scene());
  }
  catch (const std::exception& e)
  {
    this->ProgressLabel->setText(QString("cannot run: %1").arg(e.what()));
    this->LastRunError = QString("cannot run: %1").arg(e.what());
    this->Host->showStatusMessage(QString("MedialABC: %1").arg(e.what()));
    return;
  }
  std::vector<std::vector<Vec3>> split(inputs.arteries.size());
  const std::string splitID = this->splitPointsNode(false);
  if (!splitID.empty() && this->Runner->hasComputed())
    for (const Vec3& p : PointsFromMarkups(*this->Host->scene()->GetMarkups(splitID)))
    {
      const int a = this->Runner->nearestArtery(p);
      if (a >= 0 && a < int(split.size()))
        split[a].push_back(p);
    }
  this->Runner->start(inputs, split);
  this->ApplyButton->setEnabled(false);
  this->CancelButton->setEnabled(true);
  this->Host->showStatusMessage("MedialABC: running");
}

void qSlicerMedialABCModuleWidget::onRunFinished(bool success, const QString& error, bool cancelled)
{
  this->ApplyButton->setEnabled(true);
  this->CancelButton->setEnabled(false);
  this->LastRunError = success ? QString() : cancelled ? QString("the run was cancelled") : error;
  if (cancelled)
    this->ProgressLabel->setText("cancelled; the results shown are the previous ones");
  else if (!success)
  {
    this->ProgressLabel->setText("failed: " + error);
    this->Host->showStatusMessage("MedialABC failed: " + error);
  }
  else
  {
    this->ProgressLabel->clear();
    this->publishResults();
  }
  this->updateStageTree();
  if (this->RunPending)
  {
    this->RunPending = false;
    this->startRun();
  }
}

QString qSlicerMedialABCModuleWidget::publishResults()
{
  if (!this->Runner->hasResults())
    return {};
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const HeartPipeline& heart = this->Runner->pipeline();
  const std::string obstructionID = this->obstructionsNode(false);
  std::vector<Vec3> obstructions;
  if (!obstructionID.empty())
    obstructions = PointsFromMarkups(*scene->GetMarkups(obstructionID));
  QString message;
  if (!obstructions.empty() && !heart.HasLV())
  {
    message = "obstruction points need an LV";
    obstructions.clear();
  }
  try
  {
    SetSceneResults(scene, heart, obstructions);
  }
  catch (const std::exception& e)
  {
    message = e.what();
    try
    {
      SetSceneResults(scene, heart, {});
    }
    catch (const std::exception& e2)
    {
      this->ProgressLabel->setText(QString("cannot show the results: %1").arg(e2.what()));
      this->Host->showStatusMessage(QString("MedialABC: cannot show the results: %1").arg(e2.what()));
    }
  }
  this->ObstructionMessage->setText(message);
  int segments = int(heart.Forest().segmentEnd.size());
  this->Host->showStatusMessage(QString("MedialABC: %1 segments%2").arg(segments).arg(
    heart.HasLV() ? QString(", LV %1 mL").arg(heart.LV().volume / 1000.0, 0, 'f', 1) : QString()));
  this->applyViewSettings();
  this->updateGUIFromMRML();
  return message;
}

void qSlicerMedialABCModuleWidget::updateStageTree()
{
  this->StageTree->clear();
  if (!this->Runner->hasResults())
    return;
  const HeartPipeline& heart = this->Runner->pipeline();
  for (int a = 0; a < heart.ArteryCount(); ++a)
  {
    auto* artery = new QTreeWidgetItem(this->StageTree, {this->PlotArteryCombo->itemText(a)});
    double total = 0;
    for (int s = 0; s < kStageCount; ++s)
    {
      const StageRecord& r = this->Runner->stageRecords()[a][s];
      total += r.ran ? r.milliseconds : 0;
      auto* item = new QTreeWidgetItem(artery, {StageName(Stage(s)), r.ran ? QString::number(r.milliseconds, 'f', 0) : "cached",
                                                QString::number(r.size)});
      item->setForeground(1, r.ran ? QBrush(Qt::black) : QBrush(Qt::gray));
    }
    artery->setText(1, total > 0 ? QString::number(total, 'f', 0) : "cached");
  }
  if (heart.HasLV())
  {
    auto* lv = new QTreeWidgetItem(this->StageTree, {"LV"});
    double total = 0;
    for (const char* s : {"check", "cdt-lv", "segment-lv"})
    {
      const StageRecord& r = heart.LVRecord(s);
      total += r.ran ? r.milliseconds : 0;
      new QTreeWidgetItem(lv, {s, r.ran ? QString::number(r.milliseconds, 'f', 0) : "cached", QString::number(r.size)});
    }
    lv->setText(1, total > 0 ? QString::number(total, 'f', 0) : "cached");
  }
}

// --- thresholds -----------------------------------------------------------------------------------------

double qSlicerMedialABCModuleWidget::sliderToDelta(int value) const
{
  const double lo = this->DeltaRange[0], hi = this->DeltaRange[1];
  return lo * std::pow(hi / lo, value / 1000.0);
}

int qSlicerMedialABCModuleWidget::deltaToSlider(double delta) const
{
  const double lo = this->DeltaRange[0], hi = this->DeltaRange[1];
  if (!(delta > lo))
    return 0;
  return std::clamp(int(std::lround(1000.0 * std::log(delta / lo) / std::log(hi / lo))), 0, 1000);
}

void qSlicerMedialABCModuleWidget::onDeltaSliderMoved(int value)
{
  if (this->Updating)
    return;
  this->Updating = true;
  this->DeltaMinAuto->setChecked(false);
  this->DeltaMinSpin->setValue(this->sliderToDelta(value));
  this->Updating = false;
  this->onThresholdControlsChanged();
}

void qSlicerMedialABCModuleWidget::onThetaSliderMoved(int value)
{
  if (this->Updating)
    return;
  this->Updating = true;
  this->ThetaMaxSpin->setValue(value / 10.0);
  this->Updating = false;
  this->onThresholdControlsChanged();
}

void qSlicerMedialABCModuleWidget::onThresholdControlsChanged()
{
  if (this->Updating)
    return;
  Node* node = this->parameterNode();
  const bool modeChanged = (this->ThetaMaxMode->currentIndex() == 0) != (node->GetThetaMaxMode() == Node::ThetaMaxModePercentile);
  if (modeChanged)
  {
    // Switching modes starts from the other mode's stored value (or the value now in use).
    node->SetThetaMaxMode(this->ThetaMaxMode->currentIndex() == 0 ? Node::ThetaMaxModePercentile : Node::ThetaMaxModeDegrees);
    if (node->GetThetaMaxMode() == Node::ThetaMaxModeDegrees && this->Runner->hasResults() && this->Runner->pipeline().ArteryCount())
      node->SetThetaMaxDegrees(this->Runner->pipeline().Artery(0).Result().thetaMax);
    this->updateGUIFromMRML();
  }
  this->updateMRMLFromGUI();
  this->updateGUIFromMRML();
  this->requestRun();
}

void qSlicerMedialABCModuleWidget::updatePlots()
{
  if (this->Runner->isBusy())
    return; // the plots keep the last answer while the next one is computed
  const int a = this->PlotArteryCombo->currentIndex();
  if (!this->Runner->hasResults() || a < 0 || a >= this->Runner->pipeline().ArteryCount())
  {
    this->DeltaPlot->clear();
    this->AnglePlot->clear();
    return;
  }
  const HeartPipeline& heart = this->Runner->pipeline();
  // The slider spans the delta_i of all arteries (log scale), the threshold being common to them.
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (int k = 0; k < heart.ArteryCount(); ++k)
    for (double d : heart.Artery(k).Result().contributions.delta)
      if (d > 0)
        lo = std::min(lo, d), hi = std::max(hi, d);
  if (hi > lo)
  {
    this->DeltaRange = {lo, hi};
    this->Updating = true;
    this->DeltaMinSlider->setValue(this->deltaToSlider(this->DeltaMinSpin->value()));
    this->Updating = false;
  }
  const ArteryResult& r = heart.Artery(a).Result();
  this->DeltaPlot->setData(r.contributions.delta, r.deltaMin);
  this->AnglePlot->setData(r.nodalAngles.degrees, r.angleFit.mu, r.angleFit.sigma, r.thetaMax);
}

// --- segments -------------------------------------------------------------------------------------------

void qSlicerMedialABCModuleWidget::updateSegmentTree()
{
  const QSignalBlocker block(this->SegmentTree);
  const int selected = this->SegmentTree->currentItem() ? this->SegmentTree->currentItem()->data(0, Qt::UserRole).toInt() : -1;
  this->SegmentTree->clear();
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const MRMLTable* table = scene->GetTable(node->GetNodeReferenceID(Node::SegmentTableRole()));
  const MRMLColorTable* colors = scene->GetColorTable(node->GetNodeReferenceID(Node::SegmentColorTableRole()));
  if (!table || !table->table)
  {
    this->SegmentCountLabel->setText("No result yet: choose the inputs, place the roots, Apply.");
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
      this->SegmentTree->addTopLevelItem(items[segment]);
  }
  this->SegmentTree->expandAll();
  if (items.count(selected))
    this->SegmentTree->setCurrentItem(items[selected]);
  this->SegmentCountLabel->setText(withLV ? QString("%1 segments; territories %2 mL in all (untick: supplies no myocardium)")
                                              .arg(t->GetNumberOfRows())
                                              .arg(total / 1000.0, 0, 'f', 1)
                                          : QString("%1 segments (no LV chosen)").arg(t->GetNumberOfRows()));
  this->updateHighlight();
}

void qSlicerMedialABCModuleWidget::onSegmentItemChanged()
{
  this->updateMRMLFromGUI();
  this->requestRun();
}

void qSlicerMedialABCModuleWidget::onSegmentSelectionChanged()
{
  this->updateHighlight();
  this->Host->render();
}

void qSlicerMedialABCModuleWidget::updateHighlight()
{
  vtkRenderer* renderer = this->Host->renderer();
  renderer->RemoveActor(this->HighlightCenterline);
  renderer->RemoveActor(this->HighlightArtery);
  this->HighlightCenterline = nullptr;
  this->HighlightArtery = nullptr;
  QTreeWidgetItem* item = this->SegmentTree->currentItem();
  if (!item)
    return;
  const int segment = item->data(0, Qt::UserRole).toInt();
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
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

// --- obstructions -----------------------------------------------------------------------------------------

void qSlicerMedialABCModuleWidget::setObstructions(const std::vector<Vec3>& points, const QString& what)
{
  MRMLMarkups* m = this->Host->scene()->GetMarkups(this->obstructionsNode(true));
  const std::vector<Vec3> previous = PointsFromMarkups(*m);
  auto store = [m](const std::vector<Vec3>& p) {
    MRMLMarkups replaced = MarkupsFromPoints(p, m->name, "obstruction");
    m->points = replaced.points;
    m->labels = replaced.labels;
    m->coordinateSystem = replaced.coordinateSystem;
  };
  store(points);
  const QString error = this->publishResults();
  if (!error.isEmpty() && this->Runner->hasResults())
  {
    store(previous); // the earlier answer stays on screen
    this->publishResults();
    this->ObstructionMessage->setText(QString("not %1: %2").arg(what, error));
    this->Host->showStatusMessage(QString("MedialABC: obstruction not %1: %2").arg(what, error));
  }
  this->Host->sceneModified();
}

bool qSlicerMedialABCModuleWidget::canPlaceObstructions()
{
  if (this->Runner->hasResults())
    return true;
  const QString why = this->Runner->isBusy() ? "wait for the run to finish" : "run first (Apply)";
  this->ObstructionMessage->setText("obstructions are checked against the results: " + why);
  this->Host->showStatusMessage("MedialABC: obstruction not placed: " + why);
  return false;
}

void qSlicerMedialABCModuleWidget::addObstruction(const Vec3& p)
{
  if (!this->canPlaceObstructions())
    return;
  const std::string id = this->obstructionsNode(false);
  std::vector<Vec3> points = id.empty() ? std::vector<Vec3>{} : PointsFromMarkups(*this->Host->scene()->GetMarkups(id));
  points.push_back(p);
  this->setObstructions(points, "added");
}

void qSlicerMedialABCModuleWidget::removeSelectedObstruction()
{
  const std::string id = this->obstructionsNode(false);
  const int row = this->ObstructionTable->currentRow();
  MRMLMarkups* m = id.empty() ? nullptr : this->Host->scene()->GetMarkups(id);
  if (!m || row < 0 || row >= int(m->points.size()))
    return;
  std::vector<Vec3> points = PointsFromMarkups(*m);
  points.erase(points.begin() + row);
  this->setObstructions(points, "removed");
}

void qSlicerMedialABCModuleWidget::onObstructionEdited(int row, int column)
{
  if (this->Updating || column < 1 || column > 3)
    return;
  const std::string id = this->obstructionsNode(false);
  MRMLMarkups* m = id.empty() ? nullptr : this->Host->scene()->GetMarkups(id);
  if (!m || row >= int(m->points.size()))
    return;
  bool ok = false;
  const double v = this->ObstructionTable->item(row, column)->text().toDouble(&ok);
  if (!ok || !this->canPlaceObstructions())
  {
    this->updateObstructionTable();
    return;
  }
  std::vector<Vec3> points = PointsFromMarkups(*m);
  points[row][column - 1] = v;
  this->setObstructions(points, "moved");
}

void qSlicerMedialABCModuleWidget::updateObstructionTable()
{
  this->Updating = true;
  const QSignalBlocker block(this->ObstructionTable);
  this->ObstructionTable->setRowCount(0);
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const std::string id = this->obstructionsNode(false);
  const MRMLMarkups* markups = id.empty() ? nullptr : scene->GetMarkups(id);
  const MRMLTable* table = scene->GetTable(node->GetNodeReferenceID(Node::AtRiskTableRole()));
  const std::vector<Vec3> points = markups ? PointsFromMarkups(*markups) : std::vector<Vec3>{};
  vtkTable* t = table && table->table ? table->table.Get() : nullptr;
  const bool answered = t && t->GetNumberOfRows() == vtkIdType(points.size() + 1);
  const int rows = int(points.size()) + (answered ? 1 : 0);
  this->ObstructionTable->setRowCount(rows);
  auto cell = [&](int r, int c, const QString& text, bool editable) {
    auto* item = new QTableWidgetItem(text);
    if (!editable)
      item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    if (c >= 1)
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    this->ObstructionTable->setItem(r, c, item);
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
          QFont f = this->ObstructionTable->item(r, c)->font();
          f.setBold(true);
          this->ObstructionTable->item(r, c)->setFont(f);
        }
    }
  }
  this->RemoveObstructionButton->setEnabled(!points.empty());
  this->MoveObstructionButton->setEnabled(!points.empty());
  this->Updating = false;
}

// --- picking ----------------------------------------------------------------------------------------------

void qSlicerMedialABCModuleWidget::setPickMode(int mode)
{
  this->PickMode = mode;
  for (auto [button, m] : {std::pair{this->PlaceRootButton, 1}, std::pair{this->PlaceObstructionButton, 2},
                           std::pair{this->SplitPointButton, 3}, std::pair{this->MoveObstructionButton, 4}})
  {
    const QSignalBlocker block(button);
    button->setChecked(mode == m);
  }
  static const char* hints[] = {"", "click the ostium of the artery", "click on an artery to obstruct it",
                                "click on an artery to split its axis there",
                                "click the new place of the selected obstruction on an artery"};
  if (mode)
    this->Host->showStatusMessage(QString("MedialABC: %1 (left click; drag still rotates)").arg(hints[mode]));
}

void qSlicerMedialABCModuleWidget::onPick(const double point[3], const std::string& nodeID)
{
  const Vec3 p{point[0], point[1], point[2]};
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  if (this->PickMode == 1)
  {
    const std::string artery = this->currentRootArtery();
    if (artery.empty())
      return;
    MRMLMarkups* roots = scene->GetMarkups(this->rootsNodeFor(artery));
    std::vector<Vec3> points = PointsFromMarkups(*roots);
    if (points.empty())
      points.push_back(p);
    else
      points[0] = p; // the panel edits one root per artery; further roots of a forest are kept
    MRMLMarkups replaced = MarkupsFromPoints(points, roots->name, scene->GetModel(artery)->name + "-root");
    roots->points = replaced.points;
    roots->labels = replaced.labels;
    roots->coordinateSystem = replaced.coordinateSystem;
    this->setPickMode(0);
    this->Host->sceneModified();
    this->updateGUIFromMRML();
    this->requestRun();
  }
  else if (this->PickMode == 2 || this->PickMode == 4)
  {
    const bool onArtery = nodeID == node->GetNodeReferenceID(Node::ArteryTerritoriesModelRole()) ||
                          nodeID == node->GetNthNodeReferenceID(Node::AtRiskModelRole(), 1) ||
                          nodeID == node->GetNodeReferenceID(Node::CenterlineModelRole());
    if (!onArtery)
    {
      this->Host->showStatusMessage("MedialABC: an obstruction goes on an artery (computed arteries only)");
      return;
    }
    if (this->PickMode == 2)
    {
      this->addObstruction(p);
      return;
    }
    const std::string id = this->obstructionsNode(false);
    const int row = this->ObstructionTable->currentRow();
    MRMLMarkups* m = id.empty() ? nullptr : scene->GetMarkups(id);
    if (!m || row < 0 || row >= int(m->points.size()))
    {
      this->Host->showStatusMessage("MedialABC: select the obstruction to move in the table first");
      return;
    }
    if (!this->canPlaceObstructions())
      return;
    std::vector<Vec3> points = PointsFromMarkups(*m);
    points[row] = p;
    this->setObstructions(points, "moved");
    this->ObstructionTable->selectRow(row);
  }
  else if (this->PickMode == 3)
  {
    MRMLMarkups* split = scene->GetMarkups(this->splitPointsNode(true));
    std::vector<Vec3> points = PointsFromMarkups(*split);
    points.push_back(p);
    MRMLMarkups replaced = MarkupsFromPoints(points, split->name, "split");
    split->points = replaced.points;
    split->labels = replaced.labels;
    split->coordinateSystem = replaced.coordinateSystem;
    this->Host->sceneModified();
    this->requestRun();
  }
}

void qSlicerMedialABCModuleWidget::onRootSpinBoxChanged()
{
  if (this->Updating)
    return;
  const std::string artery = this->currentRootArtery();
  if (artery.empty())
    return;
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  MRMLMarkups* roots = scene->GetMarkups(this->rootsNodeFor(artery));
  std::vector<Vec3> points = PointsFromMarkups(*roots);
  const Vec3 p{this->RootSpin[0]->value(), this->RootSpin[1]->value(), this->RootSpin[2]->value()};
  if (points.empty())
    points.push_back(p);
  else
    points[0] = p;
  MRMLMarkups replaced = MarkupsFromPoints(points, roots->name, scene->GetModel(artery)->name + "-root");
  roots->points = replaced.points;
  roots->labels = replaced.labels;
  roots->coordinateSystem = replaced.coordinateSystem;
  this->Host->sceneModified();
  this->requestRun();
}

// --- view -------------------------------------------------------------------------------------------------

void qSlicerMedialABCModuleWidget::applyViewSettings()
{
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  const bool atRisk = node->GetNumberOfNodeReferences(Node::AtRiskModelRole()) == 2;
  auto set = [&](const std::string& id, const Layer& layer, bool shown) {
    if (MRMLModel* m = scene->GetModel(id))
    {
      m->display.visibility = shown && layer.visible->isChecked();
      m->display.opacity = layer.opacity->value() / 100.0;
    }
  };
  // With obstructions the at-risk models (Fig. 20) stand in for the territory models.
  set(node->GetNodeReferenceID(Node::ArteryTerritoriesModelRole()), this->ArteryLayer, !atRisk);
  set(node->GetNodeReferenceID(Node::LVTerritoriesModelRole()), this->LVLayer, !atRisk);
  set(node->GetNodeReferenceID(Node::CenterlineModelRole()), this->CenterlineLayer, true);
  if (atRisk)
  {
    set(node->GetNthNodeReferenceID(Node::AtRiskModelRole(), 0), this->LVLayer, true);
    set(node->GetNthNodeReferenceID(Node::AtRiskModelRole(), 1), this->ArteryLayer, true);
  }
  this->Host->sceneModified();
  this->updateClipping();
}

void qSlicerMedialABCModuleWidget::updateClipping()
{
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  std::vector<std::string> lvModels{node->GetNodeReferenceID(Node::LVTerritoriesModelRole()),
                                    node->GetNthNodeReferenceID(Node::AtRiskModelRole(), 0),
                                    node->GetNodeReferenceID(Node::LVModelRole())};
  const int axis = this->ClipAxis->currentIndex();
  double bounds[6] = {0, 0, 0, 0, 0, 0};
  for (const std::string& id : lvModels)
    if (const MRMLModel* m = scene->GetModel(id))
      if (m->polyData && m->polyData->GetNumberOfPoints() > 0)
      {
        m->polyData->GetBounds(bounds);
        break;
      }
  const double t = this->ClipSlider->value() / 100.0;
  double origin[3] = {(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2};
  origin[axis] = bounds[2 * axis] + t * (bounds[2 * axis + 1] - bounds[2 * axis]);
  double normal[3] = {0, 0, 0};
  normal[axis] = axis == 1 ? 1.0 : -1.0; // P-A: keep the posterior half, open towards an anterior camera
  this->ClipPlane->SetOrigin(origin);
  this->ClipPlane->SetNormal(normal);
  for (const std::string& id : lvModels)
    if (vtkActor* actor = id.empty() ? nullptr : this->Host->actorForNode(id))
    {
      actor->GetMapper()->RemoveAllClippingPlanes();
      if (this->ClipCheck->isChecked())
        actor->GetMapper()->AddClippingPlane(this->ClipPlane);
    }
  this->Host->render();
}

// --- sample case and report ---------------------------------------------------------------------------------

bool qSlicerMedialABCModuleWidget::openSampleCase(const QString& dir, QString* error)
{
  QFile file(dir + "/truth.json");
  if (!file.open(QIODevice::ReadOnly))
  {
    *error = file.fileName() + ": " + file.errorString();
    return false;
  }
  const QJsonObject truth = QJsonDocument::fromJson(file.readAll()).object();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  auto modelNamed = [&](const QString& fileName) -> std::string {
    const std::string base = QFileInfo(fileName).completeBaseName().toStdString();
    std::string found;
    for (const MRMLModel& m : scene->GetModels())
      if (m.name == base)
        found = m.id; // the latest of that name
    return found;
  };
  Node* node = this->parameterNode();
  node->RemoveNodeReferenceIDs(Node::ArteryModelRole());
  node->RemoveNodeReferenceIDs(Node::ArteryRootsRole());
  for (const QJsonValue& a : truth.value("arteries").toArray())
  {
    const QJsonObject artery = a.toObject();
    const std::string model = modelNamed(artery.value("file").toString());
    const QJsonArray click = artery.value("root_click").toArray();
    if (model.empty() || click.size() != 3)
    {
      *error = file.fileName() + ": artery " + artery.value("name").toString() + " has no loaded mesh or no root_click";
      return false;
    }
    const std::string roots = this->rootsNodeFor(model);
    MRMLMarkups* markups = scene->GetMarkups(roots);
    const MRMLMarkups replaced =
      MarkupsFromPoints({{click[0].toDouble(), click[1].toDouble(), click[2].toDouble()}}, markups->name,
                        scene->GetModel(model)->name + "-root");
    markups->points = replaced.points;
    markups->labels = replaced.labels;
    markups->coordinateSystem = replaced.coordinateSystem;
    node->AddNodeReferenceID(Node::ArteryModelRole(), model);
    node->AddNodeReferenceID(Node::ArteryRootsRole(), roots);
  }
  const std::string lv = modelNamed(truth.value("lv").toObject().value("file").toString());
  node->RemoveNodeReferenceIDs(Node::LVModelRole());
  if (!lv.empty())
    node->SetNodeReferenceID(Node::LVModelRole(), lv);
  this->Host->sceneModified();
  this->updateGUIFromMRML();
  this->apply();
  return true;
}

QString qSlicerMedialABCModuleWidget::reportTables() const
{
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  QString text;
  for (const char* role : {Node::SegmentTableRole(), Node::AtRiskTableRole()})
    if (const MRMLTable* t = scene->GetTable(node->GetNodeReferenceID(role)))
      if (t->table)
        text += TableAsTSV(*t);
  return text;
}
