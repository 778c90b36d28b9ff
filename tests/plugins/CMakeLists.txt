# Bad plugins: each is reported with its path and the reason, and Parallax keeps running with
# the good ones (the example plugin). They build into their own folder, never the default
# plugin folder, so only tests that ask for them (--plugin-path) see them.
set(bad_dir "${CMAKE_CURRENT_BINARY_DIR}/bad")
set(hidden_dir "${CMAKE_CURRENT_BINARY_DIR}/hidden")

# Throws during registration.
parallax_add_plugin(NAME bad_throws VERSION 1.0 DESCRIPTION "throws" OUTPUT_DIRECTORY "${bad_dir}"
  SOURCES pxBadThrows.cxx MODULES Parallax::Scene)
# Two plugins registering the same filter name: the second one (by file name) is rejected.
parallax_add_plugin(NAME bad_duplicate_a VERSION 1.0 OUTPUT_DIRECTORY "${bad_dir}"
  SOURCES pxBadDuplicateA.cxx MODULES Parallax::Scene FILTERS duplicate_filter)
parallax_add_plugin(NAME bad_duplicate_b VERSION 1.0 OUTPUT_DIRECTORY "${bad_dir}"
  SOURCES pxBadDuplicateB.cxx MODULES Parallax::Scene FILTERS duplicate_filter)
# Needs a symbol nobody defines (links, because shared objects may have undefined symbols).
parallax_add_plugin(NAME bad_missing_symbol VERSION 1.0 OUTPUT_DIRECTORY "${bad_dir}"
  SOURCES pxBadMissingSymbol.cxx MODULES Parallax::Scene)
# Needs a library that is not on its search path.
add_library(px_hidden_dependency SHARED pxHiddenDependency.cxx)
set_target_properties(px_hidden_dependency PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${hidden_dir}")
parallax_add_plugin(NAME bad_missing_library VERSION 1.0 OUTPUT_DIRECTORY "${bad_dir}"
  SOURCES pxBadMissingLibrary.cxx MODULES Parallax::Scene px_hidden_dependency)
# Built for another plugin API version (written by hand: parallax_add_plugin uses this one).
add_library(bad_old_api MODULE pxBadOldApi.cxx)
set_target_properties(bad_old_api PROPERTIES PREFIX "" AUTOMOC ON
  LIBRARY_OUTPUT_DIRECTORY "${bad_dir}")
target_link_libraries(bad_old_api PRIVATE Parallax::PluginAPI)
# A shared library that is no plugin at all.
add_library(not_a_plugin MODULE pxHiddenDependency.cxx)
set_target_properties(not_a_plugin PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY "${bad_dir}")

add_custom_target(parallax_bad_plugins ALL DEPENDS bad_throws bad_duplicate_a bad_duplicate_b
  bad_missing_symbol bad_missing_library bad_old_api not_a_plugin)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME plugins.bad_plugins_reported
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_bad_plugins.py"
    "$<TARGET_FILE:parallax>" "${bad_dir}" "${CMAKE_SOURCE_DIR}/plugins/example/data/triangle.pxpts")
set_tests_properties(plugins.bad_plugins_reported PROPERTIES LABELS "cli;plugins"
  ENVIRONMENT "DISPLAY=" TIMEOUT 120)
