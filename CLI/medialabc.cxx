// SPDX-License-Identifier: AGPL-3.0-or-later
// `medialabc run | check`: the batch command line of DESIGN.md. Exit status 0 only on success;
// every failure is one line on stderr.
#include "ArteryPipeline.h"
#include "MedialABCIO.h"
#include "ResultWriter.h"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>

using namespace medialabc;

namespace {

const char* kUsage =
  "usage:\n"
  "  medialabc run --artery A.stl --root X,Y,Z [--root ...] [--artery B.stl --root ...] --out DIR\n"
  "                [--delta-min auto|MM] [--theta-max-percentile P | --theta-max DEG] [--no-prune] [--no-recenter]\n"
  "  medialabc check MESH\n";

struct UsageError : Error
{
  using Error::Error;
};

Vec3 ParsePoint(const std::string& text, const std::string& option)
{
  Vec3 p{};
  std::istringstream in(text);
  char comma1 = 0, comma2 = 0;
  if (!(in >> p[0] >> comma1 >> p[1] >> comma2 >> p[2]) || comma1 != ',' || comma2 != ',' || !in.eof() ||
      !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    throw UsageError(option + " expects X,Y,Z in mm, got '" + text + "'");
  return p;
}

double ParseNumber(const std::string& text, const std::string& option)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw UsageError(option + " expects a number, got '" + text + "'");
  return v;
}

struct ArteryArgument
{
  std::string file;
  std::vector<Vec3> roots;
};

int Check(const std::vector<std::string>& args)
{
  if (args.size() != 1)
    throw UsageError("check takes exactly one mesh file");
  MeshDiagnostics diag;
  const SurfaceMesh mesh = CleanMesh(ReadSurfaceMesh(args[0]), diag);
  diag = Diagnose(mesh, diag);
  const nlohmann::json j = {{"file", args[0]},
                            {"frame", "LPS (assumed for STL, which carries no frame)"},
                            {"diagnostics", DiagnosticsJson(diag)}};
  std::cout << j.dump(2) << std::endl;
  RequireUsable(diag, args[0]);
  return 0;
}

int Run(const std::vector<std::string>& args)
{
  std::vector<ArteryArgument> arteries;
  std::string out;
  ArteryParameters common;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
        throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--artery")
      arteries.push_back({value(), {}});
    else if (a == "--root")
    {
      if (arteries.empty())
        throw UsageError("--root must follow the --artery it belongs to");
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
    else if (a == "--no-prune")
      common.prune = false;
    else if (a == "--no-recenter")
      common.recenter = false;
    else
      throw UsageError("unknown option '" + a + "'");
  }
  if (arteries.empty())
    throw UsageError("run needs at least one --artery");
  if (out.empty())
    throw UsageError("run needs --out DIR");
  for (const ArteryArgument& a : arteries)
    if (a.roots.empty())
      throw UsageError(a.file + ": no --root given for this artery");

  const auto start = std::chrono::steady_clock::now();
  std::vector<std::unique_ptr<ArteryPipeline>> pipelines;
  for (std::size_t k = 0; k < arteries.size(); ++k)
  {
    ArteryParameters p = common;
    p.rootPoints = arteries[k].roots;
    pipelines.push_back(std::make_unique<ArteryPipeline>("artery" + std::to_string(k), arteries[k].file,
                                                         ReadSurfaceMesh(arteries[k].file)));
    pipelines.back()->SetParameters(p);
    pipelines.back()->Update();
  }
  std::vector<const ArteryPipeline*> view;
  for (const auto& p : pipelines)
    view.push_back(p.get());
  nlohmann::json summary = {{"generator", "medialabc run"},
                            {"units", "mm"},
                            {"frame", "LPS (STL carries no frame: assumed LPS)"}};
  WriteFolderAtomically(out, [&](const std::string& dir) {
    summary["total_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    WriteArteryResults(dir, view, summary);
  });
  std::cout << "medialabc: results in " << out << " (" << BuildSegmentRows(view).size() << " segments)" << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  try
  {
    if (args.empty() || args[0] == "--help" || args[0] == "-h")
    {
      std::cout << kUsage;
      return args.empty() ? 2 : 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    if (command == "run")
      return Run(args);
    if (command == "check")
      return Check(args);
    throw UsageError("unknown command '" + command + "'");
  }
  catch (const UsageError& e)
  {
    std::cerr << "medialabc: " << e.what() << "\n" << kUsage;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "medialabc: " << e.what() << std::endl;
    return 1;
  }
}
