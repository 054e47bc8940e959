// SPDX-License-Identifier: AGPL-3.0-or-later
// Google Benchmark timings of a labelmap as a CT segmentation of the heart gives it to its three meshes
// (LCA label 1, RCA 2, LV 3; ExtractLabelSurface with the default options, as `medialabc run --labelmap`
// makes them): phantom seed 1 rasterized at 0.4 x 0.4 x 0.5 mm on a 25-degree oblique grid and padded
// with background to 512 x 512 x 300 voxels. From the labelmap in memory, label by label (as the logic
// does) and all three at once (ExtractLabelSurfaces); from .nii.gz and gzip .nrrd files including the
// reading; the reading alone; each label alone.
// The files are written once into $MEDIALABC_BENCH_DIR/labelmap-512x512x300 (default
// build/bench-phantom/...) and reused; the phantom is generated (~10 s) only when a file is missing or a
// benchmark needs the labelmap in memory, so that a filtered run of a file benchmark under
// /usr/bin/time -v measures the reading and the meshes alone. CPU: of all threads; counter peak_rss_mb:
// the process's peak.
#include "IO/LabelmapReader.h"
#include "LabelmapSurface.h"
#include "PhantomGenerator.h"
#include "PhantomLabelmap.h"
#include "Types.h"
#include "ProcessAllocator.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

using namespace medialabc;
namespace fs = std::filesystem;
namespace ph = medialabc::phantom;

