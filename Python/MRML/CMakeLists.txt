# SPDX-License-Identifier: AGPL-3.0-or-later
# A header-only VTK module over the parameter node's and the scene I/O's headers (see ../Logic/CMakeLists.txt).
# The scene class itself is not wrapped: its Write and Read report failures by throwing, which must not
# cross into Python; vtkMRMLMedialABCSceneIO returns false and keeps the message instead.
vtk_module_add_module(MedialABC::MRMLWrapping HEADER_ONLY
  HEADERS ${PROJECT_SOURCE_DIR}/MRML/vtkMRMLMedialABCParameterNode.h ${PROJECT_SOURCE_DIR}/MRML/vtkMRMLMedialABCSceneIO.h)
vtk_module_link(MedialABC::MRMLWrapping INTERFACE vtkSlicerMedialABCModuleMRML)
set_property(TARGET MRMLWrapping PROPERTY INCLUDE_DIRECTORIES
  ${PROJECT_SOURCE_DIR}/MRML
  ${PROJECT_SOURCE_DIR}/Logic
  ${PROJECT_SOURCE_DIR}/Logic/Core
  $<TARGET_PROPERTY:VTK::CommonCore,INTERFACE_INCLUDE_DIRECTORIES>)
