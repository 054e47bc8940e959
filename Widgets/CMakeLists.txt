# SPDX-License-Identifier: AGPL-3.0-or-later
# The module panel (qSlicerMedialABCModuleWidgets) and, on top, the loadable module the workbench
# finds at run time in lib/MedialABCWorkbench/modules (a Qt plugin, not linked into the host).
find_package(Qt5 REQUIRED COMPONENTS Widgets)
find_package(VTK REQUIRED COMPONENTS FiltersGeneral FiltersGeometry RenderingCore)

set(CMAKE_AUTOMOC ON)

add_library(qSlicerMedialABCModuleWidgets STATIC
  qSlicerMedialABCModuleWidget.cxx
  qSlicerMedialABCModuleWidget.h
  qSlicerMedialABCPipelineRunner.cxx
  qSlicerMedialABCPipelineRunner.h
  qSlicerMedialABCPlotWidgets.cxx
  qSlicerMedialABCPlotWidgets.h
)
# The host's module interface (header only).
target_include_directories(qSlicerMedialABCModuleWidgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qSlicerMedialABCModuleWidgets PUBLIC MedialABCHostInterface)
target_link_libraries(qSlicerMedialABCModuleWidgets PUBLIC vtkSlicerMedialABCModuleMRML Qt5::Widgets VTK::FiltersGeneral
  VTK::FiltersGeometry VTK::RenderingCore)
set_target_properties(qSlicerMedialABCModuleWidgets PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(qSlicerMedialABCModule MODULE
  qSlicerMedialABCModule.cxx
  qSlicerMedialABCModule.h
  qSlicerMedialABCModule.json
)
target_link_libraries(qSlicerMedialABCModule PRIVATE qSlicerMedialABCModuleWidgets)
set_target_properties(qSlicerMedialABCModule PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/MedialABCWorkbench/modules
  PREFIX "")
