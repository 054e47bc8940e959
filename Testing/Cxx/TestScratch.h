// SPDX-License-Identifier: AGPL-3.0-or-later
// A test process's scratch folder under the temporary directory, removed when the process ends.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <system_error>
#include <unistd.h>

namespace medialabc::testing {

/// The folder `prefix` + this process's id in the temporary directory, made if missing; it and what it
/// holds are removed when the process exits.
inline std::filesystem::path ScratchFolder(const std::string& prefix)
{
  struct Removers
  {
    std::set<std::filesystem::path> folders;
    ~Removers()
    {
      for (const std::filesystem::path& folder : folders)
      {
        std::error_code ignored;
        std::filesystem::remove_all(folder, ignored);
      }
    }
  };
  static Removers removers;
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / (prefix + std::to_string(getpid()));
  removers.folders.insert(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

} // namespace medialabc::testing
