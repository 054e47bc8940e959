# SPDX-License-Identifier: AGPL-3.0-or-later
# The contract between the workbench (App/) and its loadable modules (Widgets/): one header of Qt and VTK
# types, which both sides link and neither owns.
find_package(Qt5 REQUIRED COMPONENTS Core Gui)

add_library(MedialABCHostInterface INTERFACE)
target_sources(MedialABCHostInterface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/qMedialABCHostInterface.h)
target_include_directories(MedialABCHostInterface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(MedialABCHostInterface INTERFACE Qt5::Core Qt5::Gui VTK::CommonCore)
