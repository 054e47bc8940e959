// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/VtpReader.h"

#include "IO/FromPolyData.h"
#include "IO/XmlGuard.h"

#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

namespace medialabc::io {

SurfaceMesh ReadVtp(const std::string& path, std::optional<Frame>* tag)
{
  vtkNew<vtkXMLPolyDataReader> xml;
  if (!xml->CanReadFile(path.c_str()))
    throw Error(path + ": not a VTK XML PolyData file");
  ReadXmlFile(xml, path, "VTP mesh");
  if (auto* space = vtkStringArray::SafeDownCast(xml->GetOutput()->GetFieldData()->GetAbstractArray("SPACE"));
      tag && space && space->GetNumberOfValues() > 0)
    *tag = HeaderTag("SPACE=" + space->GetValue(0));
  return FromPolyData(xml->GetOutput(), path);
}

} // namespace medialabc::io
