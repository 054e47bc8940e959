// SPDX-License-Identifier: AGPL-3.0-or-later
// medialabc-phantom: writes the synthetic heart phantom of the MedialABCPhantom library (LV shell + LCA and
// RCA trees, truth.json) to a folder, and with --verify checks what it wrote. The folder is written as
// every MedialABC output folder is (OutputFolder.h): a stranger's folder is refused without --force.
#include "OutputFolder.h"
#include "PhantomGenerator.h"
#include "PhantomLabelmap.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace ph = medialabc::phantom;

struct Options {
  std::string out;
  bool verify = false;
  bool force = false;
  ph::PhantomOptions phantom;
  std::vector<std::string> labelmaps; // file names in `out`
  ph::LabelmapGrid grid;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* kUsage =
    "usage: medialabc-phantom --out DIR [--seed N] [--artery-faces N] [--lv-faces N] [--loop]\n"
    "                         [--holes N] [--noise SIGMA_MM] [--anatomy classic|varied] [--verify]\n"
    "                         [--labelmap NAME ... [--voxel MM[,MM,MM]] [--oblique DEG]] [--force] [--help]\n"
    "Writes DIR/lca.stl, DIR/rca.stl, DIR/lv.stl and DIR/truth.json (mm, LPS); same seed, same bytes.\n"
    "DIR is written whole or not at all; an existing folder MedialABC did not write is refused.\n"
    "  --seed N          random seed (default 1)\n"
    "  --artery-faces N  faces per artery mesh, 2000..200000 (default 12000)\n"
    "  --lv-faces N      faces of the LV mesh, 2000..1000000 (default 70000)\n"
    "  --loop            join two LCA diagonals by a thin vessel (LCA genus 1)\n"
    "  --holes N         cut N holes (~1-2 mm) into the LCA surface, 0..8\n"
    "  --noise SIGMA     displace artery vertices along their normals by U[-SIGMA, SIGMA] mm, 0..0.1\n"
    "  --anatomy A       classic (default): side branches leave at 42-68 degrees; varied: at 15-70 degrees\n"
    "                    on either side, some in pairs 2.5-5 mm apart, radii by Murray's law +-20 %\n"
    "  --force           write into an existing folder MedialABC did not write, replacing only files\n"
    "                    of the names it writes\n"
    "  --verify          re-read the outputs and check topology/geometry; exit 1 on failure\n"
    "  --labelmap NAME   also write the phantom as a labelmap DIR/NAME (repeatable): .nii, .nii.gz, .nrrd,\n"
    "                    .seg.nrrd, .mha or .mhd; labels 1 LCA, 2 RCA, 3 LV, 4 aortic root; DIR/labelmap.json\n"
    "                    describes them\n"
    "  --voxel MM[,MM,MM] the labelmap's voxel size, 0.1..2 mm (default 0.4)\n"
    "  --oblique DEG     the labelmap's axes turned by DEG about (1, 1, 1), -90..90 (default 25)\n";

// Short text of a number for error messages.
std::string Format(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

// Parses a number occupying the whole argument within [lo, hi].
double ParseNumber(const std::string& opt, const std::string& text, double lo, double hi, bool integer) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(v >= lo && v <= hi) || (integer && v != std::floor(v)))
    throw UsageError(opt + " expects " + (integer ? "an integer" : "a number") + " in [" + Format(lo) + ", " +
                     Format(hi) + "], got '" + text + "'");
  return v;
}

