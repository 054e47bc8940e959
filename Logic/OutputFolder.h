// SPDX-License-Identifier: AGPL-3.0-or-later
// Output folders that never cost a user a file: where a result, a query answer or a scene may be
// written, and how it is put in place.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace medialabc {

/// What a run reads and writes besides the folder at hand.
struct OutputPolicy
{
  /// Write MedialABC's files into an existing folder that is not a MedialABC output, keeping its
  /// other files (only files of the names MedialABC writes are replaced).
  bool force = false;
  /// Files the run reads: a folder holding one (directly or deeper) is never an output. Names that
  /// are no file (a mesh given as data) are ignored.
  std::vector<std::string> inputs;
  /// Folders that may be neither the output nor inside it nor around it: the run's other outputs, a
  /// scene folder it reads.
  std::vector<std::string> apart;
};

/// The marker every MedialABC output folder holds: JSON with "generator" and "files" (the paths,
/// relative to the folder, that MedialABC wrote there). A folder holding it is MedialABC's own.
constexpr const char* kOutputManifest = ".medialabc-output.json";

/// Throws Error (one line naming `dir`) if `dir` cannot be the output under `policy`: it is a file,
/// a device or another non-folder; it holds an input; it is one of, inside or around `policy.apart`;
/// or it is an existing folder with files of its own and no manifest, and `policy.force` is not set.
/// Called before a long run so that its time is not wasted, and again by WriteOutputFolder.
void RequireOutputFolder(const std::string& dir, const OutputPolicy& policy);

/// Writes `dir` through `write(tmp)` into a fresh sibling `DIR.partial-PID` and puts it in place only
/// when `write` succeeded, so a failure leaves no folder that looks like a result and an earlier
/// result stays as it was:
/// - no folder, an empty one, or MedialABC's own with nothing else in it: swapped in one atomic
///   rename (Linux's RENAME_EXCHANGE; where the filesystem lacks it, two renames, and a run killed
///   between them is repaired by the next one);
/// - MedialABC's own with a user's files added, or with `force` a stranger's folder: MedialABC's
///   earlier files are removed and the new ones moved in one by one, the manifest last; every other
///   file stays.
/// `generator` goes into the manifest (e.g. "medialabc run"). Leftover `.partial-PID` / `.old-PID`
/// siblings of dead processes are cleaned up first (an `.old-PID` whose folder is missing is put back).
void WriteOutputFolder(const std::string& dir, const std::string& generator,
                       const std::function<void(const std::string&)>& write, const OutputPolicy& policy = {});

/// Removes `dir`'s leftover `.partial-PID` siblings of processes no longer running and puts back an
/// `.old-PID` whose folder is missing (a run killed between two renames); only folders that hold a
/// manifest, or nothing, are touched.
void CleanUpLeftovers(const std::string& dir);

} // namespace medialabc
