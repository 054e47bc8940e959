// SPDX-License-Identifier: AGPL-3.0-or-later
// `medialabc mesh --labelmap SEG --label N|NAME --out MESH.vtp|.stl [--smoothing K] [--edge-length MM] [--force]`.
#include "Commands.h"

#include "Arguments.h"
#include "LabelmapReader.h"
#include "LabelmapSurface.h"
#include "TaggedWriter.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

using namespace medialabc;

namespace medialabc::cli {
namespace {

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// Writes `surface` to a temporary beside `out` (same extension), then renames it over `out`, so that
/// `out` is either the whole new file or what it was.
void WriteAtomically(vtkPolyData* surface, const std::filesystem::path& out, bool stl)
{
  const std::filesystem::path partial =
    out.parent_path() / ("." + out.stem().string() + ".partial-" + std::to_string(getpid()) + out.extension().string());
  try
  {
    if (stl)
    {
      vtkNew<vtkSTLWriter> writer;
      writer->SetFileName(partial.c_str());
      writer->SetInputData(surface);
      writer->SetFileTypeToBinary();
      if (writer->Write() != 1)
        throw Error(out.string() + ": could not be written");
    }
    else
      WritePolyData(surface, partial.string(), "LPS");
    std::error_code ec;
    std::filesystem::rename(partial, out, ec);
    if (ec)
      throw Error(out.string() + ": could not be written (" + ec.message() + ")");
  }
  catch (...)
  {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw;
  }
}

} // namespace

int Mesh(const std::vector<std::string>& args)
{
  std::string labelmap, label, out;
  LabelSurfaceOptions options;
  bool force = false;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    const bool value = i + 1 < args.size();
    if (a == "--labelmap" && value)
      labelmap = args[++i];
    else if (a == "--label" && value)
      label = args[++i];
    else if (a == "--out" && value)
      out = args[++i];
    else if (a == "--smoothing" && value)
    {
      const double k = ParseNumber(args[++i], "--smoothing");
      if (k < 0 || k > 1000 || k != std::floor(k))
        throw UsageError("--smoothing expects a whole number of iterations from 0 to 1000, got '" + args[i] + "'");
      options.smoothingIterations = int(k);
    }
    else if (a == "--edge-length" && value)
    {
      options.targetEdgeLength = ParseNumber(args[++i], "--edge-length");
      if (options.targetEdgeLength < 0 || options.targetEdgeLength > 100)
        throw UsageError("--edge-length expects mm from 0 (no decimation) to 100, got '" + args[i] + "'");
    }
    else if (a == "--force")
      force = true;
    else if (a == "--labelmap" || a == "--label" || a == "--out" || a == "--smoothing" || a == "--edge-length")
      throw UsageError(a + " needs a value");
    else
      throw UsageError("unknown option '" + a + "'");
  }
  if (labelmap.empty() || label.empty() || out.empty())
    throw UsageError("mesh needs --labelmap, --label and --out");
  const std::string ext = Lower(std::filesystem::path(out).extension().string());
  if (ext != ".vtp" && ext != ".stl")
    throw UsageError("--out must end in .vtp or .stl, got '" + out + "'");
  std::error_code ec;
  if (std::filesystem::is_directory(out, ec))
    throw Error(out + ": is a folder, not a mesh file");
  if (std::filesystem::exists(out, ec))
  {
    if (std::filesystem::equivalent(out, labelmap, ec))
      throw Error(out + ": is the labelmap itself");
    if (!force)
      throw Error(out + ": exists (--force replaces it)");
    if (!std::filesystem::is_regular_file(out, ec))
      throw Error(out + ": not a regular file; it is never replaced");
  }
  const std::filesystem::path outPath(out);
  if (!outPath.parent_path().empty() && !std::filesystem::is_directory(outPath.parent_path(), ec))
    throw Error(out + ": its folder does not exist");

  const auto start = std::chrono::steady_clock::now();
  const Labelmap map = ReadLabelmap(labelmap);
  const LabelmapSegment segment = ResolveLabel(map, label, labelmap);
  const LabelSurface surface = ExtractLabelSurface(map, segment, label, options);
  WriteAtomically(surface.surface, outPath, ext == ".stl");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (const std::string& w : map.warnings)
    std::cerr << "medialabc: warning: " << w << "\n";
  for (const std::string& w : surface.warnings)
    std::cerr << "medialabc: warning: " << w << "\n";
  std::printf("label %s (value %d%s): %lld voxels of %.3g x %.3g x %.3g mm\n", label.c_str(), segment.label,
              map.layers > 1 ? (", layer " + std::to_string(segment.layer)).c_str() : "",
              static_cast<long long>(surface.voxels), map.Spacing(0), map.Spacing(1), map.Spacing(2));
  std::printf("surface: %d faces, %d vertices, volume %.1f mm^3, smoothing %d, %s, closed 2-manifold, LPS\n",
              surface.diagnostics.faces, surface.diagnostics.vertices, surface.volume, options.smoothingIterations,
              options.targetEdgeLength > 0 ? ("decimated to edges of " + std::to_string(options.targetEdgeLength).substr(0, 5) + " mm").c_str()
                                           : "not decimated");
  std::printf("wrote %s in %.2f s\n", out.c_str(), seconds);
  return 0;
}

} // namespace medialabc::cli
