# SPDX-License-Identifier: AGPL-3.0-or-later
# GUI tests (label gui): the workbench's --demo --screenshot, a QTest-driven session through the
# panel, and File > Open segmentation. They need an X server with OpenGL: under xvfb-run (Mesa's llvmpipe) where it is installed.
find_package(Qt5 REQUIRED COMPONENTS Test Widgets)
set(CMAKE_AUTOMOC ON)

find_program(MEDIALABC_XVFB_RUN xvfb-run)
set(gui_launcher)
if(MEDIALABC_XVFB_RUN)
  set(gui_launcher ${MEDIALABC_XVFB_RUN} -a -s "-screen 0 1920x1200x24")
endif()
set(gui_output ${CMAKE_BINARY_DIR}/Testing/GUI/output)
file(MAKE_DIRECTORY ${gui_output})

add_executable(MedialABCScreenshotTest MedialABCScreenshotTest.cxx)
target_link_libraries(MedialABCScreenshotTest PRIVATE Qt5::Test Qt5::Gui)
target_compile_definitions(MedialABCScreenshotTest PRIVATE
  MEDIALABC_WORKBENCH="$<TARGET_FILE:MedialABCWorkbench>" MEDIALABC_TEST_OUTPUT_DIR="${gui_output}")
add_dependencies(MedialABCScreenshotTest MedialABCWorkbench)
add_test(NAME gui_demo_screenshot COMMAND ${gui_launcher} $<TARGET_FILE:MedialABCScreenshotTest>)

add_executable(MedialABCWidgetTest MedialABCWidgetTest.cxx)
target_link_libraries(MedialABCWidgetTest PRIVATE MedialABCWorkbenchLib Qt5::Test)
target_compile_definitions(MedialABCWidgetTest PRIVATE
  MEDIALABC_MODULES_DIR="${CMAKE_BINARY_DIR}/lib/MedialABCWorkbench/modules"
  MEDIALABC_PHANTOM="$<TARGET_FILE:medialabc-phantom>" MEDIALABC_CLI="$<TARGET_FILE:medialabc>"
  MEDIALABC_TEST_OUTPUT_DIR="${gui_output}")
add_dependencies(MedialABCWidgetTest qSlicerMedialABCModule medialabc-phantom medialabc)
add_test(NAME gui_panel_session COMMAND ${gui_launcher} $<TARGET_FILE:MedialABCWidgetTest>)

# File > Open segmentation: a .seg.nrrd written by the test, the label dialog, the meshes, a run.
add_executable(MedialABCSegmentationTest MedialABCSegmentationTest.cxx)
target_link_libraries(MedialABCSegmentationTest PRIVATE MedialABCWorkbenchLib Qt5::Test)
target_compile_definitions(MedialABCSegmentationTest PRIVATE
  MEDIALABC_MODULES_DIR="${CMAKE_BINARY_DIR}/lib/MedialABCWorkbench/modules" MEDIALABC_TEST_OUTPUT_DIR="${gui_output}")
add_dependencies(MedialABCSegmentationTest qSlicerMedialABCModule)
add_test(NAME gui_open_segmentation COMMAND ${gui_launcher} $<TARGET_FILE:MedialABCSegmentationTest>)

set_tests_properties(gui_demo_screenshot gui_panel_session gui_open_segmentation PROPERTIES LABELS gui TIMEOUT 1800 RESOURCE_LOCK gui_sample)
