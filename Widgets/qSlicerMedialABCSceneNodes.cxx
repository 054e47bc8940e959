// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qSlicerMedialABCSceneNodes.h"

#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkMRMLMedialABCScene.h"

#include <vtkTable.h>
#include <vtkVariant.h>

#include <QTextStream>

#include <set>

using namespace medialabc;
using Node = vtkMRMLMedialABCParameterNode;

namespace qSlicerMedialABCSceneNodes {

namespace {

const char* kSplitPointsName = "MedialABC split points";
const char* kObstructionsName = "Obstructions";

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

} // namespace

std::vector<std::string> InputModelIDs(vtkMRMLMedialABCScene* scene)
{
  Node* node = scene->GetParameterNode();
  std::set<std::string> outputs;
  for (const char* role : {Node::CenterlineModelRole(), Node::ArteryTerritoriesModelRole(), Node::LVTerritoriesModelRole(),
                           Node::AtRiskModelRole()})
    for (int n = 0; n < node->GetNumberOfNodeReferences(role); ++n)
      outputs.insert(node->GetNthNodeReferenceID(role, n));
  std::vector<std::string> ids;
  for (const MRMLModel& m : scene->GetModels())
    if (!outputs.count(m.id))
      ids.push_back(m.id);
  return ids;
}

std::string AddRootsNode(vtkMRMLMedialABCScene* scene, const std::string& modelID)
{
  const MRMLModel* model = scene->GetModel(modelID);
  MRMLMarkups roots = MarkupsFromPoints({}, (model ? model->name : modelID) + " roots", (model ? model->name : modelID) + "-root");
  roots.display.color = {1.0, 0.85, 0.0};
  return scene->AddMarkups(std::move(roots));
}

std::string ObstructionsNode(vtkMRMLMedialABCScene* scene, bool create)
{
  Node* node = scene->GetParameterNode();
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

std::string SplitPointsNode(vtkMRMLMedialABCScene* scene, bool create)
{
  for (const MRMLMarkups& m : scene->GetMarkupsNodes())
    if (m.name == kSplitPointsName)
      return m.id;
  if (!create)
    return {};
  MRMLMarkups s = MarkupsFromPoints({}, kSplitPointsName, "split");
  s.display.color = {0.1, 0.9, 0.9};
  return scene->AddMarkups(std::move(s));
}

void SetMarkupsPoints(MRMLMarkups& markups, const std::vector<Vec3>& points, const std::string& label)
{
  MRMLMarkups replaced = MarkupsFromPoints(points, markups.name, label);
  markups.points = replaced.points;
  markups.labels = replaced.labels;
  markups.coordinateSystem = replaced.coordinateSystem;
}

QString ReportTables(vtkMRMLMedialABCScene* scene)
{
  Node* node = scene->GetParameterNode();
  QString text;
  for (const char* role : {Node::SegmentTableRole(), Node::AtRiskTableRole()})
    if (const MRMLTable* t = scene->GetTable(node->GetNodeReferenceID(role)))
      if (t->table)
        text += TableAsTSV(*t);
  return text;
}

} // namespace qSlicerMedialABCSceneNodes
