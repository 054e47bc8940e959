// SPDX-License-Identifier: AGPL-3.0-or-later
// `medialabc run`: inputs from the command line or a scene, the pipeline, a result folder and/or a scene.
#include "Commands.h"
#include "MeshOptions.h"

#include "Arguments.h"
#include "HeartPipeline.h"
#include "InputLimits.h"
#include "MedialABCIO.h"
#include "OutputFolder.h"
#include "ResultReader.h"
#include "ResultWriter.h"
#include "SensitivitySweep.h"
#ifdef MEDIALABC_REPORT_QT
#include "OffscreenGui.h"
#include "SensitivityPlot.h"
#endif
#include "vtkMRMLMedialABCNodeAdapters.h"
#include "vtkMRMLMedialABCScene.h"
#include "vtkSlicerMedialABCLogic.h"

#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkUnstructuredGrid.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

using namespace medialabc;

namespace {

struct ArteryArgument
{
  std::string file;
  std::vector<Vec3> roots;
  std::string label; // --artery-label: a label of --labelmap (then `file` is empty)
};

/// `run` on a terminal: one stderr line with the stage in progress and the elapsed seconds, redrawn in
/// place (`\r`) a few times a second, ended by a newline. Does nothing when off.
class ProgressLine
{
public:
  ProgressLine(bool on, std::chrono::steady_clock::time_point start)
    : on_(on), start_(start)
  {
    if (on_)
      ticker_ = std::thread([this] {
        std::unique_lock<std::mutex> lock(mutex_);
        while (!done_)
        {
          Draw();
          wake_.wait_for(lock, std::chrono::milliseconds(250));
        }
      });
  }
  ~ProgressLine() { Finish(nullptr); } // a failure: its message goes on a line of its own

  /// What is going on now; may be called from several threads.
  void Show(const std::string& what)
  {
    if (!on_)
      return;
    std::lock_guard<std::mutex> lock(mutex_);
    what_ = what;
    Draw();
  }

  /// The line once more, saying `last` (unless null), then a newline; before anything else is printed.
  void Finish(const char* last = "done")
  {
    if (!on_)
      return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    ticker_.join();
    if (last)
    {
      what_ = last;
      Draw();
    }
    std::cerr << std::endl;
    on_ = false;
  }

private:
  void Draw() // with mutex_ held
  {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f s",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
    const std::string line = "medialabc: " + what_ + ", " + seconds;
    std::cerr << '\r' << line << std::string(width_ > line.size() ? width_ - line.size() : 0, ' ') << std::flush;
    width_ = line.size();
  }

  bool on_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread ticker_;
  bool done_ = false;
  std::string what_ = "starting";
  std::size_t width_ = 0;
};

} // namespace

