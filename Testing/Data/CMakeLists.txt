# SPDX-License-Identifier: AGPL-3.0-or-later
# Synthetic heart phantom with ground truth: generator executable and the truth/scoring library.

add_library(MedialABCPhantomTruth STATIC PhantomTruth.cxx)
target_include_directories(MedialABCPhantomTruth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(MedialABCPhantomTruth PUBLIC nlohmann_json::nlohmann_json)

add_executable(medialabc-phantom PhantomGenerator.cxx)
target_link_libraries(medialabc-phantom PRIVATE MedialABCPhantomTruth
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry)
vtk_module_autoinit(TARGETS medialabc-phantom MODULES
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry)

# The same surface at another density (CGAL isotropic remeshing or midpoint subdivision).
add_executable(medialabc-remesh Remesh.cxx)
target_link_libraries(medialabc-remesh PRIVATE vtkSlicerMedialABCModuleLogic)
vtk_module_autoinit(TARGETS medialabc-remesh MODULES VTK::IOGeometry)
