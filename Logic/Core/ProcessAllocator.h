// SPDX-License-Identifier: AGPL-3.0-or-later
// How MedialABC's own executables set up glibc's malloc for the pipeline's allocation pattern: a few
// large, short-lived blocks per stage (TetGen's pools, the tets, the trees) on two threads.
#pragma once

namespace medialabc {

/// Called first in the main() of MedialABC's executables (the CLI, the workbench, the Slicer CLI
/// module, the benchmarks), never by the libraries: a host's allocator is the host's to set. With
/// glibc it
/// - keeps every thread in one malloc arena (M_ARENA_MAX 1): the arteries' threads reuse the memory
///   the others freed instead of faulting in arenas of their own;
/// - serves blocks up to 64 MB from the heap and keeps up to 1 GB of freed heap (M_MMAP_THRESHOLD,
///   M_TRIM_THRESHOLD): a stage's freed blocks are reused by the next, or by the next run in an
///   interactive session, rather than unmapped and faulted in again page by page;
/// - asks for transparent huge pages on the first 512 MB of the heap (madvise MADV_HUGEPAGE, the
///   same advice as glibc's own `glibc.malloc.hugetlb=1` tunable): on a virtual machine each 4 KB
///   page fault costs microseconds, and a run faults in some 100 MB.
/// Address space only: nothing is touched, so the resident size grows only by the rounding to
/// 2 MB pages. Every step is advice; where one fails (another libc, no transparent huge pages, a
/// strict overcommit policy), malloc simply keeps its defaults. Idempotent.
void ConfigureProcessAllocator();

} // namespace medialabc