namespace {

constexpr std::array<int, 3> kDims{512, 512, 300};
const std::vector<std::pair<std::string, int>> kLabels{{"LCA", ph::kLcaLabel}, {"RCA", ph::kRcaLabel}, {"LV", ph::kLvLabel}};
const std::vector<std::string> kFiles{"seg.nii.gz", "seg.nrrd"};

fs::path LabelmapDir()
{
  const char* dir = std::getenv("MEDIALABC_BENCH_DIR");
  return fs::path(dir && *dir ? dir : MEDIALABC_DEFAULT_BENCH_DIR) / "labelmap-512x512x300";
}

/// `map` in the middle of a grid of `dims` voxels (background around it), the same voxels in the same
/// place in LPS.
ph::PhantomLabelmap Padded(const ph::PhantomLabelmap& map, const std::array<int, 3>& dims)
{
  ph::PhantomLabelmap out = map;
  std::array<int, 3> offset{};
  for (int a = 0; a < 3; ++a)
  {
    if (map.dims[a] > dims[a])
      throw Error("the rasterized phantom (" + std::to_string(map.dims[a]) + " voxels along axis " + std::to_string(a) +
                  ") does not fit in " + std::to_string(dims[a]));
    offset[a] = (dims[a] - map.dims[a]) / 2;
  }
  out.dims = dims;
  for (int row = 0; row < 3; ++row)
    for (int a = 0; a < 3; ++a)
      out.origin[row] -= map.direction[row][a] * map.spacing[a] * offset[a];
  out.labels.assign(std::size_t(dims[0]) * dims[1] * dims[2], 0);
  for (int k = 0; k < map.dims[2]; ++k)
    for (int j = 0; j < map.dims[1]; ++j)
    {
      const auto from = map.labels.begin() + std::ptrdiff_t((std::size_t(k) * map.dims[1] + j) * map.dims[0]);
      std::copy(from, from + map.dims[0],
                out.labels.begin() +
                  std::ptrdiff_t((std::size_t(k + offset[2]) * dims[1] + j + offset[1]) * dims[0] + offset[0]));
    }
  return out;
}

/// The padded phantom labelmap (generated on first use).
const ph::PhantomLabelmap& PhantomMap()
{
  static const ph::PhantomLabelmap map = [] {
    ph::PhantomOptions options;
    options.seed = 1;
    ph::LabelmapGrid grid;
    grid.spacing = {0.4, 0.4, 0.5};
    grid.obliqueDegrees = 25.0;
    const ph::PhantomLabelmap raw = ph::RasterizePhantom(ph::GeneratePhantom(options), grid);
    std::cerr << "phantom seed 1 rasterized: " << raw.dims[0] << " x " << raw.dims[1] << " x " << raw.dims[2]
              << " voxels, padded to " << kDims[0] << " x " << kDims[1] << " x " << kDims[2] << "\n";
    return Padded(raw, kDims);
  }();
  return map;
}

/// The padded phantom as ReadLabelmap would return it.
const Labelmap& InMemory()
{
  static const Labelmap map = [] {
    const ph::PhantomLabelmap& p = PhantomMap();
    Labelmap m;
    m.dims = p.dims;
    m.smallLabels = p.labels; // as ReadLabelmap keeps labels of 0..255
    for (int row = 0; row < 3; ++row)
    {
      for (int a = 0; a < 3; ++a)
        m.indexToLPS[4 * row + a] = p.direction[row][a] * p.spacing[a];
      m.indexToLPS[4 * row + 3] = p.origin[row];
    }
    m.indexToLPS[15] = 1.0;
    return m;
  }();
  return map;
}

/// The path of labelmap file `name`, written from the padded phantom unless it is there already.
std::string LabelmapFile(const std::string& name)
{
  const fs::path path = LabelmapDir() / name;
  if (!fs::exists(path))
  {
    fs::create_directories(path.parent_path());
    const fs::path partial = LabelmapDir() / ("partial-" + name);
    ph::WritePhantomLabelmap(PhantomMap(), partial.string());
    fs::rename(partial, path);
  }
  return path.string();
}

double PeakRssMb()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

/// The three labels' segments and names.
std::vector<std::pair<LabelmapSegment, std::string>> Segments()
{
  std::vector<std::pair<LabelmapSegment, std::string>> segments;
  for (const auto& [name, label] : kLabels)
    segments.push_back({LabelmapSegment{label, 0}, std::to_string(label)});
  return segments;
}

void Report(benchmark::State& state, const std::vector<LabelSurface>& surfaces)
{
  for (std::size_t s = 0; s < surfaces.size(); ++s)
  {
    state.counters[kLabels[s].first + "_faces"] = double(surfaces[s].diagnostics.faces);
    state.counters[kLabels[s].first + "_mm3"] = surfaces[s].volume;
  }
  state.counters["peak_rss_mb"] = PeakRssMb();
}

/// The three meshes label by label, as the logic makes them.
std::vector<LabelSurface> OneByOne(const Labelmap& map)
{
  std::vector<LabelSurface> surfaces;
  for (const auto& [segment, name] : Segments())
    surfaces.push_back(ExtractLabelSurface(map, segment, name));
  return surfaces;
}

void BM_ThreeMeshesFromMemory(benchmark::State& state, bool together)
{
  const Labelmap& map = InMemory();
  std::vector<LabelSurface> surfaces;
  for (auto _ : state)
    surfaces = together ? ExtractLabelSurfaces(map, Segments()) : OneByOne(map);
  Report(state, surfaces);
}

void BM_ThreeMeshesFromFile(benchmark::State& state, const std::string& name, bool together)
{
  const std::string path = LabelmapFile(name);
  std::vector<LabelSurface> surfaces;
  for (auto _ : state)
  {
    const Labelmap map = ReadLabelmap(path);
    surfaces = together ? ExtractLabelSurfaces(map, Segments()) : OneByOne(map);
  }
  Report(state, surfaces);
}

void BM_ReadLabelmap(benchmark::State& state, const std::string& name)
{
  const std::string path = LabelmapFile(name);
  for (auto _ : state)
    benchmark::DoNotOptimize(ReadLabelmap(path).labels.data());
  state.counters["file_mb"] = double(fs::file_size(path)) / 1e6;
  state.counters["peak_rss_mb"] = PeakRssMb();
}

void BM_LabelSurface(benchmark::State& state, std::size_t which)
{
  const Labelmap& map = InMemory();
  const auto [segment, name] = Segments()[which];
  LabelSurface surface;
  for (auto _ : state)
    surface = ExtractLabelSurface(map, segment, name);
  state.counters["faces"] = double(surface.diagnostics.faces);
  state.counters["voxels"] = double(surface.voxels);
  state.counters["mm3"] = surface.volume;
}

template <typename Function, typename... Args>
void Register(const std::string& name, Function function, Args... args)
{
  benchmark::RegisterBenchmark(name.c_str(), function, args...)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(3);
}

void RegisterAll()
{
  Register("BM_ThreeMeshes/memory/one_by_one", BM_ThreeMeshesFromMemory, false);
  Register("BM_ThreeMeshes/memory/together", BM_ThreeMeshesFromMemory, true);
  for (const std::string& file : kFiles)
  {
    Register("BM_ThreeMeshes/" + file + "/one_by_one", BM_ThreeMeshesFromFile, file, false);
    Register("BM_ThreeMeshes/" + file + "/together", BM_ThreeMeshesFromFile, file, true);
    Register("BM_ReadLabelmap/" + file, BM_ReadLabelmap, file);
  }
  for (std::size_t s = 0; s < kLabels.size(); ++s)
    Register("BM_LabelSurface/" + kLabels[s].first, BM_LabelSurface, s);
}

} // namespace

int main(int argc, char** argv)
{
  medialabc::ConfigureProcessAllocator(); // as in the CLI: the figures are the product's
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  try
  {
    RegisterAll();
    benchmark::RunSpecifiedBenchmarks();
  }
  catch (const std::exception& e)
  {
    std::cerr << "MedialABCLabelmapBenchmarks: " << e.what() << std::endl;
    return 1;
  }
  benchmark::Shutdown();
  return 0;
}
