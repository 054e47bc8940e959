// SPDX-License-Identifier: AGPL-3.0-or-later
// Helpers shared by the libFuzzer targets: a scratch folder per process, whole-file I/O, --make-corpus.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <unistd.h>

namespace medialabc::fuzz {

/// A folder of this process's own under the temp directory, created on first use.
inline const std::string& Scratch()
{
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("medialabc-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

/// Replaces `path` with exactly `size` bytes from `data`; aborts if it cannot, since every later
/// input would then test nothing.
inline void WriteFile(const std::string& path, const void* data, std::size_t size)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), std::streamsize(size));
  if (!out.flush())
  {
    std::cerr << "cannot write the scratch file " << path << "\n";
    std::abort();
  }
}

/// The whole content of `path` (empty if it cannot be read).
inline std::string ReadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// With `--make-corpus DIR` on the command line: creates DIR, lets `make` fill it, and exits.
/// Called from LLVMFuzzerInitialize, which libFuzzer runs before it parses its own flags.
template <class Make>
void HandleMakeCorpus(int argc, char** argv, Make make)
{
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--make-corpus") == 0)
    {
      std::filesystem::create_directories(argv[i + 1]);
      make(std::string(argv[i + 1]));
      std::filesystem::remove_all(Scratch());
      std::exit(0);
    }
}

/// Aborts (a libFuzzer finding) unless `message` is one line that names `file`.
inline void RequireOneLineNaming(const std::string& message, const std::string& file)
{
  if (message.find(file) == std::string::npos || message.find('\n') != std::string::npos)
  {
    std::cerr << "error message breaks the one-line contract: " << message << "\n";
    std::abort();
  }
}

} // namespace medialabc::fuzz
