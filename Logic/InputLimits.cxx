// SPDX-License-Identifier: AGPL-3.0-or-later
#include "InputLimits.h"

#include "MedialABCIO.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace medialabc {

namespace {

/// Faces a mesh file holds at most: a binary STL says so in its header; other formats need at
/// least ~20 bytes per triangle (binary PLY/VTP, compressed), text formats far more.
double FaceBound(const std::string& path)
{
  std::error_code ec;
  const double bytes = double(std::filesystem::file_size(path, ec));
  if (ec)
    return 0.0;
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, 84);
  const bool binaryStl = in.gcount() == 84 && std::string(head, 5) != "solid" &&
                         std::filesystem::path(path).extension() == ".stl";
  if (binaryStl)
  {
    std::uint32_t count = 0;
    std::memcpy(&count, head + 80, 4);
    return std::min(double(count), bytes / 50.0);
  }
  return bytes / 20.0;
}

} // namespace

/// The file itself, or the reader's own clear error (missing, a directory, a FIFO or device, empty) before any estimate.
const std::string& RequireReadable(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) == 0)
    (void)ReadSurfaceMesh(path); // throws the one-line reason
  return path;
}

double AvailableMemoryBytes()
{
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;)
  {
    double kb = 0;
    meminfo >> kb;
    if (key == "MemAvailable:")
      return kb * 1024.0;
    meminfo.ignore(64, '\n');
  }
  return double(sysconf(_SC_AVPHYS_PAGES)) * double(sysconf(_SC_PAGESIZE)); // no /proc/meminfo
}

/// Refuses, before reading anything, a set of meshes the machine cannot hold: a run needs about
/// 2.5 kB per input triangle (measured: 204 MB for the 94k-face phantom, 1.4 GB for 750k faces).
void RequireMemory(const std::vector<std::string>& files)
{
  double faces = 0.0;
  for (const std::string& f : files)
    faces += FaceBound(f);
  const double needed = 50e6 + 2500.0 * faces;
  const double available = AvailableMemoryBytes();
  if (needed > 0.9 * available)
  {
    std::ostringstream msg;
    msg.precision(3);
    msg << files.back() << ": too large: up to " << faces << " triangles in all would need about " << needed / 1e9
        << " GB, and " << available / 1e9 << " GB are available";
    throw Error(msg.str());
  }
}

} // namespace medialabc