namespace medialabc::cli {

int Run(const std::vector<std::string>& args)
{
  std::vector<ArteryArgument> arteries;
  std::string out, lvFile;
  std::string labelmap, lvLabel, aortaLabel; // --labelmap SEG, --lv-label K, --aorta-label A
  Vec3 scale{1, 1, 1};
  Frame untagged = Frame::LPS; // of files without a SPACE tag (STL, OFF, most OBJ and PLY)
  ArteryParameters common;
  HeartParameters heartParameters;
  std::string sceneDir, fromScene;
  std::vector<Vec3> obstructions; // like --root: in the first artery file's frame and units
  AhaLandmarks landmarks;         // --apex, --base, --rv-insertion: converted as the obstructions are
  std::set<std::string> given;    // options given, which --from-scene lets replace the scene's
  bool force = false, quiet = false, sensitivity = false;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    given.insert(a);
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
        throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--artery")
      arteries.push_back({value(), {}, {}});
    else if (a == "--artery-label")
      arteries.push_back({{}, {}, value()});
    else if (a == "--labelmap")
      labelmap = value();
    else if (a == "--lv-label")
      lvLabel = value();
    else if (a == "--aorta-label")
      aortaLabel = value();
    else if (a == "--root")
    {
      if (arteries.empty())
        throw UsageError("--root must follow the --artery (or --artery-label) it belongs to");
      arteries.back().roots.push_back(ParsePoint(value(), a));
    }
    else if (a == "--out")
      out = value();
    else if (a == "--delta-min")
    {
      const std::string& v = value();
      if (v == "auto")
        common.deltaMin.reset();
      else if ((common.deltaMin = ParseNumber(v, a)) < 0)
        throw UsageError("--delta-min must be auto or a length >= 0 mm");
    }
    else if (a == "--theta-max-percentile")
    {
      common.thetaMaxPercentile = ParseNumber(value(), a);
      if (common.thetaMaxPercentile <= 0 || common.thetaMaxPercentile >= 100)
        throw UsageError("--theta-max-percentile must lie strictly between 0 and 100");
    }
    else if (a == "--theta-max")
    {
      common.thetaMaxDegrees = ParseNumber(value(), a);
      if (*common.thetaMaxDegrees <= 0 || *common.thetaMaxDegrees > 180)
        throw UsageError("--theta-max must lie in (0, 180] degrees");
    }
    else if (a == "--lv")
      lvFile = value();
    else if (a == "--repair")
      common.repair = heartParameters.repairLV = true;
    else if (a == "--scale")
      scale = ParseScale(value());
    else if (a == "--ras")
      untagged = Frame::RAS;
    else if (a == "--assignment")
    {
      const std::string& v = value();
      if (v != "nearest" && v != "paper")
        throw UsageError("--assignment must be nearest or paper, got '" + v + "'");
      common.assignment = heartParameters.lvAssignment = v == "paper" ? Assignment::Paper : Assignment::Nearest;
    }
    else if (a == "--lv-tets")
    {
      const std::string& v = value();
      if (v != "delaunay" && v != "cdt")
        throw UsageError("--lv-tets must be delaunay or cdt, got '" + v + "'");
      heartParameters.lvTets = v == "cdt" ? LVTets::Cdt : LVTets::Delaunay;
    }
    else if (a == "--no-territory")
    {
      const double v = ParseNumber(value(), a);
      if (v < 0 || v != std::floor(v))
        throw UsageError("--no-territory expects a SegmentId (an integer >= 0)");
      heartParameters.noTerritorySegments.push_back(int(v));
    }
    else if (a == "--no-prune")
      common.prune = false;
    else if (a == "--no-recenter")
      common.recenter = false;
    else if (a == "--no-junction")
      common.placeJunctions = false;
    else if (a == "--scene")
      sceneDir = value();
    else if (a == "--from-scene")
      fromScene = value();
    else if (a == "--obstruction")
      obstructions.push_back(ParsePoint(value(), a));
    else if (ParseLandmarkOption(a, value, landmarks))
      continue;
    else if (a == "--force")
      force = true;
    else if (a == "--sensitivity")
      sensitivity = true;
    else if (a == "--quiet")
      quiet = true;
    else
      throw UsageError("unknown option '" + a + "'");
  }
  if (given.count("--theta-max-percentile") && given.count("--theta-max"))
    throw UsageError("give --theta-max-percentile or --theta-max, not both");
  if (!fromScene.empty() && (!arteries.empty() || !lvFile.empty() || given.count("--scale")))
    throw UsageError("--from-scene takes the input models and roots from the scene: no --artery, --root, --lv or --scale");
  if (arteries.empty() && fromScene.empty())
    throw UsageError("run needs at least one --artery (or --artery-label with --labelmap)");
  const bool labelled = !lvLabel.empty() || !aortaLabel.empty() || std::any_of(arteries.begin(), arteries.end(), [](const ArteryArgument& a) {
    return !a.label.empty();
  });
  if (labelled && labelmap.empty())
    throw UsageError("--artery-label, --lv-label and --aorta-label need --labelmap SEG");
  if (!labelmap.empty() && !labelled)
    throw UsageError("--labelmap needs --artery-label or --lv-label");
  if (!labelmap.empty() && !fromScene.empty())
    throw UsageError("--from-scene takes the input models from the scene: no --labelmap");
  if (!lvLabel.empty() && !lvFile.empty())
    throw UsageError("give --lv or --lv-label, not both");
  if (labelled && (given.count("--scale") || given.count("--ras")))
    throw UsageError("--scale and --ras apply to mesh files; a labelmap's meshes and their roots are LPS mm");
  if (out.empty() && sceneDir.empty())
    throw UsageError("run needs --out DIR (or --scene DIR, or both)");
  if (sensitivity && (out.empty() || obstructions.empty()))
    throw UsageError("--sensitivity needs --out DIR and an --obstruction X,Y,Z (the at-risk volume is what it sweeps)");
  if (sensitivity && lvFile.empty() && lvLabel.empty() && fromScene.empty())
    throw UsageError("--sensitivity needs --lv or --lv-label (it sweeps the myocardium at risk)");
  if (!obstructions.empty() && sceneDir.empty() && !sensitivity)
    throw UsageError("--obstruction needs --scene DIR (for a result folder, use medialabc query)");
  if (!obstructions.empty() && fromScene.empty() && lvFile.empty() && lvLabel.empty())
    throw UsageError("--obstruction needs --lv (the myocardium at risk is measured on it)");
  if (landmarks.Any() && fromScene.empty() && lvFile.empty() && lvLabel.empty())
    throw UsageError("--apex, --base and --rv-insertion need --lv (they place the LV's AHA segments)");
  for (const ArteryArgument& a : arteries)
    if (a.roots.empty() && (a.label.empty() || aortaLabel.empty()))
      throw UsageError((a.label.empty() ? a.file : labelmap + "#" + a.label) + ": no --root given for this artery" +
                       (a.label.empty() ? "" : " (or --aorta-label A to root it at its ostium)"));

