// SPDX-License-Identifier: AGPL-3.0-or-later
// The subcommands of `medialabc` (medialabc.cxx: the dispatch and the usage text), one file each:
// RunCommand.cxx, QueryCommand.cxx, ReportCommand.cxx, CheckCommand.cxx, MeshCommand.cxx. Each takes the arguments after its name, returns
// the exit status and throws UsageError on a bad command line, Error on a failure.
#pragma once

#include <string>
#include <vector>

namespace medialabc::cli {

/// `medialabc run`: the pipeline on input meshes (or a scene), into a result folder and/or a scene.
int Run(const std::vector<std::string>& args);

/// `medialabc query`: the myocardium at risk of obstructions, from a saved result folder.
int Query(const std::vector<std::string>& args);

/// `medialabc report`: the AHA 17-segment table, bull's-eye and one-page PDF of a saved result.
int Report(const std::vector<std::string>& args);

/// `medialabc check`: whether one mesh is usable, as JSON on stdout.
int Check(const std::vector<std::string>& args);

/// `medialabc mesh`: the surface of one label of a labelmap image, as a mesh file in LPS.
int Mesh(const std::vector<std::string>& args);

} // namespace medialabc::cli
