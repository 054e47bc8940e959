// SPDX-License-Identifier: AGPL-3.0-or-later
// `medialabc check MESH [--repair] [--scale S|SX,SY,SZ]`.
#include "Commands.h"
#include "MeshOptions.h"

#include "Arguments.h"
#include "InputLimits.h"
#include "MedialABCIO.h"
#include "MeshCheck.h"
#include "ResultWriter.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <string>
#include <vector>

using namespace medialabc;

namespace medialabc::cli {

int Check(const std::vector<std::string>& args)
{
  std::string file;
  bool repair = false;
  Vec3 scale{1, 1, 1};
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    if (args[i] == "--repair")
      repair = true;
    else if (args[i] == "--scale" && i + 1 < args.size())
      scale = ParseScale(args[++i]);
    else if (args[i].rfind("--", 0) == 0)
      throw UsageError("unknown option '" + args[i] + "'");
    else if (file.empty())
      file = args[i];
    else
      throw UsageError("check takes exactly one mesh file");
  }
  if (file.empty())
    throw UsageError("check takes exactly one mesh file");
  (void)RequireReadable(file);
  RequireMemory({file});
  MeshDiagnostics diag;
  const SurfaceMesh raw = Scaled(ReadSurfaceMesh(file), scale);
  std::string problem;
  try
  {
    CheckedSurface(raw, file, repair, diag);
  }
  catch (const Error& e)
  {
    problem = e.what();
  }
  const nlohmann::json j = {{"file", file},
                            {"frame", "LPS (assumed for STL, which carries no frame)"},
                            {"scale", {scale[0], scale[1], scale[2]}},
                            {"usable", problem.empty()},
                            {"diagnostics", DiagnosticsJson(diag)}};
  std::cout << j.dump(2) << std::endl;
  if (!problem.empty())
    throw Error(problem);
  PrintNotes(file, diag);
  return 0;
}

} // namespace medialabc::cli
