// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCScene.h"

#include "vtkMRMLMedialABCSceneStorage.h"

#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <algorithm>
#include <set>

vtkStandardNewMacro(vtkMRMLMedialABCScene);

using namespace medialabc;

vtkMRMLMedialABCScene::vtkMRMLMedialABCScene() { this->Clear(); }

vtkMRMLMedialABCScene::~vtkMRMLMedialABCScene() = default;

void vtkMRMLMedialABCScene::Clear()
{
  this->ParameterNode = vtkSmartPointer<vtkMRMLMedialABCParameterNode>::New();
  this->ParameterNode->SetID("vtkMRMLScriptedModuleNode1");
  this->Models.clear();
  this->Markups.clear();
  this->Tables.clear();
  this->ColorTables.clear();
  this->Modified();
}

std::string vtkMRMLMedialABCScene::NextID(const std::string& className) const
{
  std::set<std::string> used;
  for (const auto& m : this->Models)
    used.insert(m.id);
  for (const auto& m : this->Markups)
    used.insert(m.id);
  for (const auto& t : this->Tables)
    used.insert(t.id);
  for (const auto& c : this->ColorTables)
    used.insert(c.id);
  for (int k = 1;; ++k)
    if (!used.count(className + std::to_string(k)))
      return className + std::to_string(k);
}

namespace {

template <typename Node>
std::string AddOrReplace(std::vector<Node>& nodes, Node node)
{
  for (Node& n : nodes)
    if (n.id == node.id)
    {
      n = std::move(node);
      return n.id;
    }
  nodes.push_back(std::move(node));
  return nodes.back().id;
}

template <typename Node>
Node* Find(std::vector<Node>& nodes, const std::string& id)
{
  for (Node& n : nodes)
    if (n.id == id)
      return &n;
  return nullptr;
}

template <typename Node>
bool Erase(std::vector<Node>& nodes, const std::string& id)
{
  const auto it = std::find_if(nodes.begin(), nodes.end(), [&](const Node& n) { return n.id == id; });
  if (it == nodes.end())
    return false;
  nodes.erase(it);
  return true;
}

} // namespace

std::string vtkMRMLMedialABCScene::AddModel(MRMLModel model)
{
  if (model.id.empty())
    model.id = this->NextID("vtkMRMLModelNode");
  this->Modified();
  return AddOrReplace(this->Models, std::move(model));
}

std::string vtkMRMLMedialABCScene::AddMarkups(MRMLMarkups markups)
{
  if (markups.id.empty())
    markups.id = this->NextID("vtkMRMLMarkupsFiducialNode");
  this->Modified();
  return AddOrReplace(this->Markups, std::move(markups));
}

std::string vtkMRMLMedialABCScene::AddTable(MRMLTable table)
{
  if (table.id.empty())
    table.id = this->NextID("vtkMRMLTableNode");
  this->Modified();
  return AddOrReplace(this->Tables, std::move(table));
}

std::string vtkMRMLMedialABCScene::AddColorTable(MRMLColorTable colorTable)
{
  if (colorTable.id.empty())
    colorTable.id = this->NextID("vtkMRMLColorTableNode");
  this->Modified();
  return AddOrReplace(this->ColorTables, std::move(colorTable));
}

bool vtkMRMLMedialABCScene::RemoveNode(const std::string& id)
{
  const bool removed =
    Erase(this->Models, id) || Erase(this->Markups, id) || Erase(this->Tables, id) || Erase(this->ColorTables, id);
  if (removed)
    this->Modified();
  return removed;
}

MRMLModel* vtkMRMLMedialABCScene::GetModel(const std::string& id) { return Find(this->Models, id); }
MRMLMarkups* vtkMRMLMedialABCScene::GetMarkups(const std::string& id) { return Find(this->Markups, id); }
MRMLTable* vtkMRMLMedialABCScene::GetTable(const std::string& id) { return Find(this->Tables, id); }
MRMLColorTable* vtkMRMLMedialABCScene::GetColorTable(const std::string& id) { return Find(this->ColorTables, id); }

void vtkMRMLMedialABCScene::Write(const std::string& dir) const
{
  // This order is the file's: it decides the elements' order and which of two nodes named alike gets NAME_1.
  mrml::SceneWriter writer(dir);
  for (const MRMLColorTable& c : this->ColorTables)
    writer.Add(c);
  for (const MRMLModel& m : this->Models)
    writer.Add(m);
  for (const MRMLMarkups& m : this->Markups)
    writer.Add(m);
  for (const MRMLTable& t : this->Tables)
    writer.Add(t);
  writer.Commit(this->ParameterNode);
}

void vtkMRMLMedialABCScene::Read(const std::string& path)
{
  // Into a fresh scene first: a scene that fails to load leaves this one as it was.
  vtkNew<vtkMRMLMedialABCScene> loaded;
  loaded->ReadReplacing(path);
  this->ParameterNode = loaded->ParameterNode;
  this->Models = std::move(loaded->Models);
  this->Markups = std::move(loaded->Markups);
  this->Tables = std::move(loaded->Tables);
  this->ColorTables = std::move(loaded->ColorTables);
}

void vtkMRMLMedialABCScene::ReadReplacing(const std::string& path)
{
  this->Clear();
  mrml::SceneNodes nodes = mrml::ReadScene(path, this->ParameterNode);
  this->Models = std::move(nodes.models);
  this->Markups = std::move(nodes.markups);
  this->Tables = std::move(nodes.tables);
  this->ColorTables = std::move(nodes.colorTables);
  this->Modified();
}

void vtkMRMLMedialABCScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const MRMLModel& m : this->Models)
    os << indent << "Model " << m.id << " '" << m.name << "': " << (m.polyData ? m.polyData->GetNumberOfPoints() : 0)
       << " points, " << (m.polyData ? m.polyData->GetNumberOfCells() : 0) << " cells, " << m.coordinateSystem << "\n";
  for (const MRMLMarkups& m : this->Markups)
    os << indent << "MarkupsFiducial " << m.id << " '" << m.name << "': " << m.points.size() << " points, "
       << m.coordinateSystem << "\n";
  for (const MRMLTable& t : this->Tables)
    os << indent << "Table " << t.id << " '" << t.name << "': " << t.table->GetNumberOfRows() << " rows\n";
  for (const MRMLColorTable& c : this->ColorTables)
    os << indent << "ColorTable " << c.id << " '" << c.name << "': " << c.NumberOfColors() << " colours\n";
  this->ParameterNode->PrintSelf(os, indent.GetNextIndent());
}
