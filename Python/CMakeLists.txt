# SPDX-License-Identifier: AGPL-3.0-or-later
# Python bindings made with VTK's own wrapping (vtkWrapPython), as 3D Slicer wraps its logic classes:
#   medialabc.vtkSlicerMedialABCModuleLogic  -- the wrapped facade vtkSlicerMedialABCLogic and vtkMRMLMedialABCSceneIO
#   medialabc.vtkSlicerMedialABCModuleMRML   -- the wrapped vtkMRMLMedialABCParameterNode
#   medialabc                                -- Python/medialabc: errors as exceptions, numpy views
# Built into ${CMAKE_BINARY_DIR}/${MEDIALABC_PYTHON_DESTINATION} (PYTHONPATH for the build tree) and
# installed to the same path under the install prefix.
find_package(VTK REQUIRED COMPONENTS Python WrappingPythonCore)
include(GNUInstallDirs)

vtk_module_python_default_destination(_medialabc_python_destination)
set(MEDIALABC_PYTHON_DESTINATION "${_medialabc_python_destination}" CACHE STRING
  "Where the medialabc Python package goes, relative to the build tree and the install prefix")

# The wrapped module is a header-only VTK module over the static logic library, linked into exactly one
# Python extension: VTK's warning about shared Python modules over static VTK modules (several extensions
# holding copies of one library) does not apply.
set(BUILD_SHARED_LIBS ON)
set(_medialabc_module_files ${CMAKE_CURRENT_SOURCE_DIR}/Logic/vtk.module)
set(_medialabc_requested MedialABC::LogicWrapping)
if(TARGET vtkSlicerMedialABCModuleMRML)
  list(APPEND _medialabc_module_files ${CMAKE_CURRENT_SOURCE_DIR}/MRML/vtk.module)
  list(APPEND _medialabc_requested MedialABC::MRMLWrapping)
endif()
vtk_module_scan(
  MODULE_FILES ${_medialabc_module_files}
  REQUEST_MODULES ${_medialabc_requested}
  PROVIDES_MODULES _medialabc_modules
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES ${_medialabc_modules}
  PACKAGE MedialABC
  INSTALL_HEADERS OFF
  ENABLE_WRAPPING ON)
vtk_module_wrap_python(
  MODULES ${_medialabc_modules}
  TARGET MedialABC::Python
  PYTHON_PACKAGE medialabc
  MODULE_DESTINATION ${MEDIALABC_PYTHON_DESTINATION}
  LIBRARY_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)

# The pure-Python package beside the wrapped module, in the build tree and in the install tree.
set(_medialabc_package_files __init__.py)
foreach(f ${_medialabc_package_files})
  configure_file(medialabc/${f} ${CMAKE_BINARY_DIR}/${MEDIALABC_PYTHON_DESTINATION}/medialabc/${f} COPYONLY)
  install(FILES medialabc/${f} DESTINATION ${MEDIALABC_PYTHON_DESTINATION}/medialabc COMPONENT python)
endforeach()

# The scripted module tests and the examples' test (testing is enabled here because this folder is
# added before the top level enables it).
if(MEDIALABC_BUILD_TESTING)
  enable_testing()
  set(MEDIALABC_PYTHONPATH ${CMAKE_BINARY_DIR}/${MEDIALABC_PYTHON_DESTINATION})
  add_subdirectory(${PROJECT_SOURCE_DIR}/Testing/Python ${CMAKE_BINARY_DIR}/Testing/Python)
endif()
