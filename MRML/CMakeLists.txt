# SPDX-License-Identifier: AGPL-3.0-or-later
# The MRML layer: the parameter node, node adapters (host data <-> core) and the Slicer scene folder.
# No Qt.
add_library(vtkSlicerMedialABCModuleMRML STATIC
  vtkMRMLMedialABCParameterNode.cxx
  vtkMRMLMedialABCScene.cxx
  vtkMRMLMedialABCSceneIO.cxx
  vtkMRMLMedialABCNodeAdapters.cxx
)
target_include_directories(vtkSlicerMedialABCModuleMRML PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtkSlicerMedialABCModuleMRML PUBLIC MedialABCIOBase vtkSlicerMedialABCModuleLogic)
set_target_properties(vtkSlicerMedialABCModuleMRML PROPERTIES POSITION_INDEPENDENT_CODE ON)
