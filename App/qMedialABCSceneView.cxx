// SPDX-License-Identifier: AGPL-3.0-or-later
#include "qMedialABCSceneView.h"

#include "vtkMRMLMedialABCScene.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <set>

using namespace medialabc;

struct qMedialABCSceneView::Item
{
  vtkSmartPointer<vtkActor> actor;
  vtkSmartPointer<vtkPolyDataMapper> modelMapper;  // models
  vtkSmartPointer<vtkGlyph3DMapper> glyphMapper;   // markups
  vtkSmartPointer<vtkPolyData> markupPoints;
  vtkPolyData* polyData = nullptr;                 // the model's data last drawn
  std::string colorNodeID;
};

namespace {

vtkSmartPointer<vtkLookupTable> LookupTable(const MRMLColorTable& colors)
{
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  const int n = std::max(colors.NumberOfColors(), 1);
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i)
    lut->SetTableValue(i, 0.5, 0.5, 0.5, 1.0);
  for (const MRMLColorTable::Entry& e : colors.entries)
    lut->SetTableValue(e.index, e.rgba[0] / 255.0, e.rgba[1] / 255.0, e.rgba[2] / 255.0, e.rgba[3] / 255.0);
  lut->SetTableRange(0, n - 1);
  return lut;
}

void ApplyDisplay(vtkActor* actor, const MRMLDisplay& d)
{
  actor->SetVisibility(d.visibility);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(d.color[0], d.color[1], d.color[2]);
  p->SetOpacity(d.opacity);
  p->SetLineWidth(float(d.lineWidth));
  p->SetSpecular(0.2);
  p->SetSpecularPower(20);
}

void SetFrame(vtkActor* actor, const std::string& coordinateSystem)
{
  if (coordinateSystem == "RAS") // drawn in LPS, the frame of the core and of every output
  {
    vtkNew<vtkMatrix4x4> flip;
    flip->SetElement(0, 0, -1);
    flip->SetElement(1, 1, -1);
    actor->SetUserMatrix(flip);
  }
  else
    actor->SetUserMatrix(nullptr);
}

} // namespace

qMedialABCSceneView::qMedialABCSceneView(vtkRenderer* renderer)
  : Renderer(renderer)
{
}

qMedialABCSceneView::~qMedialABCSceneView()
{
  for (auto& [id, item] : this->Items)
    this->Renderer->RemoveActor(item.actor);
}

void qMedialABCSceneView::update(vtkMRMLMedialABCScene* scene)
{
  std::set<std::string> present;
  for (const MRMLModel& m : scene->GetModels())
  {
    if (!m.polyData)
      continue;
    present.insert(m.id);
    Item& item = this->Items[m.id];
    if (!item.actor)
    {
      item.actor = vtkSmartPointer<vtkActor>::New();
      item.modelMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      item.actor->SetMapper(item.modelMapper);
      this->Renderer->AddActor(item.actor);
    }
    if (item.polyData != m.polyData.Get())
    {
      item.modelMapper->SetInputData(m.polyData);
      item.polyData = m.polyData;
    }
    ApplyDisplay(item.actor, m.display);
    SetFrame(item.actor, m.coordinateSystem);
    vtkPolyDataMapper* mapper = item.modelMapper;
    const MRMLColorTable* colors = m.display.colorNodeID.empty() ? nullptr : scene->GetColorTable(m.display.colorNodeID);
    const bool cell = m.display.activeAttributeLocation == "cell";
    vtkDataArray* scalars = cell ? m.polyData->GetCellData()->GetArray(m.display.activeScalarName.c_str())
                                 : m.polyData->GetPointData()->GetArray(m.display.activeScalarName.c_str());
    if (m.display.scalarVisibility && scalars)
    {
      mapper->ScalarVisibilityOn();
      mapper->SetScalarModeToUseCellFieldData();
      if (!cell)
        mapper->SetScalarModeToUsePointFieldData();
      mapper->SelectColorArray(m.display.activeScalarName.c_str());
      mapper->SetColorModeToMapScalars();
      if (colors)
      {
        if (item.colorNodeID != colors->id || !mapper->GetLookupTable() ||
            vtkLookupTable::SafeDownCast(mapper->GetLookupTable())->GetNumberOfTableValues() != colors->NumberOfColors())
          mapper->SetLookupTable(LookupTable(*colors));
        item.colorNodeID = colors->id;
        mapper->SetScalarRange(0, std::max(colors->NumberOfColors() - 1, 1));
        mapper->UseLookupTableScalarRangeOff();
      }
      else
        mapper->SetScalarRange(scalars->GetRange());
      mapper->InterpolateScalarsBeforeMappingOff();
    }
    else
      mapper->ScalarVisibilityOff();
  }
  for (const MRMLMarkups& m : scene->GetMarkupsNodes())
  {
    present.insert(m.id);
    Item& item = this->Items[m.id];
    if (!item.actor)
    {
      item.actor = vtkSmartPointer<vtkActor>::New();
      item.glyphMapper = vtkSmartPointer<vtkGlyph3DMapper>::New();
      vtkNew<vtkSphereSource> sphere;
      sphere->SetThetaResolution(24);
      sphere->SetPhiResolution(16);
      item.glyphMapper->SetSourceConnection(sphere->GetOutputPort());
      item.glyphMapper->ScalingOn();
      item.glyphMapper->SetScaleModeToNoDataScaling();
      item.markupPoints = vtkSmartPointer<vtkPolyData>::New();
      item.glyphMapper->SetInputData(item.markupPoints);
      item.actor->SetMapper(item.glyphMapper);
      item.actor->PickableOff(); // a click on a markup picks the surface behind it
      this->Renderer->AddActor(item.actor);
    }
    vtkNew<vtkPoints> points;
    for (const Vec3& p : m.points)
      points->InsertNextPoint(p[0], p[1], p[2]);
    item.markupPoints->SetPoints(points);
    vtkNew<vtkCellArray> verts;
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
      verts->InsertNextCell(1, &i);
    item.markupPoints->SetVerts(verts);
    item.markupPoints->Modified();
    item.glyphMapper->SetScaleFactor(m.glyphScale); // sphere diameter, mm
    ApplyDisplay(item.actor, m.display);
    item.actor->GetProperty()->SetAmbient(0.3);
    SetFrame(item.actor, m.coordinateSystem);
  }
  for (auto it = this->Items.begin(); it != this->Items.end();)
    if (!present.count(it->first))
    {
      this->Renderer->RemoveActor(it->second.actor);
      it = this->Items.erase(it);
    }
    else
      ++it;
}

vtkActor* qMedialABCSceneView::actor(const std::string& nodeID) const
{
  const auto it = this->Items.find(nodeID);
  return it == this->Items.end() ? nullptr : it->second.actor.Get();
}

std::string qMedialABCSceneView::nodeID(vtkActor* actor) const
{
  for (const auto& [id, item] : this->Items)
    if (item.actor == actor)
      return id;
  return {};
}
