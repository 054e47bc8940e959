// SPDX-License-Identifier: AGPL-3.0-or-later
// `MedialABCTerritories`: the 3D Slicer CLI module (SlicerExecutionModel) of docs/DESIGN.md's host integration.
// Slicer runs it once with --xml to build its panel, then with `--flag value` per parameter: models as
// LPS .vtp temporary files, a labelmap volume as an image file (NRRD) with the labels of the artery and
// LV inputs as strings, points as repeated `--flag x,y,z` in RAS (coordinateSystem="ras"), and
// --returnparameterfile for the scalar results. Progress is reported on stdout as <filter-progress>;
// a failure is one line on stderr, a non-zero exit status and no output file at all.
#include "Arguments.h"
#include "MedialABCTerritoriesXml.h"
#include "HeartPipeline.h"
#include "InputLimits.h"
#include "MedialABCIO.h"
#include "ResultWriter.h"
#include "vtkSlicerMedialABCLogic.h"
#include "ProcessAllocator.h"

#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <utility>

using namespace medialabc;

namespace {

// Element names and attributes are the ones SlicerExecutionModel's ModuleDescriptionParser accepts:
// <channel> is an element, never an attribute; <table> takes no type but "color", so the generic
// segment table has none (Slicer then makes a Table node and passes a .tsv file); return parameters
// are outputs without flag, longflag or index.
const char* const kXml = kMedialABCTerritoriesXml; // CLI/MedialABCTerritories.xml, embedded at build time

const char* const kName = "MedialABCTerritories";

const char* const kUsage =
  "usage: MedialABCTerritories --xml\n"
  "       MedialABCTerritories --artery1 A.vtp --root1 R,A,S [--root1 ...] [--artery2 B.vtp --root2 R,A,S ...]\n"
  "                            [--lv LV.vtp] [--labelmap SEG.nrrd] [--artery1Label N|NAME] [--artery2Label N|NAME]\n"
  "                            [--lvLabel N|NAME] [--aortaLabel N|NAME]\n"
  "                            [--deltaMin MM] [--thetaMaxPercentile P] [--assignment nearest|paper]\n"
  "                            [--repair] [--obstruction R,A,S ...] [--centerline OUT.vtp] [--arteryTerritories OUT.vtp]\n"
  "                            [--lvTerritories OUT.vtp] [--atRisk OUT.vtp] [--segmentTable OUT.tsv]\n"
  "                            [--returnparameterfile FILE]\n"
  "Models are read and written in LPS (a file tagged SPACE=RAS is converted); points are RAS, as Slicer passes them.\n"
  "An artery or the LV is a model or a label of the labelmap (--arteryNLabel, --lvLabel: a value or a .seg.nrrd\n"
  "segment name), whose mesh is made as `medialabc mesh` makes it. With --aortaLabel, an artery label without\n"
  "--rootN is rooted where it touches the aorta's label.\n";

/// Slicer passes points as R,A,S; the core works in LPS.
Vec3 ParseRasPointAsLps(const std::string& text, const std::string& option)
{
  return FlipRasLps(ParsePoint(text, option, "R,A,S"));
}

struct Arguments
{
  std::string artery[2], lv;
  std::string labelmap, arteryLabel[2], lvLabel; // inputs made from a labelmap's labels
  std::string aortaLabel;                        // roots at the ostia of the artery labels without --rootN
  std::vector<Vec3> roots[2]; // LPS
  double deltaMin = 0.0;      // 0: automatic
  double thetaMaxPercentile = 95.0;
  Assignment assignment = Assignment::Nearest;
  bool repair = false;
  std::vector<Vec3> obstructions; // LPS
  std::string centerline, arteryTerritories, lvTerritories, atRisk, segmentTable, returnParameterFile;
};

Arguments Parse(const std::vector<std::string>& args)
{
  Arguments a;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& flag = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
        throw UsageError(flag + " needs a value");
      return args[++i];
    };
    if (flag == "--artery1")
      a.artery[0] = value();
    else if (flag == "--artery2")
      a.artery[1] = value();
    else if (flag == "--root1")
      a.roots[0].push_back(ParseRasPointAsLps(value(), flag));
    else if (flag == "--root2")
      a.roots[1].push_back(ParseRasPointAsLps(value(), flag));
    else if (flag == "--lv")
      a.lv = value();
    else if (flag == "--labelmap")
      a.labelmap = value();
    else if (flag == "--artery1Label")
      a.arteryLabel[0] = value();
    else if (flag == "--artery2Label")
      a.arteryLabel[1] = value();
    else if (flag == "--lvLabel")
      a.lvLabel = value();
    else if (flag == "--aortaLabel")
      a.aortaLabel = value();
    else if (flag == "--deltaMin")
    {
      if ((a.deltaMin = ParseNumber(value(), flag)) < 0)
        throw UsageError("--deltaMin must be 0 (automatic: the mean delta) or a length > 0 mm");
    }
    else if (flag == "--thetaMaxPercentile")
    {
      a.thetaMaxPercentile = ParseNumber(value(), flag);
      if (a.thetaMaxPercentile <= 0 || a.thetaMaxPercentile >= 100)
        throw UsageError("--thetaMaxPercentile must lie strictly between 0 and 100");
    }
    else if (flag == "--assignment")
    {
      const std::string& v = value();
      if (v != "nearest" && v != "paper")
        throw UsageError("--assignment must be nearest or paper, got '" + v + "'");
      a.assignment = v == "paper" ? Assignment::Paper : Assignment::Nearest;
    }
    else if (flag == "--repair")
      a.repair = true;
    else if (flag == "--obstruction")
      a.obstructions.push_back(ParseRasPointAsLps(value(), flag));
    else if (flag == "--centerline")
      a.centerline = value();
    else if (flag == "--arteryTerritories")
      a.arteryTerritories = value();
    else if (flag == "--lvTerritories")
      a.lvTerritories = value();
    else if (flag == "--atRisk")
      a.atRisk = value();
    else if (flag == "--segmentTable")
      a.segmentTable = value();
    else if (flag == "--returnparameterfile")
      a.returnParameterFile = value();
    else if (flag == "--processinformationaddress")
      (void)value(); // shared-object modules only; an executable reports progress on stdout
    else
      throw UsageError("unknown option '" + flag + "'");
  }

  // Slicer leaves out a string parameter left empty, and an image not chosen: an empty value is no input.
  for (int k = 0; k < 2; ++k)
    if (!a.artery[k].empty() && !a.arteryLabel[k].empty())
      throw UsageError("artery " + std::to_string(k + 1) + ": give a model (--artery" + std::to_string(k + 1) +
                       ") or a label of the labelmap (--artery" + std::to_string(k + 1) + "Label), not both");
  if (!a.lv.empty() && !a.lvLabel.empty())
    throw UsageError("left ventricle: give a model (--lv) or a label of the labelmap (--lvLabel), not both");
  const bool labelled = !a.arteryLabel[0].empty() || !a.arteryLabel[1].empty() || !a.lvLabel.empty();
  if ((labelled || !a.aortaLabel.empty()) && a.labelmap.empty())
    throw UsageError("--artery1Label, --artery2Label, --lvLabel and --aortaLabel are labels of the labelmap: --labelmap is missing");
  if (!a.labelmap.empty() && !labelled)
    throw UsageError("--labelmap " + a.labelmap + ": no --artery1Label, --artery2Label or --lvLabel says which label is which");
  if (a.artery[0].empty() && a.arteryLabel[0].empty())
    throw UsageError("--artery1 (or --artery1Label) is required");
  for (int k = 0; k < 2; ++k)
  {
    const std::string n = std::to_string(k + 1);
    if (!a.artery[k].empty() && a.roots[k].empty())
      throw UsageError("--artery" + n + " " + a.artery[k] + ": no --root" + n + " point given for this artery");
    if (!a.arteryLabel[k].empty() && a.roots[k].empty() && a.aortaLabel.empty())
      throw UsageError("--artery" + n + "Label " + a.arteryLabel[k] + ": no --root" + n +
                       " point given for this artery (nor --aortaLabel, to root it at its ostium)");
    if (a.artery[k].empty() && a.arteryLabel[k].empty() && !a.roots[k].empty())
      throw UsageError("--root" + n + " given without --artery" + n + " (or --artery" + n + "Label)");
  }
  if (a.lv.empty() && a.lvLabel.empty())
  {
    if (!a.obstructions.empty())
      throw UsageError("--obstruction needs the left-ventricle model (--lv) or label (--lvLabel)");
    if (!a.lvTerritories.empty())
      throw UsageError("--lvTerritories needs the left-ventricle model (--lv) or label (--lvLabel)");
    if (!a.atRisk.empty())
      throw UsageError("--atRisk needs the left-ventricle model (--lv) or label (--lvLabel)");
  }
  return a;
}

