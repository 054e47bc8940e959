# SPDX-License-Identifier: AGPL-3.0-or-later
# The clinical report (issue 17) drawn with QtGui (QPainter on a QImage, QPdfWriter) and VTK's off-screen
# rendering: what `medialabc report` and `run --sensitivity` write and what the workbench shows and
# exports. Built when Qt 5 Gui is found; its 3D view needs an X display, which Xlib is asked for first.
find_package(Qt5 QUIET COMPONENTS Gui)
find_package(X11 QUIET)
if(NOT Qt5Gui_FOUND)
  message(STATUS "MedialABC: Qt 5 Gui not found: no report library (medialabc report refuses to run)")
  return()
endif()
find_package(VTK REQUIRED COMPONENTS FiltersGeometry RenderingCore RenderingOpenGL2)
add_library(MedialABCReport STATIC
  Bullseye.cxx
  Bullseye.h
  ReportData.cxx
  ReportData.h
  ReportPages.cxx
  ReportPages.h
  ReportView3D.cxx
  ReportView3D.h
  SensitivityPlot.cxx
  SensitivityPlot.h
)
target_include_directories(MedialABCReport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(MedialABCReport PUBLIC vtkSlicerMedialABCModuleLogic Qt5::Gui VTK::FiltersGeometry VTK::RenderingCore
  VTK::RenderingOpenGL2)
target_compile_definitions(MedialABCReport PRIVATE MEDIALABC_VERSION="${PROJECT_VERSION}")
set_target_properties(MedialABCReport PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(X11_FOUND)
  target_compile_definitions(MedialABCReport PRIVATE MEDIALABC_REPORT_X11)
  target_link_libraries(MedialABCReport PRIVATE X11::X11)
endif()
# The 3D view's render window comes from VTK's object factory, registered where it is created.
vtk_module_autoinit(TARGETS MedialABCReport MODULES VTK::RenderingOpenGL2)
