// SPDX-License-Identifier: AGPL-3.0-or-later
// ConfigureProcessAllocator (glibc): afterwards a block of tens of MB comes from the heap, not from a
// mapping of its own; a second thread allocates from the same heap; and the heap's first 512 MB carry
// the huge-page advice. ctest runs each test in a process of its own, so the settings stay here.
#include "ProcessAllocator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

using namespace medialabc;

namespace {

/// The /proc/self/smaps entry (header line and fields) of the mapping that holds `p`.
std::string MappingOf(const void* p)
{
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream smaps("/proc/self/smaps");
  std::string line, entry;
  bool inside = false;
  while (std::getline(smaps, line))
  {
    std::uintptr_t from = 0, to = 0;
    char dash = 0;
    std::istringstream header(line);
    if (header >> std::hex >> from >> dash >> to && dash == '-' && line.find(':') > line.find(' '))
    {
      if (inside)
        return entry;
      inside = from <= at && at < to;
      entry.clear();
    }
    if (inside)
      entry += line + "\n";
  }
  return inside ? entry : std::string();
}

} // namespace

#if defined(__GLIBC__)
TEST(ProcessAllocator, LargeBlocksComeFromTheAdvisedHeapOnEveryThread)
{
  ConfigureProcessAllocator();
  ConfigureProcessAllocator(); // idempotent

  const std::size_t mapped = mallinfo2().hblkhd;
  void* big = std::malloc(40u << 20); // above glibc's default mmap threshold (128 KB .. 32 MB)
  ASSERT_NE(big, nullptr);
  EXPECT_EQ(mallinfo2().hblkhd, mapped) << "a 40 MB block was mapped on its own";
  // Its middle (its first bytes may lie below the first 2 MB boundary the advice starts at).
  const std::string heap = MappingOf(static_cast<char*>(big) + (20u << 20));
  EXPECT_NE(heap.find("[heap]"), std::string::npos) << heap;

  void* fromThread = nullptr;
  std::thread([&] { fromThread = std::malloc(1u << 20); }).join();
  ASSERT_NE(fromThread, nullptr);
  EXPECT_NE(MappingOf(fromThread).find("[heap]"), std::string::npos)
    << "a second thread allocated outside the main heap (an arena of its own)";

  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(thp, mode);
  if (thp && mode.find("[never]") == std::string::npos) // a kernel with transparent huge pages on request
  {
    std::istringstream fields(heap.substr(heap.find("VmFlags:")));
    std::string flag;
    bool advised = false;
    while (fields >> flag)
      advised = advised || flag == "hg";
    EXPECT_TRUE(advised) << "no MADV_HUGEPAGE on the heap:\n" << heap;
  }
  std::free(fromThread);
  std::free(big);
}
#endif
