# SPDX-License-Identifier: AGPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(MedialABC VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(MEDIALABC_BUILD_TESTING "Build the tests" ON)

add_compile_options(-Wall -Wextra)

# ccache, where installed, makes the several build trees of a working copy cheap (optional).
find_program(MEDIALABC_CCACHE ccache)
if(MEDIALABC_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${MEDIALABC_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MEDIALABC_CCACHE})
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(MPI COMPONENTS C) # Debian's VTK links VTK::mpi to MPI::MPI_C
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel FiltersCore FiltersGeneral FiltersModeling FiltersSources
  ImagingCore IOGeometry IOLegacy IOPLY IOXML RenderingCore RenderingOpenGL2
  RenderingFreeType InteractionStyle IOImage ImagingStencil)
# ITK reads NRRD and MetaImage labelmaps with their direction matrix (VTK 9.1's readers drop it); its
# writers (NIfTI too) write the phantom's labelmaps.
find_package(ITK 5 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONRRD ITKIOMeta ITKIONIFTI)
find_package(OpenMesh REQUIRED CONFIG) # the decimation of labelmap surfaces (CONFIG: not CGAL's FindOpenMesh)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)

add_subdirectory(Logic)
add_subdirectory(MRML)
add_subdirectory(Report)
add_subdirectory(CLI)
# Python bindings with VTK's own wrapping (Python/): on where Python 3, VTK's wrapping tools and VTK's Python
# modules are found (Debian: /usr/bin/python3; pass -DPython3_EXECUTABLE=/usr/bin/python3 beside a pyenv).
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(_medialabc_python_default OFF)
if(Python3_FOUND AND TARGET VTK::WrapPython AND TARGET VTK::WrapPythonInit)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import vtkmodules.vtkCommonCore"
                  RESULT_VARIABLE _medialabc_python_vtk OUTPUT_QUIET ERROR_QUIET)
  if(_medialabc_python_vtk EQUAL 0)
    set(_medialabc_python_default ON)
  else()
    message(STATUS "MedialABC: ${Python3_EXECUTABLE} cannot import vtkmodules: Python bindings off by default")
  endif()
endif()
option(MEDIALABC_BUILD_PYTHON "Build the Python bindings (medialabc package), their tests and examples" ${_medialabc_python_default})
if(MEDIALABC_BUILD_PYTHON)
  add_subdirectory(Python)
endif()
add_subdirectory(Phantom)
option(MEDIALABC_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
if(MEDIALABC_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()

# The Qt host application and the module panel (App/, Widgets/), on when Qt 5 and VTK's GUISupportQt are there.
find_package(Qt5 QUIET COMPONENTS Widgets OpenGL Test)
find_file(MEDIALABC_QVTK_HEADER QVTKOpenGLNativeWidget.h PATH_SUFFIXES vtk-${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION})
set(MEDIALABC_GUI_DEFAULT OFF)
if(Qt5_FOUND AND MEDIALABC_QVTK_HEADER)
  set(MEDIALABC_GUI_DEFAULT ON)
endif()
option(MEDIALABC_BUILD_GUI "Build the workbench application and the MedialABC module panel (Qt 5)" ${MEDIALABC_GUI_DEFAULT})

if(MEDIALABC_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(Testing/Cxx)
  add_subdirectory(Testing/SlicerCLI)
  add_subdirectory(Testing/Workflow)
endif()

if(MEDIALABC_BUILD_GUI)
  add_subdirectory(Host)
  add_subdirectory(Widgets)
  add_subdirectory(App)
endif()
