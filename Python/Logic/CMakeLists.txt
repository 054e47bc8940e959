# SPDX-License-Identifier: AGPL-3.0-or-later
# A header-only VTK module over the facade's and the scene folder I/O's headers: vtk_module_wrap_python
# wraps the classes of VTK modules, and the classes themselves stay compiled in the
# vtkSlicerMedialABCModuleLogic library they belong to.
vtk_module_add_module(MedialABC::LogicWrapping HEADER_ONLY
  HEADERS ${PROJECT_SOURCE_DIR}/Logic/vtkSlicerMedialABCLogic.h ${PROJECT_SOURCE_DIR}/Logic/vtkMRMLMedialABCSceneIO.h)
vtk_module_link(MedialABC::LogicWrapping INTERFACE vtkSlicerMedialABCModuleLogic)
# The wrapping tools parse the header with the module target's own INCLUDE_DIRECTORIES, which an
# INTERFACE target only has when set explicitly.
set_property(TARGET LogicWrapping PROPERTY INCLUDE_DIRECTORIES
  ${PROJECT_SOURCE_DIR}/Logic
  ${PROJECT_SOURCE_DIR}/Logic/Core
  $<TARGET_PROPERTY:VTK::CommonCore,INTERFACE_INCLUDE_DIRECTORIES>)
