// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer target: vtkMRMLMedialABCScene::Read on a valid scene folder in which one file -- chosen by
// the input's first byte among Scene.mrml and the Data/ files (markups JSON, table TSV and schema,
// colour table, model VTP) -- is replaced by the rest of the input. Only medialabc::Error may come out.
#include "FuzzSupport.h"
#include "vtkMRMLMedialABCScene.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <algorithm>
#include <system_error>

namespace {

namespace fs = std::filesystem;

/// A scene of every node kind the module writes: a model, a markups list, a table, a colour table,
/// and the parameter node referring to them.
void WriteTemplateScene(const std::string& dir)
{
  vtkNew<vtkMRMLMedialABCScene> scene;
  medialabc::MRMLModel model;
  model.name = "artery";
  model.polyData = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (const auto& p : {std::array<double, 3>{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}})
    points->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : {std::array<vtkIdType, 3>{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})
    polys->InsertNextCell(3, t.data());
  model.polyData->SetPoints(points);
  model.polyData->SetPolys(polys);
  const std::string modelID = scene->AddModel(model);

  medialabc::MRMLMarkups markups;
  markups.name = "roots";
  markups.points = {{1, 2, 3}, {4, 5, 6}};
  markups.labels = {"root-1", "root-2"};
  const std::string markupsID = scene->AddMarkups(markups);

  medialabc::MRMLTable table;
  table.name = "segments";
  table.table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkIntArray> id;
  id->SetName("SegmentId");
  vtkNew<vtkDoubleArray> length;
  length->SetName("Length_mm");
  for (int r = 0; r < 3; ++r)
  {
    id->InsertNextValue(r);
    length->InsertNextValue(10.5 * r);
  }
  table.table->AddColumn(id);
  table.table->AddColumn(length);
  table.columns = {{"SegmentId", "", "segment"}, {"Length_mm", "mm", "length"}};
  scene->AddTable(table);

  medialabc::MRMLColorTable colors;
  colors.name = "segment colours";
  colors.entries = {{0, "segment 0", {255, 0, 0, 255}}, {1, "segment 1", {0, 255, 0, 255}}};
  scene->AddColorTable(colors);

  scene->GetParameterNode()->AddNodeReferenceID("arteryModel", modelID);
  scene->GetParameterNode()->AddNodeReferenceID("arteryRoots", markupsID);
  scene->Write(dir);
}

/// Scene.mrml, then the Data/ files in name order: what the first input byte chooses among.
std::vector<std::string> SceneFiles(const std::string& dir)
{
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir + "/Data"))
    files.push_back("Data/" + e.path().filename().string());
  std::sort(files.begin(), files.end());
  files.insert(files.begin(), "Scene.mrml");
  return files;
}

const std::string& TemplateDir()
{
  static const std::string dir = [] {
    const std::string d = medialabc::fuzz::Scratch() + "/template";
    fs::create_directories(d);
    WriteTemplateScene(d);
    return d;
  }();
  return dir;
}

/// One seed per file: the selector byte and the file's valid content.
void MakeCorpus(const std::string& corpus)
{
  const std::vector<std::string> files = SceneFiles(TemplateDir());
  for (std::size_t k = 0; k < files.size(); ++k)
  {
    const std::string bytes = char(k) + medialabc::fuzz::ReadFile(TemplateDir() + "/" + files[k]);
    std::string name = files[k];
    std::replace(name.begin(), name.end(), '/', '-');
    medialabc::fuzz::WriteFile(corpus + "/" + name, bytes.data(), bytes.size());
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
  static const std::vector<std::string> files = SceneFiles(TemplateDir());
  const std::string dir = medialabc::fuzz::Scratch() + "/scene";
  // The copy again when a signal (libFuzzer's timers) interrupts it: the harness's own I/O, not the reader's.
  for (int attempt = 0;; ++attempt)
    try
    {
      fs::remove_all(dir);
      fs::copy(TemplateDir(), dir, fs::copy_options::recursive);
      break;
    }
    catch (const fs::filesystem_error& e)
    {
      if (e.code() != std::errc::interrupted || attempt >= 100)
        throw;
    }
  const std::string& target = files[data[0] % files.size()];
  medialabc::fuzz::WriteFile(dir + "/" + target, data + 1, size - 1);
  vtkNew<vtkMRMLMedialABCScene> scene;
  try
  {
    scene->Read(dir);
  }
  catch (const medialabc::Error& e)
  {
    medialabc::fuzz::RequireOneLineNaming(e.what(), dir);
  }
  return 0;
}
