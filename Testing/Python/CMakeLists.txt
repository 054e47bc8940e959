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
# The research script that measures the at-risk checks beyond the suite, on one seed it makes itself.
add_test(NAME python.territory_accuracy_script
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/territory_accuracy.py --build ${CMAKE_BINARY_DIR}
                 --seeds 3 --work ${CMAKE_CURRENT_BINARY_DIR}/territory-accuracy)
set_tests_properties(python.territory_accuracy_script PROPERTIES LABELS "python"
                     PASS_REGULAR_EXPRESSION "lesion cases: [0-9]+ of [0-9]+ pass on 1 phantoms.*query invariants: 1 of 1 pass")
