// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ProcessAllocator.h"

#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace medialabc {

void ConfigureProcessAllocator()
{
#if defined(__GLIBC__)
  static bool done = false;
  if (done)
    return;
  done = true;
  constexpr std::size_t kMB = std::size_t(1) << 20;
  constexpr std::size_t kReserve = 512 * kMB, kHugePage = 2 * kMB;
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, int(64 * kMB));
  mallopt(M_TRIM_THRESHOLD, int(1024 * kMB));
#if defined(MADV_HUGEPAGE)
  // Grow the heap once by the reserve (M_TOP_PAD: each growth adds that much beyond the request),
  // advise the new range, and hand the block back: it stays the heap's free top (below the trim
  // threshold), from which the next allocations are carved.
  void* const end = sbrk(0);
  mallopt(M_TOP_PAD, int(kReserve));
  if (void* block = std::malloc(32 * kMB))
  {
    const std::uintptr_t from = (reinterpret_cast<std::uintptr_t>(end) + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t to = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHugePage - 1);
    if (end != reinterpret_cast<void*>(-1) && to > from)
      madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE); // advice: no error to handle
    std::free(block);
  }
  mallopt(M_TOP_PAD, int(128 * 1024)); // glibc's default again for later growths
#endif
#endif
}

} // namespace medialabc