  std::vector<std::string> files;
  for (const ArteryArgument& a : arteries)
    if (a.label.empty())
      files.push_back(a.file);
  if (!lvFile.empty())
    files.push_back(lvFile);
  // A labelmap is checked by its reader (readable, and its voxels' memory from the header).
  for (const std::string& f : files)
    (void)RequireReadable(f);
  RequireMemory(files);
  // The output folders are checked before the run, so that a refusal costs no time.
  std::string sceneRead; // the folder of the scene read, which no output may touch
  if (!fromScene.empty())
    sceneRead = std::filesystem::is_directory(fromScene)      ? fromScene
                : std::filesystem::is_regular_file(fromScene) ? std::filesystem::path(fromScene).parent_path().string()
                                                              : std::string(); // missing: the reader says so
  const OutputPolicy outPolicy{force, files, {sceneDir, sceneRead}}, scenePolicy{force, files, {out, sceneRead}};
  if (!out.empty())
    RequireOutputFolder(out, outPolicy);
  if (!sceneDir.empty())
    RequireOutputFolder(sceneDir, scenePolicy);

  const auto start = std::chrono::steady_clock::now();
  ProgressLine progressLine(!quiet && isatty(STDERR_FILENO), start);
  vtkNew<vtkSlicerMedialABCLogic> logic;
  auto require = [&](bool ok) {
    if (!ok)
      throw Error(logic->GetLastErrorMessage());
  };
  auto addArtery = [&](SurfaceMesh mesh, const std::string& file, const std::string& frame, const std::vector<Vec3>& roots) {
    const int k = logic->AddArtery(std::move(mesh), file, frame);
    for (const Vec3& r : roots)
      require(logic->AddRootPoint(k, r[0], r[1], r[2]));
  };
  nlohmann::json frames;
  RunInputs inputs; // what --scene stores: the meshes and points as the pipeline gets them (LPS, mm)
  if (!fromScene.empty())
  {
    progressLine.Show("reading " + fromScene);
    vtkNew<vtkMRMLMedialABCScene> saved;
    saved->Read(fromScene);
    inputs = GetSceneInputs(saved);
    if (given.count("--delta-min"))
      inputs.common.deltaMin = common.deltaMin;
    if (given.count("--theta-max-percentile"))
      inputs.common.thetaMaxPercentile = common.thetaMaxPercentile, inputs.common.thetaMaxDegrees.reset();
    if (given.count("--theta-max"))
      inputs.common.thetaMaxDegrees = common.thetaMaxDegrees;
    if (given.count("--assignment"))
      inputs.common.assignment = inputs.heart.lvAssignment = common.assignment;
    if (given.count("--lv-tets"))
      inputs.heart.lvTets = heartParameters.lvTets;
    if (given.count("--no-territory"))
      inputs.heart.noTerritorySegments = heartParameters.noTerritorySegments;
    if (given.count("--no-prune"))
      inputs.common.prune = false;
    if (given.count("--no-recenter"))
      inputs.common.recenter = false;
    if (given.count("--repair"))
      inputs.common.repair = inputs.heart.repairLV = true;
    if (given.count("--obstruction")) // the scene is LPS; --ras: the points given are RAS
    {
      inputs.obstructions.clear();
      for (const Vec3& p : obstructions)
        inputs.obstructions.push_back(untagged == Frame::RAS ? FlipRasLps(p) : p);
    }
    if (landmarks.Any())
      inputs.heart.aha = landmarks.Map([&](const Vec3& p) { return untagged == Frame::RAS ? FlipRasLps(p) : p; });
    if (!inputs.hasLV && !inputs.heart.noTerritorySegments.empty())
      throw UsageError("--no-territory needs an LV, and the scene has none");
    if (!inputs.hasLV && landmarks.Any())
      throw UsageError("--apex, --base and --rv-insertion need an LV, and the scene has none");
    for (const RunInputs::Artery& a : inputs.arteries)
      addArtery(a.mesh, a.file, "LPS", a.roots);
    if (inputs.hasLV)
      logic->SetLVSurface(inputs.lv, inputs.lvFile, "LPS");
  }
  std::vector<std::string> rootLines; // the automatic roots, printed once the progress line is done
  if (!aortaLabel.empty())
  {
    progressLine.Show("reading " + labelmap + ", label " + aortaLabel);
    require(logic->SetAortaFromLabelmap(labelmap.c_str(), aortaLabel.c_str()));
  }
  for (std::size_t k = 0; k < arteries.size(); ++k)
  {
    if (!arteries[k].label.empty()) // the mesh made by the logic, roots in LPS mm
    {
      progressLine.Show("reading " + labelmap + ", label " + arteries[k].label);
      const int index = logic->AddArteryFromLabelmap(labelmap.c_str(), arteries[k].label.c_str());
      require(index >= 0);
      for (const Vec3& r : arteries[k].roots)
        require(logic->AddRootPoint(index, r[0], r[1], r[2]));
      Vec3 automatic;
      if (arteries[k].roots.empty() && logic->GetAutomaticRoot(index, automatic.data()))
      {
        arteries[k].roots.push_back(automatic);
        std::ostringstream line;
        line << "medialabc: " << labelmap << "#" << arteries[k].label << ": rooted at its ostium on the aorta (label "
             << aortaLabel << ") at " << automatic[0] << "," << automatic[1] << "," << automatic[2] << " (LPS mm)";
        rootLines.push_back(line.str());
      }
      const std::string name = logic->GetArteryName(index);
      frames[name] = "LPS";
      if (k == 0)
        inputs.obstructions = obstructions, heartParameters.aha = landmarks;
      if (!sceneDir.empty())
        inputs.arteries.push_back({std::filesystem::path(labelmap).stem().string() + "#" + arteries[k].label, name,
                                  logic->GetPipeline().Artery(index).Input(), arteries[k].roots});
      continue;
    }
    progressLine.Show("reading " + arteries[k].file);
    Frame frame = untagged;
    SurfaceMesh mesh = Scaled(ReadSurfaceMeshLPS(arteries[k].file, untagged, &frame), scale);
    frames[arteries[k].file] = FrameName(frame);
    std::vector<Vec3> roots;
    for (const Vec3& root : arteries[k].roots) // given in the artery file's own frame
      roots.push_back(Scaled(frame == Frame::RAS ? FlipRasLps(root) : root, scale));
    if (k == 0)
    {
      for (const Vec3& o : obstructions)
        inputs.obstructions.push_back(Scaled(frame == Frame::RAS ? FlipRasLps(o) : o, scale));
      heartParameters.aha = landmarks.Map([&](const Vec3& p) { return Scaled(frame == Frame::RAS ? FlipRasLps(p) : p, scale); });
    }
    if (!sceneDir.empty())
      inputs.arteries.push_back({std::filesystem::path(arteries[k].file).stem().string(), arteries[k].file, mesh, roots});
    addArtery(std::move(mesh), arteries[k].file, FrameName(frame), roots);
  }
  if (!lvFile.empty())
  {
    progressLine.Show("reading " + lvFile);
    Frame frame = untagged;
    SurfaceMesh mesh = Scaled(ReadSurfaceMeshLPS(lvFile, untagged, &frame), scale);
    if (!sceneDir.empty())
      inputs.hasLV = true, inputs.lvName = std::filesystem::path(lvFile).stem().string(), inputs.lvFile = lvFile, inputs.lv = mesh;
    logic->SetLVSurface(std::move(mesh), lvFile, FrameName(frame));
    frames[lvFile] = FrameName(frame);
  }
  else if (!lvLabel.empty())
  {
    progressLine.Show("reading " + labelmap + ", label " + lvLabel);
    require(logic->SetLVSurfaceFromLabelmap(labelmap.c_str(), lvLabel.c_str()));
    lvFile = labelmap + "#" + lvLabel;
    frames[lvFile] = "LPS";
    if (!sceneDir.empty())
      inputs.hasLV = true, inputs.lvName = std::filesystem::path(labelmap).stem().string() + "#" + lvLabel,
      inputs.lvFile = lvFile, inputs.lv = logic->GetPipeline().LVInput();
  }
  else if (!heartParameters.noTerritorySegments.empty() && fromScene.empty())
    throw UsageError("--no-territory needs --lv");
  if (fromScene.empty())
    inputs.common = common, inputs.heart = heartParameters;
  logic->SetParameters(inputs.common, inputs.heart);
  std::vector<std::string> names; // per artery, for the progress line
  for (int a = 0; a < logic->GetNumberOfArteries(); ++a)
    names.push_back(logic->GetArteryName(a));
  const std::string lvName = fromScene.empty() ? lvFile : inputs.lvFile;
  logic->SetProgressFunction([&](int a, const char* stage) { progressLine.Show((a < 0 ? lvName : names[a]) + ": " + stage); });
  require(logic->Update());
  if (logic->GetPipeline().HasLV() && logic->GetPipeline().Parameters().aha.Any())
    LVAhaSegments(logic->GetPipeline()); // landmarks that make no frame fail here, before anything is written
  progressLine.Finish();
  if (!quiet)
    for (const std::string& line : rootLines)
      std::cout << line << std::endl;
  for (const auto& [name, record] : logic->GetLabelmapInputs().items())
  {
    for (const auto& w : record.at("warnings"))
      std::cerr << "medialabc: warning: " << name << ": " << w.get<std::string>() << "\n";
    if (record.contains("automatic_root"))
      for (const auto& w : record["automatic_root"].at("warnings"))
        std::cerr << "medialabc: warning: " << name << ": " << w.get<std::string>() << "\n";
  }
  double sweepMs = 0;
  std::vector<SensitivitySetting> sweep; // --sensitivity: the run's own setting first
  if (sensitivity)
  {
    if (!logic->GetPipeline().HasLV())
      throw Error("--sensitivity needs an LV, and the scene has none");
    const auto sweepStart = std::chrono::steady_clock::now();
    sweep = SweepSensitivity(*logic, inputs.obstructions);
    sweepMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sweepStart).count();
  }
  const HeartPipeline& heart = logic->GetPipeline();
  for (int a = 0; a < heart.ArteryCount(); ++a)
  {
    const ArteryResult& r = heart.Artery(a).Result();
    PrintNotes(heart.Artery(a).File(), r.diagnostics);
    for (const Vec3& c : r.cycleCuts)
      std::cerr << "medialabc: warning: " << heart.Artery(a).File() << ": a loop of the medial axis was cut near (" << c[0]
                << ", " << c[1] << ", " << c[2] << ")\n";
  }
  if (heart.HasLV())
    PrintNotes(heart.LVFile(), heart.LV().diagnostics);
  nlohmann::json summary = {{"generator", "medialabc run"},
                            {"version", MEDIALABC_VERSION},
                            {"units", "mm"},
                            {"scale", {scale[0], scale[1], scale[2]}},
                            {"frame", "LPS"},
                            {"input_frames", frames},
                            {"untagged_inputs_read_as", FrameName(untagged)}};
  if (!fromScene.empty())
    summary["input_scene"] = fromScene;
  if (!logic->GetLabelmapInputs().empty())
    summary["input_labelmaps"] = logic->GetLabelmapInputs();
  if (sensitivity)
    summary["sensitivity"] = SensitivitySummary(sweep, inputs.obstructions, sweepMs);
  // The scene is complete in memory (an obstruction far from every artery fails here) before anything is written.
  vtkNew<vtkMRMLMedialABCScene> scene;
  if (!sceneDir.empty())
  {
    SetSceneInputs(scene, inputs);
    SetSceneResults(scene, heart, inputs.obstructions);
  }
  if (!out.empty())
  {
    WriteOutputFolder(
      out, "medialabc run",
      [&](const std::string& dir) {
        summary["total_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        WriteResults(dir, heart, summary);
        if (sensitivity)
        {
          WriteSensitivity(dir, sweep);
#ifdef MEDIALABC_REPORT_QT
          EnsureOffscreenGui("medialabc run");
          WriteSensitivityPng(sweep, dir + "/sensitivity.png");
#endif
        }
      },
      outPolicy);
    std::cout << "medialabc: results in " << out << " (" << heart.Forest().segmentEnd.size() << " segments"
              << (heart.HasLV() ? ", LV territories" : "") << ")" << std::endl;
    for (std::size_t k = 0; k < inputs.obstructions.size() && sensitivity; ++k)
      std::cout << "medialabc: obstruction " << k + 1 << " at risk: " << SensitivityRange(sweep, int(k)) << " ("
                << sweep.size() << " settings of delta_min x 0.5-2 and the theta_max percentile 90-99, in "
                << std::lround(sweepMs) << " ms; sensitivity.tsv)" << std::endl;
  }
  if (!sceneDir.empty())
  {
    WriteOutputFolder(sceneDir, "medialabc run --scene", [&](const std::string& dir) { scene->Write(dir); }, scenePolicy);
    std::cout << "medialabc: 3D Slicer scene in " << sceneDir << "/Scene.mrml (" << scene->GetModels().size()
              << " models, " << scene->GetMarkupsNodes().size() << " point lists, " << scene->GetTables().size()
              << " tables)" << std::endl;
  }
  return 0;
}

} // namespace medialabc::cli
