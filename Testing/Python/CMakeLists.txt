# SPDX-License-Identifier: AGPL-3.0-or-later
# Scripted module tests (pytest), run through the build tree's medialabc package on the phantoms.
# Each test has its own temporary folder, so that tests run in parallel by `ctest -j` share no pytest
# temporary root (every pytest run prunes older runs' folders there).
set(_medialabc_python_test_env
  "PYTHONPATH=${MEDIALABC_PYTHONPATH}:${CMAKE_CURRENT_SOURCE_DIR}"
  "MEDIALABC_PHANTOM_DIR=${CMAKE_BINARY_DIR}/Testing/phantoms"
  "MEDIALABC_BIN_DIR=${CMAKE_BINARY_DIR}/bin"
  "MEDIALABC_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/Examples")
foreach(name session tuning obstructions bad_input hostile_input parameter_node scene examples labelmap aorta aha)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES LABELS "python" FIXTURES_REQUIRED phantoms
                       ENVIRONMENT "${_medialabc_python_test_env}")
endforeach()
