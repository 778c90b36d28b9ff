# The Python package in Debian's python3 (label python): directly and via `parallax python`.
if(NOT PARALLAX_WRAP_PYTHON)
  return()
endif()
add_test(NAME python.pipeline
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/test_parallax_python.py"
    "${PARALLAX_TEST_DATA_DIR}")
set_tests_properties(python.pipeline PROPERTIES LABELS python TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PARALLAX_PYTHON_SITE};DISPLAY=")
add_test(NAME python.cli_runs_script
  COMMAND parallax python "${CMAKE_CURRENT_SOURCE_DIR}/test_parallax_python.py"
    "${PARALLAX_TEST_DATA_DIR}")
set_tests_properties(python.cli_runs_script PROPERTIES LABELS python TIMEOUT 120
  ENVIRONMENT "DISPLAY=" PASS_REGULAR_EXPRESSION "works in /usr/bin/python3")
add_test(NAME python.feature_modules
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/test_feature_modules.py"
    "${PARALLAX_TEST_DATA_DIR}")
set_tests_properties(python.feature_modules PROPERTIES LABELS python TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PARALLAX_PYTHON_SITE};DISPLAY=")
if(NOT TARGET Parallax::Spatial OR NOT TARGET Parallax::Mocap)
  set_tests_properties(python.feature_modules PROPERTIES DISABLED TRUE)
endif()
