# SPDX-License-Identifier: AGPL-3.0-or-later
# Timings, not tests (no add_test): build/bin/MedialABCBenchmarks times every stage on a phantom,
# build/bin/MedialABCLabelmapBenchmarks times a labelmap to meshes,
# build/bin/medialabc-mcf-skeleton times CGAL's mean curvature flow skeleton for scripts/scaling.py.
find_package(benchmark REQUIRED)

# CGAL's skeletonization solves its sparse systems with Eigen only when CGAL_EIGEN3_ENABLED is set.
add_library(MedialABCMcfSkeleton STATIC McfSkeleton.cxx)
target_include_directories(MedialABCMcfSkeleton PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(MedialABCMcfSkeleton PRIVATE CGAL_EIGEN3_ENABLED)
target_link_libraries(MedialABCMcfSkeleton PUBLIC MedialABCCore PRIVATE CGAL::CGAL Eigen3::Eigen)

add_executable(MedialABCBenchmarks BenchmarkStages.cxx)
target_link_libraries(MedialABCBenchmarks PRIVATE vtkSlicerMedialABCModuleLogic MedialABCMcfSkeleton
  benchmark::benchmark)
target_compile_definitions(MedialABCBenchmarks PRIVATE
  MEDIALABC_PHANTOM_EXE="$<TARGET_FILE:medialabc-phantom>"
  MEDIALABC_DEFAULT_BENCH_DIR="${CMAKE_BINARY_DIR}/bench-phantom")
add_dependencies(MedialABCBenchmarks medialabc-phantom)

# A 512 x 512 x 300 labelmap of the phantom to its three meshes (from memory and from .nii.gz / .nrrd files).
add_executable(MedialABCLabelmapBenchmarks BenchmarkLabelmap.cxx)
target_link_libraries(MedialABCLabelmapBenchmarks PRIVATE vtkSlicerMedialABCModuleLogic MedialABCPhantomLabelmap
  benchmark::benchmark)
target_compile_definitions(MedialABCLabelmapBenchmarks PRIVATE
  MEDIALABC_DEFAULT_BENCH_DIR="${CMAKE_BINARY_DIR}/bench-phantom")

add_executable(medialabc-mcf-skeleton McfSkeletonTool.cxx)
target_link_libraries(medialabc-mcf-skeleton PRIVATE vtkSlicerMedialABCModuleLogic MedialABCMcfSkeleton)
