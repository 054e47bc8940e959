// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer target: ReadSurfaceMesh on every format (the first byte picks the extension), then on
// success stage `check`. Only medialabc::Error may come out; anything else is a finding.
#include "FuzzSupport.h"
#include "MedialABCIO.h"
#include "MeshCheck.h"

#include <vtkCellArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

namespace {

const char* const kExtensions[] = {".stl", ".obj", ".ply", ".off", ".vtk", ".vtp"};
constexpr std::size_t kFormats = sizeof(kExtensions) / sizeof(kExtensions[0]);

/// A closed, outward-facing tetrahedron.
vtkSmartPointer<vtkPolyData> Tetrahedron()
{
  vtkNew<vtkPoints> points;
  for (const auto& p : {std::array<double, 3>{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}})
    points->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : {std::array<vtkIdType, 3>{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})
    polys->InsertNextCell(3, t.data());
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// Writes `body` to dir/name as a seed, prefixed by the byte that selects format `format`.
void Seed(const std::string& dir, const std::string& name, std::size_t format, const std::string& body)
{
  const std::string bytes = char(format) + body;
  medialabc::fuzz::WriteFile(dir + "/" + name, bytes.data(), bytes.size());
}

/// `mesh` with a point array and a field array added.
vtkSmartPointer<vtkPolyData> WithData(vtkSmartPointer<vtkPolyData> mesh)
{
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("Thickness");
  for (int i = 0; i < 4; ++i)
    scalars->InsertNextValue(float(i));
  mesh->GetPointData()->SetScalars(scalars);
  vtkNew<vtkIntArray> field;
  field->SetName("Label");
  field->SetNumberOfComponents(2);
  field->InsertNextTuple2(7, 8);
  mesh->GetFieldData()->AddArray(field);
  return mesh;
}

/// Runs a VTK writer on `mesh` (default: the tetrahedron) into the scratch folder and returns the file's bytes.
template <class Writer>
std::string Written(Writer& writer, const std::string& ext, vtkSmartPointer<vtkPolyData> mesh = Tetrahedron())
{
  const std::string path = medialabc::fuzz::Scratch() + "/seed" + ext;
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  writer->Write();
  return medialabc::fuzz::ReadFile(path);
}

/// One tetrahedron per format and encoding.
void MakeCorpus(const std::string& dir)
{
  for (int binary = 0; binary < 2; ++binary)
  {
    vtkNew<vtkSTLWriter> stl;
    vtkNew<vtkPLYWriter> ply;
    vtkNew<vtkPolyDataWriter> vtk;
    stl->SetFileType(binary ? VTK_BINARY : VTK_ASCII);
    ply->SetFileType(binary ? VTK_BINARY : VTK_ASCII);
    vtk->SetFileType(binary ? VTK_BINARY : VTK_ASCII);
    const std::string suffix = binary ? "-binary" : "-ascii";
    Seed(dir, "tet" + suffix + ".stl", 0, Written(stl, ".stl"));
    Seed(dir, "tet" + suffix + ".ply", 2, Written(ply, ".ply"));
    Seed(dir, "tet" + suffix + ".vtk", 4, Written(vtk, ".vtk"));
  }
  vtkNew<vtkPolyDataWriter> v42; // classic cell layout, with point and field data to skip
  v42->SetFileVersion(vtkPolyDataWriter::VTK_LEGACY_READER_VERSION_4_2);
  Seed(dir, "tet-v42-with-data.vtk", 4, Written(v42, ".vtk", WithData(Tetrahedron())));
  vtkNew<vtkOBJWriter> obj;
  Seed(dir, "tet.obj", 1, Written(obj, ".obj"));
  Seed(dir, "tet.off", 3, "OFF\n4 4 6\n0 0 0\n10 0 0\n0 10 0\n0 0 10\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const std::pair<int, const char*> modes[] = {{vtkXMLWriter::Ascii, "ascii"}, {vtkXMLWriter::Binary, "binary"},
                                               {vtkXMLWriter::Appended, "appended"}};
  for (const auto& [mode, name] : modes)
  {
    vtkNew<vtkXMLPolyDataWriter> vtp;
    vtp->SetDataMode(mode);
    vtp->SetCompressorTypeToNone();
    Seed(dir, std::string("tet-") + name + ".vtp", 5, Written(vtp, ".vtp"));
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
  if (size == 0)
    return 0;
  const std::string path = medialabc::fuzz::Scratch() + "/input" + kExtensions[data[0] % kFormats];
  medialabc::fuzz::WriteFile(path, data + 1, size - 1);
  try
  {
    medialabc::MeshDiagnostics diag;
    medialabc::CheckedSurface(medialabc::ReadSurfaceMesh(path), path, false, diag);
  }
  catch (const medialabc::Error& e)
  {
    medialabc::fuzz::RequireOneLineNaming(e.what(), path);
  }
  return 0;
}
