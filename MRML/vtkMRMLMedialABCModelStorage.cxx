// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCModelStorage.h"

#include "QuietVtkWarnings.h"
#include "TaggedWriter.h"
#include "XmlGuard.h"

#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

namespace medialabc::mrml {

void WriteModelFile(const MRMLModel& model, const std::string& path)
{
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(model.polyData);
  vtkNew<vtkFieldData> fields; // a fresh field-data object, so that the tag is not added to the caller's data
  fields->DeepCopy(model.polyData->GetFieldData());
  fields->RemoveArray("SPACE");
  copy->SetFieldData(fields);
  WritePolyData(copy, path, model.coordinateSystem);
}

MRMLModel ReadModelFile(const std::string& path, const std::string& defaultSpace)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(path + ": no such file (referenced by the scene)");
  MRMLModel m;
  {
    const QuietVtkWarnings quiet;
    vtkNew<vtkXMLPolyDataReader> reader;
    if (!reader->CanReadFile(path.c_str()))
      throw Error(path + ": not a VTK XML PolyData file");
    ReadXmlFile(reader, path, "VTP model");
    m.polyData = vtkSmartPointer<vtkPolyData>::New();
    m.polyData->ShallowCopy(reader->GetOutput());
  }
  auto* space = vtkStringArray::SafeDownCast(m.polyData->GetFieldData()->GetAbstractArray("SPACE"));
  m.coordinateSystem = space && space->GetNumberOfValues() > 0 ? space->GetValue(0) : defaultSpace;
  if (m.coordinateSystem != "LPS" && m.coordinateSystem != "RAS")
    throw Error(path + ": SPACE must be LPS or RAS, got '" + m.coordinateSystem + "'");
  m.polyData->GetFieldData()->RemoveArray("SPACE");
  return m;
}

} // namespace medialabc::mrml
