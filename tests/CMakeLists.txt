# ctest --no-tests=error runs everything; labels: unit, render, cli, gui.
include(GoogleTest)
set(PARALLAX_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(PARALLAX_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/baselines")
# The shared collection beside the checkout; tests that need it skip when it is absent.
get_filename_component(PARALLAX_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)

# parallax_add_gtest(name LABEL label SOURCES ... LIBRARIES ... [OFFSCREEN])
function(parallax_add_gtest name)
  cmake_parse_arguments(arg "OFFSCREEN" "LABEL" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PARALLAX_TEST_DATA_DIR="${PARALLAX_TEST_DATA_DIR}"
    PARALLAX_BASELINE_DIR="${PARALLAX_BASELINE_DIR}"
    PARALLAX_SHARED_DATA_DIR="${PARALLAX_SHARED_DATA_DIR}"
    PARALLAX_DEMO_SCENE="${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json"
    PARALLAX_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary")
  if(arg_OFFSCREEN)
    parallax_use_offscreen(${name})
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${arg_LABEL}." DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${arg_LABEL}" TIMEOUT 300)
endfunction()

add_subdirectory(unit)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(plugins)
add_subdirectory(sdk)
add_subdirectory(python)
if(PARALLAX_BUILD_GUI)
  add_subdirectory(packaging)
endif()
if(PARALLAX_BUILD_GUI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt")
  add_subdirectory(gui)
endif()
if(PARALLAX_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt")
  add_subdirectory(benchmarks)
endif()

find_program(PARALLAX_CLANG_FORMAT clang-format-16)
if(PARALLAX_CLANG_FORMAT AND EXISTS "${CMAKE_SOURCE_DIR}/.git")
  add_test(NAME style.clang-format COMMAND "${CMAKE_SOURCE_DIR}/tools/check-format.sh")
  set_tests_properties(style.clang-format PROPERTIES LABELS style)
endif()
