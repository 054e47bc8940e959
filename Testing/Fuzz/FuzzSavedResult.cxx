// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer target: ReadSavedResult on a result folder made from the input, split at kSplit into
// centerline.vtp and lv_territories.vtu. Only medialabc::Error may come out.
#include "FuzzSupport.h"
#include "ResultReader.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace {

const std::string kSplit = "\n@@lv_territories.vtu@@\n";

/// An int array `name` with the given values.
vtkNew<vtkIntArray> Ints(const char* name, std::initializer_list<int> values)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  for (int v : values)
    a->InsertNextValue(v);
  return a;
}

/// A centerline of one artery: segment 0 = nodes 0-1-2, segment 1 = nodes 1-3.
vtkNew<vtkPolyData> Centerline()
{
  vtkNew<vtkPoints> points;
  for (const auto& p : {std::array<double, 3>{0, 0, 0}, {0, 0, 5}, {0, 0, 10}, {3, 0, 6}})
    points->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell({0, 1, 2});
  lines->InsertNextCell({1, 3});
  vtkNew<vtkPolyData> cl;
  cl->SetPoints(points);
  cl->SetLines(lines);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("Radius");
  for (double r : {2.0, 1.8, 1.5, 1.0})
    radius->InsertNextValue(r);
  cl->GetPointData()->AddArray(radius);
  cl->GetPointData()->AddArray(Ints("NodeId", {0, 1, 2, 3}));
  cl->GetCellData()->AddArray(Ints("SegmentId", {0, 1}));
  cl->GetCellData()->AddArray(Ints("ArteryId", {0, 0}));
  return cl;
}

/// Two tets of the LV, assigned to nodes 2 and 3.
vtkNew<vtkUnstructuredGrid> Territories()
{
  vtkNew<vtkPoints> points;
  for (const auto& p : {std::array<double, 3>{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}, {10, 10, 10}})
    points->InsertNextPoint(p.data());
  vtkNew<vtkUnstructuredGrid> lv;
  lv->SetPoints(points);
  for (const auto& t : {std::array<vtkIdType, 4>{0, 1, 2, 3}, {1, 2, 3, 4}})
    lv->InsertNextCell(VTK_TETRA, 4, t.data());
  lv->GetCellData()->AddArray(Ints("NodeId", {2, 3}));
  lv->GetCellData()->AddArray(Ints("ArteryId", {0, 0}));
  return lv;
}

/// Writes `data` with an XML writer in `mode` (appended data raw, as ResultWriter writes it),
/// zlib-compressed or not, to the scratch folder and returns the bytes.
template <class Writer, class Data>
std::string Written(Data data, int mode, bool zlib, const std::string& name)
{
  const std::string path = medialabc::fuzz::Scratch() + "/" + name;
  vtkNew<Writer> writer;
  writer->SetInputData(data);
  writer->SetDataMode(mode);
  writer->EncodeAppendedDataOff();
  if (zlib)
    writer->SetCompressorTypeToZLib();
  else
    writer->SetCompressorTypeToNone();
  writer->SetFileName(path.c_str());
  writer->Write();
  return medialabc::fuzz::ReadFile(path);
}

/// The phantom-like result folder in ASCII, binary and appended raw XML (the last also compressed,
/// as `medialabc run` writes it).
void MakeCorpus(const std::string& dir)
{
  struct Form
  {
    int mode;
    bool zlib;
    const char* name;
  };
  for (const Form& f : {Form{vtkXMLWriter::Ascii, false, "ascii"}, Form{vtkXMLWriter::Binary, false, "binary"},
                        Form{vtkXMLWriter::Appended, false, "appended"}, Form{vtkXMLWriter::Appended, true, "appended-zlib"}})
  {
    const std::string bytes = Written<vtkXMLPolyDataWriter>(Centerline().Get(), f.mode, f.zlib, "centerline.vtp") + kSplit +
                              Written<vtkXMLUnstructuredGridWriter>(Territories().Get(), f.mode, f.zlib, "lv_territories.vtu");
    medialabc::fuzz::WriteFile(dir + "/result-" + f.name, bytes.data(), bytes.size());
  }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv)
{
  medialabc::fuzz::HandleMakeCorpus(*argc, *argv, MakeCorpus);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = std::min(input.find(kSplit), size);
  const std::string dir = medialabc::fuzz::Scratch();
  medialabc::fuzz::WriteFile(dir + "/centerline.vtp", input.data(), split);
  const std::string lv = split < size ? input.substr(split + kSplit.size()) : std::string();
  medialabc::fuzz::WriteFile(dir + "/lv_territories.vtu", lv.data(), lv.size());
  try
  {
    medialabc::ReadSavedResult(dir);
  }
  catch (const medialabc::Error& e)
  {
    medialabc::fuzz::RequireOneLineNaming(e.what(), dir);
  }
  return 0;
}
