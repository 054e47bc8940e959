# SPDX-License-Identifier: AGPL-3.0-or-later
# A header-only VTK module over the parameter node's header (see ../Logic/CMakeLists.txt).
# The scene class itself is not wrapped: its Write and Read report failures by throwing, which must not
# cross into Python; vtkMRMLMedialABCSceneIO (in the logic, wrapped there) returns false and keeps the message instead.
vtk_module_add_module(MedialABC::MRMLWrapping HEADER_ONLY
  HEADERS ${PROJECT_SOURCE_DIR}/MRML/vtkMRMLMedialABCParameterNode.h)
vtk_module_link(MedialABC::MRMLWrapping INTERFACE vtkSlicerMedialABCModuleMRML)
set_property(TARGET MRMLWrapping PROPERTY INCLUDE_DIRECTORIES
  ${PROJECT_SOURCE_DIR}/MRML
  ${PROJECT_SOURCE_DIR}/Logic/Core
  $<TARGET_PROPERTY:VTK::CommonCore,INTERFACE_INCLUDE_DIRECTORIES>)
