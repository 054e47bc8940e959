# SPDX-License-Identifier: AGPL-3.0-or-later
add_executable(medialabc medialabc.cxx)
target_link_libraries(medialabc PRIVATE vtkSlicerMedialABCModuleMRML)

# The 3D Slicer CLI module (SlicerExecutionModel: --xml, LPS .vtp models, RAS points, return parameters).
add_executable(MedialABCTerritories MedialABCTerritories.cxx)
target_link_libraries(MedialABCTerritories PRIVATE vtkSlicerMedialABCModuleLogic)
target_compile_definitions(MedialABCTerritories PRIVATE MEDIALABC_VERSION="${PROJECT_VERSION}")
# Slicer runs every executable of a module folder with --xml: the module gets a folder of its own.
add_custom_command(TARGET MedialABCTerritories POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/slicer-modules
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:MedialABCTerritories> ${CMAKE_BINARY_DIR}/slicer-modules/)
