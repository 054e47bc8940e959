# SPDX-License-Identifier: AGPL-3.0-or-later
# The MRML layer: the parameter node, the scene container, and its storage in Slicer 5's formats, one
# file pair per format as Slicer splits its storage nodes (the Scene.mrml file, models, markups,
# tables, colour tables).
# Below the logic: it uses only the core's types and the IO helpers of MedialABCIOBase. No Qt.
add_library(vtkSlicerMedialABCModuleMRML STATIC
  vtkMRMLMedialABCParameterNode.cxx
  vtkMRMLMedialABCScene.cxx
  vtkMRMLMedialABCSceneStorage.cxx
  vtkMRMLMedialABCModelStorage.cxx
  vtkMRMLMedialABCMarkupsJsonStorage.cxx
  vtkMRMLMedialABCTableStorage.cxx
  vtkMRMLMedialABCColorTableStorage.cxx
  vtkMRMLMedialABCStorageText.cxx
)
target_include_directories(vtkSlicerMedialABCModuleMRML PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtkSlicerMedialABCModuleMRML PUBLIC MedialABCIOBase MedialABCCore ${VTK_LIBRARIES} nlohmann_json::nlohmann_json)
set_target_properties(vtkSlicerMedialABCModuleMRML PROPERTIES POSITION_INDEPENDENT_CODE ON)
