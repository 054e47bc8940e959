# SPDX-License-Identifier: AGPL-3.0-or-later
# The module panel (qSlicerMedialABCModuleWidgets) and, on top, the loadable module the workbench
# finds at run time in lib/MedialABCWorkbench/modules (a Qt plugin, not linked into the host).
find_package(Qt5 REQUIRED COMPONENTS Widgets)
find_package(VTK REQUIRED COMPONENTS FiltersGeneral FiltersGeometry RenderingCore)

set(CMAKE_AUTOMOC ON)
# The panel's layout is in Qt Designer files (Resources/UI, one per section), its icon in a .qrc.
set(CMAKE_AUTOUIC ON)
set(CMAKE_AUTOUIC_SEARCH_PATHS ${CMAKE_CURRENT_SOURCE_DIR}/Resources/UI)
set(CMAKE_AUTORCC ON)

add_library(qSlicerMedialABCModuleWidgets STATIC
  qSlicerMedialABCBullseyeView.cxx
  qSlicerMedialABCBullseyeView.h
  qSlicerMedialABCCollapsibleSection.cxx
  qSlicerMedialABCCollapsibleSection.h
  qSlicerMedialABCDemoCase.cxx
  qSlicerMedialABCDemoCase.h
  qSlicerMedialABCInputsWidget.cxx
  qSlicerMedialABCInputsWidget.h
  qSlicerMedialABCModuleWidget.cxx
  qSlicerMedialABCModuleWidget.h
  qSlicerMedialABCModuleWidgetPicking.cxx
  qSlicerMedialABCModuleWidgetReport.cxx
  qSlicerMedialABCObstructionsWidget.cxx
  qSlicerMedialABCObstructionsWidget.h
  qSlicerMedialABCPipelineRunner.cxx
  qSlicerMedialABCPipelineRunner.h
  qSlicerMedialABCPlotWidgets.cxx
  qSlicerMedialABCPlotWidgets.h
  qSlicerMedialABCReportWidget.cxx
  qSlicerMedialABCReportWidget.h
  qSlicerMedialABCSceneNodes.cxx
  qSlicerMedialABCSceneNodes.h
  qSlicerMedialABCSegmentationDialog.cxx
  qSlicerMedialABCSegmentationDialog.h
  qSlicerMedialABCSegmentTreeWidget.cxx
  qSlicerMedialABCSegmentTreeWidget.h
  qSlicerMedialABCThresholdsWidget.cxx
  qSlicerMedialABCThresholdsWidget.h
  qSlicerMedialABCViewWidget.cxx
  qSlicerMedialABCViewWidget.h
  Resources/UI/qSlicerMedialABCInputsWidget.ui
  Resources/UI/qSlicerMedialABCModuleWidget.ui
  Resources/UI/qSlicerMedialABCObstructionsWidget.ui
  Resources/UI/qSlicerMedialABCReportWidget.ui
  Resources/UI/qSlicerMedialABCSegmentTreeWidget.ui
  Resources/UI/qSlicerMedialABCThresholdsWidget.ui
  Resources/UI/qSlicerMedialABCViewWidget.ui
  Resources/qSlicerMedialABCModule.qrc
)
# The host's module interface (header only).
target_include_directories(qSlicerMedialABCModuleWidgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qSlicerMedialABCModuleWidgets PUBLIC MedialABCHostInterface)
target_link_libraries(qSlicerMedialABCModuleWidgets PUBLIC vtkSlicerMedialABCModuleLogic vtkSlicerMedialABCModuleMRML MedialABCReport Qt5::Widgets VTK::FiltersGeneral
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
