// SPDX-License-Identifier: AGPL-3.0-or-later
// The text files of a scene folder, written and read whole: Scene.mrml and the storages' .mrk.json,
// .tsv and .ctbl files.
#pragma once

#include <string>

namespace medialabc::mrml {

/// Writes `text` to `path` (bytes as given, no newline conversion); throws Error naming `path` on failure.
void WriteText(const std::string& path, const std::string& text);

/// The whole of `path`; throws Error naming it when it is missing, not a regular file, larger than
/// 64 MB (more than any scene's text file holds) or unreadable.
std::string ReadText(const std::string& path);

} // namespace medialabc::mrml
