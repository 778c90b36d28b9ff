# Debian packages (label packaging): CPack, control data, unpack and run (run_deb_test.sh).
add_test(NAME packaging.debian_packages
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_deb_test.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_SOURCE_DIR}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/packaging")
set_tests_properties(packaging.debian_packages PROPERTIES LABELS packaging ENVIRONMENT "DISPLAY="
  TIMEOUT 900)
