# SPDX-License-Identifier: AGPL-3.0-or-later
add_executable(medialabc medialabc.cxx
  CheckCommand.cxx
  Commands.h
  MeshCommand.cxx
  MeshOptions.cxx
  MeshOptions.h
  QueryCommand.cxx
  ReportCommand.cxx
  RunCommand.cxx
)
target_link_libraries(medialabc PRIVATE vtkSlicerMedialABCModuleLogic)
target_compile_definitions(medialabc PRIVATE MEDIALABC_VERSION="${PROJECT_VERSION}")
# `medialabc report` and run --sensitivity draw with the report library (Report/: QtGui and VTK's rendering).
if(TARGET MedialABCReport)
  target_compile_definitions(medialabc PRIVATE MEDIALABC_REPORT_QT)
  target_sources(medialabc PRIVATE OffscreenGui.cxx)
  target_link_libraries(medialabc PRIVATE MedialABCReport)
endif()

# The 3D Slicer CLI module (SlicerExecutionModel: --xml, LPS .vtp models, RAS points, return parameters).
# Its XML description lives in MedialABCTerritories.xml and is embedded at build time.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/MedialABCTerritories.xml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/MedialABCTerritories.xml _xml)
string(CONFIGURE "${_xml}" MEDIALABC_TERRITORIES_XML @ONLY)
configure_file(MedialABCTerritoriesXml.h.in ${CMAKE_CURRENT_BINARY_DIR}/MedialABCTerritoriesXml.h @ONLY)
add_executable(MedialABCTerritories MedialABCTerritories.cxx)
target_include_directories(MedialABCTerritories PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(MedialABCTerritories PRIVATE vtkSlicerMedialABCModuleLogic)
# Slicer runs every executable of a module folder with --xml: the module gets a folder of its own.
add_custom_command(TARGET MedialABCTerritories POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/slicer-modules
  COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:MedialABCTerritories> ${CMAKE_BINARY_DIR}/slicer-modules/)
