// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCViewWidget.h"
#include "ui_qSlicerMedialABCViewWidget.h"

#include "qSlicerMedialABCModule.h"
#include "vtkMRMLMedialABCScene.h"

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>

using namespace medialabc;
using Node = vtkMRMLMedialABCParameterNode;

qSlicerMedialABCViewWidget::qSlicerMedialABCViewWidget(QWidget* parent)
  : qSlicerMedialABCCollapsibleSection(parent)
  , UI(new Ui::qSlicerMedialABCViewWidget)
  , ClipPlane(vtkSmartPointer<vtkPlane>::New())
{
  this->UI->setupUi(this);
  for (QCheckBox* visible : {this->UI->ArteryLayerVisible, this->UI->CenterlineLayerVisible, this->UI->LVLayerVisible})
    connect(visible, &QCheckBox::toggled, this, [this] { this->applyViewSettings(); });
  for (QSlider* opacity : {this->UI->ArteryLayerOpacity, this->UI->CenterlineLayerOpacity, this->UI->LVLayerOpacity})
    connect(opacity, &QSlider::valueChanged, this, [this] { this->applyViewSettings(); });
  connect(this->UI->ClipLVCheck, &QCheckBox::toggled, this, [this] { this->updateClipping(); });
  connect(this->UI->ClipAxisCombo, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { this->updateClipping(); });
  connect(this->UI->ClipSlider, &QSlider::valueChanged, this, [this] { this->updateClipping(); });
}

qSlicerMedialABCViewWidget::~qSlicerMedialABCViewWidget() = default;

void qSlicerMedialABCViewWidget::setHost(qMedialABCHost* host)
{
  this->Host = host;
}

void qSlicerMedialABCViewWidget::applyViewSettings()
{
  if (!this->Host)
    return;
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  Node* node = scene->GetParameterNode();
  const bool atRisk = node->GetNumberOfNodeReferences(Node::AtRiskModelRole()) == 2;
  auto set = [&](const std::string& id, QCheckBox* visible, QSlider* opacity, bool shown) {
    if (MRMLModel* m = scene->GetModel(id))
    {
      m->display.visibility = shown && visible->isChecked();
      m->display.opacity = opacity->value() / 100.0;
    }
  };
  const Ui::qSlicerMedialABCViewWidget& ui = *this->UI;
  // With obstructions the at-risk models (Fig. 20) stand in for the territory models.
  set(node->GetNodeReferenceID(Node::ArteryTerritoriesModelRole()), ui.ArteryLayerVisible, ui.ArteryLayerOpacity, !atRisk);
  set(node->GetNodeReferenceID(Node::LVTerritoriesModelRole()), ui.LVLayerVisible, ui.LVLayerOpacity, !atRisk);
  set(node->GetNodeReferenceID(Node::CenterlineModelRole()), ui.CenterlineLayerVisible, ui.CenterlineLayerOpacity, true);
  if (atRisk)
  {
    set(node->GetNthNodeReferenceID(Node::AtRiskModelRole(), 0), ui.LVLayerVisible, ui.LVLayerOpacity, true);
    set(node->GetNthNodeReferenceID(Node::AtRiskModelRole(), 1), ui.ArteryLayerVisible, ui.ArteryLayerOpacity, true);
  }
  this->Host->sceneModified();
  this->updateClipping();
}

void qSlicerMedialABCViewWidget::updateClipping()
{
  if (!this->Host)
    return;
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  Node* node = scene->GetParameterNode();
  std::vector<std::string> lvModels{node->GetNodeReferenceID(Node::LVTerritoriesModelRole()),
                                    node->GetNthNodeReferenceID(Node::AtRiskModelRole(), 0),
                                    node->GetNodeReferenceID(Node::LVModelRole())};
  const int axis = this->UI->ClipAxisCombo->currentIndex();
  double bounds[6] = {0, 0, 0, 0, 0, 0};
  for (const std::string& id : lvModels)
    if (const MRMLModel* m = scene->GetModel(id))
      if (m->polyData && m->polyData->GetNumberOfPoints() > 0)
      {
        m->polyData->GetBounds(bounds);
        break;
      }
  const double t = this->UI->ClipSlider->value() / 100.0;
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
      if (this->UI->ClipLVCheck->isChecked())
        actor->GetMapper()->AddClippingPlane(this->ClipPlane);
    }
  this->Host->render();
}
