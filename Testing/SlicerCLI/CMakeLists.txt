# SPDX-License-Identifier: AGPL-3.0-or-later
# The 3D Slicer CLI module MedialABCTerritories: its --xml description, a run on the phantom with the
# arguments Slicer passes (compared with `medialabc run` and `medialabc query`), bad input, and the labelmap
# volume input.
if(Python3_EXECUTABLE)
  set(MEDIALABC_SLICER_CLI_PYTHON ${Python3_EXECUTABLE})
else()
  set(MEDIALABC_SLICER_CLI_PYTHON /usr/bin/python3) # Debian's, with python3-vtk9
endif()
set(script ${CMAKE_CURRENT_SOURCE_DIR}/test_slicer_cli.py)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)

add_test(NAME slicer_cli.xml COMMAND ${MEDIALABC_SLICER_CLI_PYTHON} ${script} xml ${CMAKE_BINARY_DIR}/bin ${work})
add_test(NAME slicer_cli.prepare COMMAND ${MEDIALABC_SLICER_CLI_PYTHON} ${script} prepare ${CMAKE_BINARY_DIR}/bin ${work})
add_test(NAME slicer_cli.phantom COMMAND ${MEDIALABC_SLICER_CLI_PYTHON} ${script} phantom ${CMAKE_BINARY_DIR}/bin ${work})
add_test(NAME slicer_cli.bad_input COMMAND ${MEDIALABC_SLICER_CLI_PYTHON} ${script} bad_input ${CMAKE_BINARY_DIR}/bin ${work})
# The labelmap volume input (its own small labelmap, no phantom needed).
add_test(NAME slicer_cli.labelmap COMMAND ${MEDIALABC_SLICER_CLI_PYTHON} ${script} labelmap ${CMAKE_BINARY_DIR}/bin ${work}-labelmap)
set_tests_properties(slicer_cli.xml slicer_cli.prepare slicer_cli.phantom slicer_cli.bad_input slicer_cli.labelmap PROPERTIES
  LABELS "cli;slicer")
set_tests_properties(slicer_cli.labelmap PROPERTIES TIMEOUT 600)
set_tests_properties(slicer_cli.prepare PROPERTIES FIXTURES_SETUP slicer_cli_phantom)
set_tests_properties(slicer_cli.phantom slicer_cli.bad_input PROPERTIES
  FIXTURES_REQUIRED slicer_cli_phantom TIMEOUT 600)
