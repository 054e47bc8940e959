// SPDX-License-Identifier: AGPL-3.0-or-later
// Checks made on input files before any is read: readable at all, and small enough for this machine.
#pragma once

#include <string>
#include <vector>

namespace medialabc {

/// Returns `path`, or throws the reader's own one-line reason (missing, a directory, empty).
const std::string& RequireReadable(const std::string& path);

/// Memory the machine can still give (MemAvailable of /proc/meminfo, else the free physical pages), bytes.
double AvailableMemoryBytes();

/// Throws Error naming the last file if the meshes together would need more memory than is available
/// (about 2.5 kB per input triangle, estimated from the file sizes and STL headers).
void RequireMemory(const std::vector<std::string>& files);

} // namespace medialabc
