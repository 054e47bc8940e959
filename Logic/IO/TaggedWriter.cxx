// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/TaggedWriter.h"

#include "Types.h"

#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace medialabc {
namespace {

/// Tags `data` with its frame and writes it with the XML writer W: appended raw binary (base64 would
/// add a third to the size and the time), zlib at its fastest level (level 5 took twice as long to
/// write the sample's results for 3 % less disk).
template <typename W>
void WriteTagged(vtkDataObject* data, const std::string& path, const std::string& space)
{
  vtkNew<vtkStringArray> tag;
  tag->SetName("SPACE");
  tag->InsertNextValue(space);
  data->GetFieldData()->AddArray(tag);
  vtkNew<W> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);
  writer->EncodeAppendedDataOff();
  if (writer->Write() != 1)
    throw Error(path + ": could not be written");
}

} // namespace

void WritePolyData(vtkPolyData* polyData, const std::string& path, const std::string& space)
{
  WriteTagged<vtkXMLPolyDataWriter>(polyData, path, space);
}

void WriteUnstructuredGrid(vtkUnstructuredGrid* grid, const std::string& path, const std::string& space)
{
  WriteTagged<vtkXMLUnstructuredGridWriter>(grid, path, space);
}

} // namespace medialabc
