# SPDX-License-Identifier: AGPL-3.0-or-later
add_executable(medialabc medialabc.cxx)
target_link_libraries(medialabc PRIVATE vtkSlicerMedialABCModuleLogic)

# The 3D Slicer CLI module (SlicerExecutionModel: --xml, LPS .vtp models, RAS points, return parameters).
add_executable(MedialABCTerritories MedialABCTerritories.cxx)
target_link_libraries(MedialABCTerritories PRIVATE vtkSlicerMedialABCModuleLogic)
target_compile_definitions(MedialABCTerritories PRIVATE MEDIALABC_VERSION="${PROJECT_VERSION}")
