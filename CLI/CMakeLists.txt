# SPDX-License-Identifier: AGPL-3.0-or-later
add_executable(medialabc medialabc.cxx)
target_link_libraries(medialabc PRIVATE vtkSlicerMedialABCModuleLogic)
