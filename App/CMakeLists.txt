# SPDX-License-Identifier: AGPL-3.0-or-later
# The workbench: a Qt 5 + VTK host that loads its modules at run time (QPluginLoader) from
# lib/MedialABCWorkbench/modules, as Slicer loads loadable modules.
find_package(Qt5 REQUIRED COMPONENTS Widgets OpenGL Test)
find_package(VTK REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 InteractionStyle RenderingCore)

set(CMAKE_AUTOMOC ON)

# The window as a library, so that the GUI tests drive the same code as the executable.
add_library(MedialABCWorkbenchLib STATIC
  qMedialABCMainWindow.cxx
  qMedialABCMainWindow.h
  qMedialABCSceneView.cxx
  qMedialABCSceneView.h
)
target_include_directories(MedialABCWorkbenchLib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(MedialABCWorkbenchLib PUBLIC MedialABCHostInterface vtkSlicerMedialABCModuleLogic vtkSlicerMedialABCModuleMRML Qt5::Widgets Qt5::OpenGL VTK::GUISupportQt
  VTK::RenderingOpenGL2 VTK::InteractionStyle PRIVATE MedialABCPhantom)
vtk_module_autoinit(TARGETS MedialABCWorkbenchLib MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::GUISupportQt)

add_executable(MedialABCWorkbench Main.cxx)
target_link_libraries(MedialABCWorkbench PRIVATE MedialABCWorkbenchLib)
add_dependencies(MedialABCWorkbench qSlicerMedialABCModule)

if(MEDIALABC_BUILD_TESTING)
  add_subdirectory(${PROJECT_SOURCE_DIR}/Testing/GUI ${CMAKE_BINARY_DIR}/Testing/GUI)
endif()