// Parses argv; returns nothing when --help was printed.
std::optional<Options> ParseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return std::nullopt;
    }
    if (a == "--out") o.out = value();
    else if (a == "--seed") o.phantom.seed = static_cast<unsigned>(ParseNumber(a, value(), 0, 4294967295.0, true));
    else if (a == "--artery-faces") o.phantom.arteryFaces = static_cast<int>(ParseNumber(a, value(), 2000, 200000, true));
    else if (a == "--lv-faces") o.phantom.lvFaces = static_cast<int>(ParseNumber(a, value(), 2000, 1000000, true));
    else if (a == "--holes") o.phantom.holes = static_cast<int>(ParseNumber(a, value(), 0, 8, true));
    else if (a == "--noise") o.phantom.noiseMm = ParseNumber(a, value(), 0.0, 0.1, false);
    else if (a == "--loop") o.phantom.loop = true;
    else if (a == "--anatomy") {
      const std::string v = value();
      if (v != "classic" && v != "varied") throw UsageError("--anatomy must be classic or varied, got '" + v + "'");
      o.phantom.anatomy = v == "varied" ? ph::Anatomy::Varied : ph::Anatomy::Classic;
    }
    else if (a == "--verify") o.verify = true;
    else if (a == "--force") o.force = true;
    else if (a == "--labelmap") {
      const std::string name = value();
      if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
        throw UsageError("--labelmap expects a file name (no folder), got '" + name + "'");
      bool known = false;
      for (const char* e : {".nii", ".nii.gz", ".nrrd", ".mha", ".mhd"})
        known = known || (name.size() > std::strlen(e) && name.compare(name.size() - std::strlen(e), std::strlen(e), e) == 0);
      if (!known) throw UsageError("--labelmap NAME must end in .nii, .nii.gz, .nrrd, .seg.nrrd, .mha or .mhd, got '" + name + "'");
      o.labelmaps.push_back(name);
    }
    else if (a == "--voxel") {
      const std::string v = value();
      std::vector<std::string> parts{""};
      for (char c : v) c == ',' ? parts.push_back("") : void(parts.back() += c);
      if (parts.size() != 1 && parts.size() != 3) throw UsageError("--voxel expects MM or MM,MM,MM, got '" + v + "'");
      for (int k = 0; k < 3; ++k) o.grid.spacing[k] = ParseNumber(a, parts[parts.size() == 1 ? 0 : k], 0.1, 2.0, false);
    }
    else if (a == "--oblique") o.grid.obliqueDegrees = ParseNumber(a, value(), -90, 90, false);
    else throw UsageError("unknown option '" + a + "'");
  }
  if (o.out.empty()) throw UsageError("--out DIR is required");
  return o;
}

// Wall-clock seconds elapsed since `since`.
double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void PrintLine(const std::string& line) {
  std::fputs(line.c_str(), stdout);
  std::fputc('\n', stdout);
}

// Generates (and with --verify checks) the phantom; returns the exit status.
int Run(const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const medialabc::OutputPolicy policy{o.force, {}, {}};
  medialabc::RequireOutputFolder(o.out, policy); // before the seconds of meshing
  const ph::Phantom phantom = ph::GeneratePhantom(o.phantom, PrintLine);
  double labelmapSeconds = -1.0;
  std::array<int, 3> dims{};
  std::array<double, 3> spacing{};
  medialabc::WriteOutputFolder(o.out, "medialabc-phantom", [&](const std::string& dir) {
    ph::WritePhantom(phantom, dir);
    if (o.labelmaps.empty()) return;
    const auto t1 = std::chrono::steady_clock::now();
    const ph::PhantomLabelmap map = ph::RasterizePhantom(phantom, o.grid);
    for (const std::string& name : o.labelmaps) ph::WritePhantomLabelmap(map, dir + "/" + name);
    std::ofstream json(dir + "/labelmap.json");
    json << ph::LabelmapJson(map, o.grid, o.labelmaps);
    if (!json.flush()) throw std::runtime_error("cannot write " + o.out + "/labelmap.json");
    dims = {map.dims[0], map.dims[1], map.dims[2]};
    spacing = map.spacing;
    labelmapSeconds = Seconds(t1);
  }, policy);
  std::printf("generated %s in %.2f s\n", o.out.c_str(), Seconds(t0));
  if (labelmapSeconds >= 0.0)
    std::printf("labelmap: %d x %d x %d voxels of %g x %g x %g mm, %d labelmap files in %.2f s\n", dims[0], dims[1],
                dims[2], spacing[0], spacing[1], spacing[2], int(o.labelmaps.size()),
                labelmapSeconds);
  if (!o.verify) return 0;
  const bool ok = ph::VerifyPhantom(phantom, o.out, PrintLine);
  std::printf("verify: %s (%.2f s total)\n", ok ? "all checks passed" : "FAILED", Seconds(t0));
  return ok ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
  std::optional<Options> options;
  try {
    options = ParseOptions(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "medialabc-phantom: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  if (!options) return 0;
  try {
    return Run(*options);
  } catch (const std::exception& e) {
    std::cerr << "medialabc-phantom: error: " << e.what() << '\n';
    return 1;
  }
}