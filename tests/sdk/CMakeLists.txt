# The installed SDK, end to end (label sdk): install, out-of-tree plugin build, load.
add_test(NAME sdk.out_of_tree_plugin
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_sdk_test.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_SOURCE_DIR}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/sdk")
set_tests_properties(sdk.out_of_tree_plugin PROPERTIES LABELS sdk ENVIRONMENT "DISPLAY="
  TIMEOUT 600)