/// Fails before any work when an output could not be written: its folder is missing or read-only,
/// or the path is a folder or one of the inputs.
void RequireWritable(const std::string& path, const std::string& option, const std::vector<std::string>& inputs)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw Error(option + " " + path + ": is a directory");
  for (const std::string& in : inputs)
    if (fs::equivalent(path, in, ec))
      throw Error(option + " " + path + ": is also an input");
  const fs::path parent = fs::absolute(path, ec).parent_path();
  if (!fs::is_directory(parent, ec))
    throw Error(option + " " + path + ": no such folder " + parent.string());
  if (access(parent.c_str(), W_OK) != 0)
    throw Error(option + " " + path + ": folder " + parent.string() + " is not writable");
}

/// Output files written under temporary names beside their targets and renamed into place only
/// when every one is written, so a failed run leaves none of them.
class PendingOutputs
{
public:
  ~PendingOutputs()
  {
    std::error_code ec;
    for (const auto& [temporary, target] : files_)
      std::filesystem::remove(temporary, ec);
  }

  /// Runs `write(temporary)` for `target`; a failure names the target, not the temporary name.
  void Write(const std::string& target, const std::function<void(const std::string&)>& write)
  {
    const std::filesystem::path t(target);
    const std::string temporary =
      (t.parent_path() / ("." + t.filename().string() + ".partial-" + std::to_string(getpid()))).string();
    files_.emplace_back(temporary, target);
    try
    {
      write(temporary);
    }
    catch (const Error&)
    {
      throw Error(target + ": could not be written");
    }
  }

