# SPDX-License-Identifier: AGPL-3.0-or-later
# The cohort workflow (workflow/Snakefile) on Snakemake, with the build tree's medialabc first on PATH.
set(_medialabc_workflow_python /usr/bin/python3)
if(Python3_EXECUTABLE)
  set(_medialabc_workflow_python ${Python3_EXECUTABLE})
endif()
foreach(name cohort hostile)
  add_test(NAME workflow.${name}
           COMMAND ${_medialabc_workflow_python} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(workflow.${name} PROPERTIES LABELS "workflow" FIXTURES_REQUIRED phantoms
                       ENVIRONMENT "PATH=${CMAKE_BINARY_DIR}/bin:$ENV{PATH};MEDIALABC_PHANTOM_DIR=${CMAKE_BINARY_DIR}/Testing/phantoms;MEDIALABC_WORKFLOW_DIR=${PROJECT_SOURCE_DIR}/workflow;PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
