# SPDX-License-Identifier: AGPL-3.0-or-later
include(GoogleTest)

add_library(MedialABCTestMeshes STATIC TestMeshes.cxx)
target_include_directories(MedialABCTestMeshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(MedialABCTestMeshes PUBLIC vtkSlicerMedialABCModuleLogic)

add_executable(MedialABCCoreTests TestHairShaving.cxx TestLogNormal.cxx TestMedialAxis.cxx)
target_link_libraries(MedialABCCoreTests PRIVATE MedialABCTestMeshes GTest::gtest_main)
gtest_discover_tests(MedialABCCoreTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cxx")
