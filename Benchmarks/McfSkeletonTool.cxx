// SPDX-License-Identifier: AGPL-3.0-or-later
// `medialabc-mcf-skeleton MESH`: prints the milliseconds CGAL's mean curvature flow skeleton takes
// on MESH (after merging duplicate vertices, not timed), for scripts/scaling.py. The skeleton's
// size goes to stderr. Exit status 1 with one line on stderr on failure.
#include "McfSkeleton.h"
#include "MedialABCIO.h"
#include "MeshCheck.h"
#include "ProcessAllocator.h"

#include <chrono>
#include <iostream>

using namespace medialabc;

int main(int argc, char** argv)
{
  medialabc::ConfigureProcessAllocator(); // the same allocator as `medialabc`, for a like-for-like comparison
  if (argc != 2)
  {
    std::cerr << "usage: medialabc-mcf-skeleton MESH\n";
    return 2;
  }
  try
  {
    MeshDiagnostics diag;
    const McfSkeleton mcf(CleanMesh(ReadSurfaceMesh(argv[1]), diag), argv[1]);
    const auto start = std::chrono::steady_clock::now();
    const McfSkeletonSize size = mcf.Extract();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << ms << std::endl;
    std::cerr << "skeleton: " << size.vertices << " vertices, " << size.edges << " edges" << std::endl;
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "medialabc-mcf-skeleton: " << e.what() << std::endl;
    return 1;
  }
}
