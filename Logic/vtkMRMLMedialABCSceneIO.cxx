// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCSceneIO.h"

#include "Guarded.h"
#include "OutputFolder.h"
#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkMRMLMedialABCScene.h"
#include "vtkSlicerMedialABCLogic.h"

#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>


vtkStandardNewMacro(vtkMRMLMedialABCSceneIO);

void vtkMRMLMedialABCSceneIO::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastErrorMessage: " << this->LastErrorMessage << "\n";
}

using namespace medialabc;

bool vtkMRMLMedialABCSceneIO::Save(vtkSlicerMedialABCLogic* logic, vtkPoints* obstructions, const char* dir)
{
  return this->Save(logic, obstructions, dir, false);
}

bool vtkMRMLMedialABCSceneIO::Save(vtkSlicerMedialABCLogic* logic, vtkPoints* obstructions, const char* dir, bool force)
{
  return Guarded(this->LastErrorMessage, [&] {
    if (!logic || !dir || !*dir)
      throw Error("scene: no logic or no folder given");
    if (!logic->HasResults())
      throw Error(std::string(dir) + ": nothing to save yet: run the logic (Update) first");
    const HeartPipeline& heart = logic->GetPipeline();
    RunInputs inputs;
    for (int a = 0; a < heart.ArteryCount(); ++a)
    {
      const ArteryPipeline& artery = heart.Artery(a);
      inputs.arteries.push_back({artery.Name(), artery.File(), artery.Input(), artery.Parameters().rootPoints});
    }
    inputs.common = heart.Artery(0).Parameters();
    inputs.common.rootPoints.clear();
    inputs.heart = heart.Parameters();
    if (heart.HasLV())
    {
      inputs.hasLV = true;
      inputs.lvFile = heart.LVFile();
      inputs.lv = heart.LVInput();
    }
    for (vtkIdType i = 0; obstructions && i < obstructions->GetNumberOfPoints(); ++i)
    {
      Vec3 p;
      obstructions->GetPoint(i, p.data());
      inputs.obstructions.push_back(p);
    }
    if (!inputs.obstructions.empty() && !inputs.hasLV)
      throw Error(std::string(dir) + ": obstructions need an LV");
    vtkNew<vtkMRMLMedialABCScene> scene;
    SetSceneInputs(scene, inputs);
    SetSceneResults(scene, heart, inputs.obstructions);
    WriteOutputFolder(dir, "medialabc scene", [&](const std::string& tmp) { scene->Write(tmp); },
                      OutputPolicy{force, heart.InputFiles(), {}});
  });
}

bool vtkMRMLMedialABCSceneIO::Load(const char* dir, vtkSlicerMedialABCLogic* logic, vtkPoints* obstructions)
{
  return Guarded(this->LastErrorMessage, [&] {
    if (!logic || !dir || !*dir)
      throw Error("scene: no logic or no folder given");
    if (logic->GetNumberOfArteries() > 0)
      throw Error(std::string(dir) + ": the logic already holds arteries: load a scene into a new one");
    vtkNew<vtkMRMLMedialABCScene> scene;
    scene->Read(dir);
    const RunInputs inputs = GetSceneInputs(scene);
    auto check = [&](bool ok) {
      if (!ok)
        throw Error(logic->GetLastErrorMessage());
    };
    for (const RunInputs::Artery& a : inputs.arteries)
    {
      const int k = logic->AddArtery(a.mesh, a.name, "LPS");
      for (const Vec3& r : a.roots)
        check(logic->AddRootPoint(k, r[0], r[1], r[2]));
    }
    if (inputs.hasLV)
      logic->SetLVSurface(inputs.lv, inputs.lvName, "LPS");
    logic->SetParameters(inputs.common, inputs.heart);
    if (obstructions)
    {
      obstructions->Reset();
      for (const Vec3& o : inputs.obstructions)
        obstructions->InsertNextPoint(o.data());
    }
  });
}
