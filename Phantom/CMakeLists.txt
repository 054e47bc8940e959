# SPDX-License-Identifier: AGPL-3.0-or-later
# Synthetic heart phantom with ground truth: the truth/scoring library (no VTK), the generator library
# that tests, benchmarks and the workbench's sample case link, and the medialabc-phantom executable.

add_library(MedialABCPhantomTruth STATIC PhantomTruth.cxx)
target_include_directories(MedialABCPhantomTruth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(MedialABCPhantomTruth PUBLIC nlohmann_json::nlohmann_json)

# Only PhantomGenerator.h and PhantomTruth.h are meant for users; the other headers are internal.
add_library(MedialABCPhantom STATIC
  CoronaryTree.cxx
  ImplicitSurface.cxx
  LvShell.cxx
  MeshChecks.cxx
  PhantomDefects.cxx
  PhantomGenerator.cxx
  PhantomMesh.cxx
  TruthJson.cxx
  TubeClearance.cxx
  TubeSurface.cxx
)
target_link_libraries(MedialABCPhantom PUBLIC MedialABCPhantomTruth VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersCore VTK::IOGeometry)
vtk_module_autoinit(TARGETS MedialABCPhantom MODULES
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry)

# The phantom as a labelmap (with an aortic root), written with ITK's image writers.
add_library(MedialABCPhantomLabelmap STATIC AorticRoot.cxx PhantomLabelmap.cxx)
target_link_libraries(MedialABCPhantomLabelmap PUBLIC MedialABCPhantom PRIVATE ${ITK_LIBRARIES}
  VTK::ImagingStencil)
target_include_directories(MedialABCPhantomLabelmap SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})

add_executable(medialabc-phantom PhantomMain.cxx)
target_link_libraries(medialabc-phantom PRIVATE MedialABCPhantomLabelmap vtkSlicerMedialABCModuleLogic)

# The same surface at another density (CGAL isotropic remeshing or midpoint subdivision).
add_executable(medialabc-remesh Remesh.cxx)
target_link_libraries(medialabc-remesh PRIVATE vtkSlicerMedialABCModuleLogic)
vtk_module_autoinit(TARGETS medialabc-remesh MODULES VTK::IOGeometry)