  void Commit()
  {
    std::error_code ec;
    for (std::size_t k = 0; k < files_.size(); ++k)
    {
      std::filesystem::rename(files_[k].first, files_[k].second, ec);
      if (ec)
      {
        std::error_code ignored;
        for (std::size_t j = 0; j < k; ++j)
          std::filesystem::remove(files_[j].second, ignored);
        throw Error(files_[k].second + ": could not be written (" + ec.message() + ")");
      }
    }
    files_.clear();
  }

private:
  std::vector<std::pair<std::string, std::string>> files_; // temporary, target
};

std::string SchemaPathFor(const std::string& tsv)
{
  const std::string ext = ".tsv";
  if (tsv.size() > ext.size() && tsv.compare(tsv.size() - ext.size(), ext.size(), ext) == 0)
    return tsv.substr(0, tsv.size() - ext.size()) + ".schema.tsv";
  return tsv + ".schema.tsv";
}

void Progress(double fraction)
{
  std::cout << "<filter-progress>" << fraction << "</filter-progress>" << std::endl;
}

/// A core message as a Slicer user reads it: the temporary file it names is given its parameter's
/// label, and points (LPS, the meshes' frame) are said to be LPS, since the user picked them in RAS.
std::string ForSlicerUser(std::string message, const Arguments& a)
{
  const std::pair<std::string, const char*> inputs[] = {
    {a.artery[0], "artery 1 model "}, {a.artery[1], "artery 2 model "}, {a.lv, "left-ventricle model "}};
  for (const auto& [path, label] : inputs)
    if (!path.empty() && message.rfind(path + ":", 0) == 0)
    {
      message = label + message;
      break;
    }
  // An input made from the labelmap is named FILE#label.
  if (!a.labelmap.empty() && message.rfind(a.labelmap + "#", 0) == 0)
    message = "labelmap " + a.labelmap + ", label " + message.substr(a.labelmap.size() + 1);
  if (message.find("root point (") != std::string::npos || message.find("obstruction point (") != std::string::npos)
    message += " (LPS coordinates: Slicer shows R = -x, A = -y)";
  return message;
}

