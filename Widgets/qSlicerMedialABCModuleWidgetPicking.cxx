// SPDX-License-Identifier: AGPL-3.0-or-later
// qSlicerMedialABCModuleWidget: clicks in the 3D view (roots, split points, obstructions) and the
// obstruction list they and the Obstructions section edit, written to the scene's markups.
#include "qSlicerMedialABCModuleWidget.h"
#include "ui_qSlicerMedialABCModuleWidget.h"

#include "qSlicerMedialABCModule.h"
#include "qSlicerMedialABCPipelineRunner.h"
#include "qSlicerMedialABCSceneNodes.h"
#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkMRMLMedialABCScene.h"

#include <QString>

#include <vector>

using namespace medialabc;
using namespace qSlicerMedialABCSceneNodes;
using Node = vtkMRMLMedialABCParameterNode;

// --- obstructions -----------------------------------------------------------------------------------------

void qSlicerMedialABCModuleWidget::setObstructions(const std::vector<Vec3>& points, const QString& what)
{
  MRMLMarkups* m = this->Host->scene()->GetMarkups(ObstructionsNode(this->Host->scene(), true));
  const std::vector<Vec3> previous = PointsFromMarkups(*m);
  SetMarkupsPoints(*m, points, "obstruction");
  const QString error = this->publishResults();
  if (!error.isEmpty() && this->Runner->hasResults())
  {
    SetMarkupsPoints(*m, previous, "obstruction"); // the earlier answer stays on screen
    this->publishResults();
    this->UI->ObstructionsSection->setMessage(QString("not %1: %2").arg(what, error));
    this->Host->showStatusMessage(QString("MedialABC: obstruction not %1: %2").arg(what, error));
  }
  this->Host->sceneModified();
}

bool qSlicerMedialABCModuleWidget::canPlaceObstructions()
{
  if (this->Runner->hasResults())
    return true;
  const QString why = this->Runner->isBusy() ? "wait for the run to finish" : "run first (Apply)";
  this->UI->ObstructionsSection->setMessage("obstructions are checked against the results: " + why);
  this->Host->showStatusMessage("MedialABC: obstruction not placed: " + why);
  return false;
}

void qSlicerMedialABCModuleWidget::addObstruction(const Vec3& p)
{
  if (!this->canPlaceObstructions())
    return;
  const std::string id = ObstructionsNode(this->Host->scene(), false);
  std::vector<Vec3> points = id.empty() ? std::vector<Vec3>{} : PointsFromMarkups(*this->Host->scene()->GetMarkups(id));
  points.push_back(p);
  this->setObstructions(points, "added");
}

void qSlicerMedialABCModuleWidget::removeSelectedObstruction()
{
  const std::string id = ObstructionsNode(this->Host->scene(), false);
  const int row = this->UI->ObstructionsSection->currentRow();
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
  const std::string id = ObstructionsNode(this->Host->scene(), false);
  MRMLMarkups* m = id.empty() ? nullptr : this->Host->scene()->GetMarkups(id);
  if (!m || row >= int(m->points.size()))
    return;
  double v = 0;
  const bool ok = this->UI->ObstructionsSection->cellValue(row, column, &v);
  if (!ok || !this->canPlaceObstructions())
  {
    this->UI->ObstructionsSection->updateGUIFromMRML();
    return;
  }
  std::vector<Vec3> points = PointsFromMarkups(*m);
  points[row][column - 1] = v;
  this->setObstructions(points, "moved");
}

// --- picking ----------------------------------------------------------------------------------------------

void qSlicerMedialABCModuleWidget::setPickMode(PickMode mode)
{
  this->Picking = mode;
  this->UI->InputsSection->setPlaceRootChecked(mode == PickMode::Root);
  this->UI->ObstructionsSection->setPlaceChecked(mode == PickMode::Obstruction);
  this->UI->SegmentsSection->setSplitPointChecked(mode == PickMode::SplitPoint);
  this->UI->ObstructionsSection->setMoveChecked(mode == PickMode::MoveObstruction);
  QString hint;
  switch (mode)
  {
    case PickMode::None: return;
    case PickMode::Root: hint = "click the ostium of the artery"; break;
    case PickMode::Obstruction: hint = "click on an artery to obstruct it"; break;
    case PickMode::SplitPoint: hint = "click on an artery to split its axis there"; break;
    case PickMode::MoveObstruction: hint = "click the new place of the selected obstruction on an artery"; break;
  }
  this->Host->showStatusMessage(QString("MedialABC: %1 (left click; drag still rotates)").arg(hint));
}

void qSlicerMedialABCModuleWidget::onPick(const double point[3], const std::string& nodeID)
{
  const Vec3 p{point[0], point[1], point[2]};
  Node* node = this->parameterNode();
  vtkMRMLMedialABCScene* scene = this->Host->scene();
  if (this->Picking == PickMode::Root)
  {
    const std::string artery = this->UI->InputsSection->currentRootArtery();
    if (artery.empty())
      return;
    this->setFirstRoot(artery, p);
    this->setPickMode(PickMode::None);
    this->Host->sceneModified();
    this->updateGUIFromMRML();
    this->requestRun();
  }
  else if (this->Picking == PickMode::Obstruction || this->Picking == PickMode::MoveObstruction)
  {
    const bool onArtery = nodeID == node->GetNodeReferenceID(Node::ArteryTerritoriesModelRole()) ||
                          nodeID == node->GetNthNodeReferenceID(Node::AtRiskModelRole(), 1) ||
                          nodeID == node->GetNodeReferenceID(Node::CenterlineModelRole());
    if (!onArtery)
    {
      this->Host->showStatusMessage("MedialABC: an obstruction goes on an artery (computed arteries only)");
      return;
    }
    if (this->Picking == PickMode::Obstruction)
    {
      this->addObstruction(p);
      return;
    }
    const std::string id = ObstructionsNode(this->Host->scene(), false);
    const int row = this->UI->ObstructionsSection->currentRow();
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
    this->UI->ObstructionsSection->selectRow(row);
  }
  else if (this->Picking == PickMode::SplitPoint)
  {
    MRMLMarkups* split = scene->GetMarkups(SplitPointsNode(this->Host->scene(), true));
    std::vector<Vec3> points = PointsFromMarkups(*split);
    points.push_back(p);
    SetMarkupsPoints(*split, points, "split");
    this->Host->sceneModified();
    this->requestRun();
  }
}

void qSlicerMedialABCModuleWidget::onRootSpinBoxChanged()
{
  if (this->Updating)
    return;
  const std::string artery = this->UI->InputsSection->currentRootArtery();
  if (artery.empty())
    return;
  this->setFirstRoot(artery, this->UI->InputsSection->root());
  this->Host->sceneModified();
  this->requestRun();
}