int Run(const Arguments& a)
{
  const auto start = std::chrono::steady_clock::now();
  std::cout << "<filter-start>\n<filter-name>" << kName << "</filter-name>\n"
            << "<filter-comment>Medial-ABC coronary territories</filter-comment>\n</filter-start>" << std::endl;

  std::vector<std::string> meshes;
  for (const std::string& f : {a.artery[0], a.artery[1], a.lv})
    if (!f.empty())
      meshes.push_back(f);
  std::vector<std::string> inputs = meshes;
  if (!a.labelmap.empty())
    inputs.push_back(a.labelmap);
  for (const auto& [path, option] :
       {std::pair{a.centerline, "--centerline"}, std::pair{a.arteryTerritories, "--arteryTerritories"},
        std::pair{a.lvTerritories, "--lvTerritories"}, std::pair{a.atRisk, "--atRisk"},
        std::pair{a.segmentTable, "--segmentTable"}, std::pair{a.returnParameterFile, "--returnparameterfile"}})
    if (!path.empty())
      RequireWritable(path, option, inputs);
  // A labelmap is checked by its reader (readable, and its voxels' memory from the header).
  for (const std::string& f : meshes)
    (void)RequireReadable(f);
  RequireMemory(meshes);

  vtkNew<vtkSlicerMedialABCLogic> logic;
  auto require = [&](bool ok) {
    if (!ok)
      throw Error(logic->GetLastErrorMessage());
  };
  // The logic's refusal of a label, naming the input it was for (its message may name the file already).
  auto requireLabel = [&](bool ok, const std::string& input, const std::string& label) {
    if (ok)
      return;
    std::string message = logic->GetLastErrorMessage();
    if (message.rfind(a.labelmap + ": ", 0) == 0)
      message.erase(0, a.labelmap.size() + 2);
    throw Error("labelmap " + a.labelmap + ", " + input + " label '" + label + "': " + message);
  };
  for (int k = 0; k < 2; ++k)
  {
    int artery = -1;
    if (!a.artery[k].empty())
    {
      // Slicer's temporary model files carry SPACE=LPS; a file tagged RAS is turned, an untagged one taken as LPS.
      Frame frame = Frame::LPS;
      SurfaceMesh mesh = ReadSurfaceMeshLPS(a.artery[k], Frame::LPS, &frame);
      artery = logic->AddArtery(std::move(mesh), a.artery[k], FrameName(frame));
    }
    else if (!a.arteryLabel[k].empty()) // made as `medialabc mesh` makes it, in LPS; the file is read once
    {
      artery = logic->AddArteryFromLabelmap(a.labelmap.c_str(), a.arteryLabel[k].c_str());
      requireLabel(artery >= 0, "artery " + std::to_string(k + 1), a.arteryLabel[k]);
    }
    else
      continue;
    for (const Vec3& r : a.roots[k])
      require(logic->AddRootPoint(artery, r[0], r[1], r[2]));
  }
  if (!a.lv.empty())
  {
    Frame frame = Frame::LPS;
    SurfaceMesh mesh = ReadSurfaceMeshLPS(a.lv, Frame::LPS, &frame);
    logic->SetLVSurface(std::move(mesh), a.lv, FrameName(frame));
  }
  else if (!a.lvLabel.empty())
    requireLabel(logic->SetLVSurfaceFromLabelmap(a.labelmap.c_str(), a.lvLabel.c_str()), "left-ventricle", a.lvLabel);
  if (!a.aortaLabel.empty())
  {
    requireLabel(logic->SetAortaFromLabelmap(a.labelmap.c_str(), a.aortaLabel.c_str()), "aorta", a.aortaLabel);
    // The ostia chosen, in Slicer's RAS; an artery without one fails in Update() with the reason.
    for (int k = 0, artery = 0; k < 2; ++k)
    {
      if (a.artery[k].empty() && a.arteryLabel[k].empty())
        continue;
      Vec3 root;
      if (!a.arteryLabel[k].empty() && a.roots[k].empty() && logic->GetAutomaticRoot(artery, root.data()))
      {
        const Vec3 ras = FlipRasLps(root) + Vec3{0, 0, 0}; // + 0: no "-0" printed
        std::ostringstream line;
        line.precision(10); // enough to give the point back as --rootN
        line << "automatic root of artery " << k + 1 << " (label " << a.arteryLabel[k] << ", at the aorta): " << ras[0]
             << "," << ras[1] << "," << ras[2] << " RAS";
        std::cout << line.str() << std::endl;
      }
      ++artery;
    }
  }
  if (a.deltaMin > 0)
    logic->SetDeltaMin(a.deltaMin);
  logic->SetThetaMaxPercentile(a.thetaMaxPercentile);
  logic->SetAssignment(int(a.assignment));
  logic->SetRepair(a.repair);
  Progress(0.1);

  // Each stage's start moves the bar from 0.1 to 0.85 (the logic reports on this thread).
  const int steps = logic->GetNumberOfArteries() * vtkSlicerMedialABCLogic::GetNumberOfStages() + (logic->HasLVSurface() ? 3 : 0);
  int started = 0;
  logic->SetProgressFunction([&](int, const char*) { Progress(0.1 + 0.75 * std::min(1.0, double(started++) / steps)); });
  require(logic->Update());
  Progress(0.85);
  const HeartPipeline& heart = logic->GetPipeline();
  for (int k = 0; k < heart.ArteryCount(); ++k)
  {
    const ArteryResult& r = heart.Artery(k).Result();
    for (const std::string& w : r.diagnostics.repairs)
      std::cout << "repaired " << heart.Artery(k).File() << ": " << w << std::endl;
    for (const std::string& w : r.diagnostics.warnings)
      std::cout << "warning: " << heart.Artery(k).File() << ": " << w << std::endl;
    if (!r.cycleCuts.empty())
      std::cout << "warning: " << heart.Artery(k).File() << ": " << r.cycleCuts.size()
                << " loop(s) of the medial axis were cut" << std::endl;
  }
  if (heart.HasLV())
  {
    for (const std::string& w : heart.LV().diagnostics.repairs)
      std::cout << "repaired " << heart.LVFile() << ": " << w << std::endl;
    for (const std::string& w : heart.LV().diagnostics.warnings)
      std::cout << "warning: " << heart.LVFile() << ": " << w << std::endl;
  }

  // The query, through the logic: the union's volume and fraction, the first bifurcation lesion's volumes.
  double atRiskMm3 = 0, atRiskFraction = 0;
  bool lesion = false;
  double withSideBranchMm3 = 0, withoutSideBranchMm3 = 0;
  if (!a.obstructions.empty())
  {
    vtkNew<vtkPoints> points;
    for (const Vec3& p : a.obstructions)
      points->InsertNextPoint(p.data());
    require(logic->Query(points));
    atRiskMm3 = logic->GetAtRiskVolume();
    atRiskFraction = logic->GetAtRiskFraction();
    for (int i = 0; i < logic->GetNumberOfObstructions() && !lesion; ++i)
      if (logic->GetObstructionIsBifurcationLesion(i))
      {
        lesion = true;
        withSideBranchMm3 = logic->GetObstructionAtRiskVolumeWithSideBranch(i);
        withoutSideBranchMm3 = logic->GetObstructionAtRiskVolumeWithoutSideBranch(i);
      }
  }
  Progress(0.9);

  PendingOutputs outputs;
  const std::vector<const ArteryPipeline*> arteries = heart.Arteries();
  auto model = [&](const std::string& target, vtkSmartPointer<vtkPolyData> poly) {
    outputs.Write(target, [&](const std::string& path) { WritePolyData(poly, path, "LPS"); });
  };
  if (!a.centerline.empty())
    model(a.centerline, CenterlinePolyData(arteries));
  if (!a.arteryTerritories.empty())
    model(a.arteryTerritories, ArterySurfacesPolyData(arteries));
  if (!a.lvTerritories.empty())
    model(a.lvTerritories, LVSurfacePolyData(heart));
  if (!a.atRisk.empty())
  {
    vtkSmartPointer<vtkPolyData> atRisk = logic->GetAtRiskSurface();
    if (!atRisk) // no obstruction point: the LV surface with nothing at risk
    {
      atRisk = LVSurfacePolyData(heart);
      vtkNew<vtkIntArray> flag;
      flag->SetName("AtRisk");
      flag->SetNumberOfValues(atRisk->GetNumberOfCells());
      flag->FillValue(0);
      atRisk->GetCellData()->AddArray(flag);
      atRisk->GetCellData()->SetActiveScalars("AtRisk");
    }
    model(a.atRisk, atRisk);
  }
  if (!a.segmentTable.empty())
  {
    outputs.Write(a.segmentTable, [&](const std::string& path) { WriteSegmentTable(heart, path); });
    outputs.Write(SchemaPathFor(a.segmentTable), [&](const std::string& path) { WriteSegmentSchema(heart, path); });
  }
  if (!a.returnParameterFile.empty())
    outputs.Write(a.returnParameterFile, [&](const std::string& path) {
      std::ofstream out(path);
      out.precision(std::numeric_limits<double>::max_digits10);
      out << "atRiskVolumeMl = " << atRiskMm3 / 1000.0 << "\n"
          << "atRiskFraction = " << atRiskFraction << "\n"
          << "lvVolumeMl = " << logic->GetLVVolume() / 1000.0 << "\n"
          << "bifurcationLesion = " << (lesion ? "true" : "false") << "\n"
          << "atRiskWithSideBranchMl = " << withSideBranchMm3 / 1000.0 << "\n"
          << "atRiskWithoutSideBranchMl = " << withoutSideBranchMm3 / 1000.0 << "\n";
      out.close();
      if (!out)
        throw Error(path + ": could not be written");
    });
  outputs.Commit();
  Progress(1.0);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "<filter-end>\n<filter-name>" << kName << "</filter-name>\n<filter-time>" << seconds
            << "</filter-time>\n</filter-end>" << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  medialabc::ConfigureProcessAllocator();
  const std::vector<std::string> args(argv + 1, argv + argc);
  try
  {
    if (std::find(args.begin(), args.end(), "--xml") != args.end())
    {
      std::cout << kXml;
      return 0;
    }
    if (args.empty() || args[0] == "--help" || args[0] == "-h")
    {
      std::cout << kUsage;
      return args.empty() ? 2 : 0;
    }
    const Arguments parsed = Parse(args);
    try
    {
      return Run(parsed);
    }
    catch (const std::exception& e)
    {
      std::cerr << kName << ": " << ForSlicerUser(e.what(), parsed) << std::endl;
      return 1;
    }
  }
  catch (const UsageError& e)
  {
    std::cerr << kName << ": " << e.what() << std::endl;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << kName << ": " << e.what() << std::endl;
    return 1;
  }
}
