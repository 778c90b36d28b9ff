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

# A plugin registering one render pass name twice: rejected, nothing of it kept.
parallax_add_plugin(NAME bad_duplicate_pass VERSION 1.0 OUTPUT_DIRECTORY "${bad_dir}"
  SOURCES pxBadDuplicatePass.cxx MODULES Parallax::Rendering Parallax::Display
    VTK::RenderingCore VTK::RenderingOpenGL2
  RENDER_PASSES duplicate_pass)
add_dependencies(parallax_bad_plugins bad_duplicate_pass)

# Compatibility: a plugin built against the frozen headers of plugin API revision 1 (api_r1/,
# see its README.md) with that revision's metadata, loaded by today's host. It builds into its
# own folder, like the bad plugins.
set(r1_dir "${CMAKE_CURRENT_BINARY_DIR}/api_r1")
add_library(api_r1_plugin MODULE pxApiRevision1Plugin.cxx)
set_target_properties(api_r1_plugin PROPERTIES PREFIX "" OUTPUT_NAME "api_r1" AUTOMOC ON
  CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY "${r1_dir}")
target_include_directories(api_r1_plugin BEFORE PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/api_r1")
target_link_libraries(api_r1_plugin PRIVATE Parallax::Scene Parallax::IO Qt5::Core
  VTK::IOLegacy VTK::FiltersGeneral VTK::CommonTransforms)
add_dependencies(parallax_bad_plugins api_r1_plugin)
add_test(NAME plugins.api_revision1_plugin_loads
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_api_r1.py"
    "$<TARGET_FILE:parallax>" "${r1_dir}" "${CMAKE_CURRENT_SOURCE_DIR}/data/three.r1xyz")
set_tests_properties(plugins.api_revision1_plugin_loads PROPERTIES LABELS "cli;plugins"
  ENVIRONMENT "DISPLAY=" TIMEOUT 120)
# PARALLAX_PLUGIN_PATH (colon-separated; a missing folder is skipped) adds to the search path.
add_test(NAME cli.plugins.environment_search_path
  COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:parallax>|plugins" -DEXPECT_RC=0
    "-DSTDOUT_REGEX=Search path:.*/no/such/folder.*api_r1.*api_r1 1\\.0\\.0  \\[loaded\\]"
    -P "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")
set_tests_properties(cli.plugins.environment_search_path PROPERTIES LABELS "cli;plugins"
  ENVIRONMENT "DISPLAY=;PARALLAX_PLUGIN_PATH=/no/such/folder:${r1_dir}" TIMEOUT 120)

# Render passes, tracker drivers and sound sources: registries, built-ins, the example
# plugin's entries (loaded from the build tree's plugin folder), real UDP packets on localhost.
# Baselines of this folder: tests/plugins/baselines.
set(PARALLAX_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/baselines")
parallax_add_gtest(PluginContributionTests LABEL plugins OFFSCREEN
  SOURCES TestContributions.cxx "${CMAKE_SOURCE_DIR}/tests/render/pxImageComparison.cxx"
  LIBRARIES ParallaxPluginHost Parallax::Rendering Parallax::Display
    Parallax::Scene Parallax::IO Parallax::Core VTK::ImagingCore VTK::IOImage
    VTK::RenderingOpenGL2)
target_include_directories(PluginContributionTests PRIVATE "${CMAKE_SOURCE_DIR}/tests/render")
target_compile_definitions(PluginContributionTests PRIVATE
  PARALLAX_PLUGIN_BUILD_DIR="${PARALLAX_PLUGIN_BUILD_DIR}"
  PARALLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(PluginContributionTests example)
# The sound-source cases need Parallax::Acoustics (ParallaxPluginHost links it when built and
# defines PARALLAX_HAVE_ACOUSTICS).

# The command line: passes, tracker, sound-sources, render --pass, auralize with a plugin's
# sound source, tracker echo over real UDP.
set(contrib_data "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(contrib_out "${CMAKE_BINARY_DIR}/Testing/Temporary/plugins")
function(plugins_cli_test name rc)
  cmake_parse_arguments(arg "" "" "ARGS;CHECKS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
  add_test(NAME cli.plugins.${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS}
      -P "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")
  set_tests_properties(cli.plugins.${name} PROPERTIES LABELS "cli;plugins"
    ENVIRONMENT "DISPLAY=" TIMEOUT 120)
endfunction()
plugins_cli_test(passes_listed 0 ARGS passes
  CHECKS "-DSTDOUT_REGEX=sobel .*example_posterize +Posterise, 4 levels \\(example plugin\\)  \\[example\\]")
plugins_cli_test(plugins_list_kinds 0 ARGS plugins
  CHECKS "-DSTDOUT_REGEX=render passes: example_posterize.*tracker drivers: example_circle")
# The readers' MIME types from the metadata (parallax_add_plugin MIME_TYPES).
plugins_cli_test(plugins_mime_types 0 ARGS plugins;--json
  CHECKS "-DSTDOUT_REGEX=\"mime_types\": \\[[^]]*\"text/x-parallax-point-list: \\*\\.pxpts\"")
plugins_cli_test(render_pass 0
  ARGS render;${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json;--pass;example_posterize;-s;200x120;-o;${contrib_out}/posterize.png
  CHECKS "-DEXPECT_FILE=${contrib_out}/posterize.png")
plugins_cli_test(render_pass_builtin 0
  ARGS render;${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json;--pass;sobel;-s;200x120;-o;${contrib_out}/sobel.png
  CHECKS "-DEXPECT_FILE=${contrib_out}/sobel.png")
plugins_cli_test(render_pass_unknown 2
  ARGS render;${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json;--pass;nope;-o;${contrib_out}/never.png
  CHECKS "-DSTDERR_REGEX=unknown render pass 'nope' \\(known: default, sobel, .*example_posterize" -DSTDERR_ONE_LINE=ON)
# A pass in viewer-centred stereo (each eye through the pass) and the scene's remembered pass.
plugins_cli_test(render_pass_stereo 0
  ARGS render;${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json;--display;monitor;--stereo;side-by-side;--pass;example_posterize;-s;160x90;--tile;-o;${contrib_out}/posterize-stereo.png
  CHECKS "-DEXPECT_FILE=${contrib_out}/posterize-stereo.png")
plugins_cli_test(render_scene_pass 0
  ARGS render;${contrib_data}/scene-pass.parallax.json;-s;160x120;-o;${contrib_out}/scene-pass.png
  CHECKS "-DEXPECT_FILE=${contrib_out}/scene-pass.png")
plugins_cli_test(render_scene_pass_unknown 2
  ARGS render;${contrib_data}/scene-bad-pass.parallax.json;-o;${contrib_out}/never.png
  CHECKS "-DSTDERR_REGEX=unknown render pass 'nope' \\(known: default" -DSTDERR_ONE_LINE=ON)
plugins_cli_test(tracker_list 0 ARGS tracker;list
  CHECKS "-DSTDOUT_REGEX=csv .*opentrack .*example_circle .*\\[example\\]")
plugins_cli_test(tracker_echo_csv 0
  ARGS tracker;echo;csv:${contrib_data}/head.csv?mode=samples;--count;2
  CHECKS "-DSTDOUT_REGEX=^t=0\\.0000 x=0\\.0000 y=1\\.6000 z=0\\.6000 yaw=0\\.000 pitch=0\\.000 roll=0\\.000.t=0\\.5000 x=0\\.1000 y=1\\.6000 z=0\\.6000 yaw=15\\.000 pitch=-2\\.500 roll=0\\.000.$")
plugins_cli_test(tracker_echo_plugin 0
  ARGS tracker;echo;example_circle:?radius=0.5&rate=1&count=5;--count;3;--json
  CHECKS "-DSTDOUT_REGEX=\"t\":2\\.0,\"yaw\":1(80\\.0|79\\.9)")
plugins_cli_test(tracker_echo_missing_file 2
  ARGS tracker;echo;csv:/no/such/head.csv
  CHECKS "-DSTDERR_REGEX=/no/such/head.csv: cannot open the head trajectory" -DSTDERR_ONE_LINE=ON)
plugins_cli_test(tracker_echo_unknown_driver 2
  ARGS tracker;echo;polhemus:/dev/ttyUSB0
  CHECKS "-DSTDERR_REGEX=unknown driver 'polhemus' \\(known: csv, opentrack" -DSTDERR_ONE_LINE=ON)
if(TARGET Parallax::Acoustics)
plugins_cli_test(sound_sources_listed 0 ARGS sound-sources
  CHECKS "-DSTDOUT_REGEX=sine .*noise .*example_chirp .*start = 200 in \\[1, 20000\\]")
plugins_cli_test(auralize_plugin_sound 0
  ARGS auralize;${contrib_data}/chirp.parallax.json;--output;${contrib_out}/chirp.wav
  CHECKS "-DSTDOUT_REGEX=24000 frames, 2 channels at 48000 Hz, 1 sources" "-DEXPECT_FILE=${contrib_out}/chirp.wav" "-DEXPECT_FILE_PREFIX=RIFF")
plugins_cli_test(auralize_unknown_sound 2
  ARGS auralize;${contrib_data}/unknown-sound.parallax.json;--output;${contrib_out}/never.wav
  CHECKS "-DSTDERR_REGEX=unknown-sound.parallax.json: sounds.sources\\[0\\].signal.type: unknown signal type 'pink' \\(known: sine, noise, example_chirp\\)" -DSTDERR_ONE_LINE=ON)
endif()
add_test(NAME cli.plugins.tracker_echo_udp
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_tracker_udp.py"
    "$<TARGET_FILE:parallax>")
set_tests_properties(cli.plugins.tracker_echo_udp PROPERTIES LABELS "cli;plugins"
  ENVIRONMENT "DISPLAY=" TIMEOUT 120)

# Filters written in Python (the python_filters plugin, embedded VTK Python).
if(TARGET python_filters)
  set(py_examples "${CMAKE_SOURCE_DIR}/plugins/python/examples")
  set(py_bad "${CMAKE_CURRENT_SOURCE_DIR}/python_bad")
  set(points "${CMAKE_SOURCE_DIR}/plugins/example/data/triangle.pxpts")
  plugins_cli_test(python_filter_listed 0 ARGS --plugin-path;${py_examples};filters
    CHECKS "-DSTDOUT_REGEX=python_scale")
  plugins_cli_test(python_filter_apply 0
    ARGS --plugin-path;${py_examples};apply;${points};--filter;python_scale;--set;factor=3;-o;${contrib_out}/scaled.vtp;--json
    CHECKS "-DSTDOUT_REGEX=\"bounds\": \\[[^]]*-1\\.0,[^]]*2\\.0,[^]]*-1\\.0,[^]]*2\\.0")
  plugins_cli_test(python_filter_choice 0
    ARGS --plugin-path;${py_examples};apply;${points};--filter;python_scale;--set;factor=3;--set;axes=z;-o;${contrib_out}/scaled-z.vtp;--json
    CHECKS "-DSTDOUT_REGEX=\"bounds\": \\[[^]]*0\\.0,[^]]*1\\.0,[^]]*0\\.0,[^]]*1\\.0")
  plugins_cli_test(python_filter_bad_value 2
    ARGS --plugin-path;${py_examples};apply;${points};--filter;python_scale;--set;factor=-1;-o;${contrib_out}/never.vtp
    CHECKS "-DSTDERR_REGEX=factor.*must lie in" -DSTDERR_ONE_LINE=ON)
  plugins_cli_test(python_bad_scripts_reported 0 ARGS --plugin-path;${py_bad};plugins
    CHECKS "-DSTDOUT_REGEX=python_filters .*\\[loaded\\].*warning: [^ ]*/bad_raises\\.py:6: ZeroDivisionError: division by zero.*warning: [^ ]*/bad_schema\\.py: class Wrong: property 'colour': unknown type 'rainbow'.*warning: [^ ]*/bad_syntax\\.py:4: SyntaxError")
  # Metadata blocks: listed without running the scripts; errors on first use and inside
  # RequestData name the script and line.
  add_test(NAME plugins.python_lazy_listing_and_errors
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_python_lazy.py"
      "$<TARGET_FILE:parallax>" "${CMAKE_CURRENT_SOURCE_DIR}/python_lazy" "${points}")
  set_tests_properties(plugins.python_lazy_listing_and_errors PROPERTIES LABELS "cli;plugins"
    ENVIRONMENT "DISPLAY=" TIMEOUT 120)
  plugins_cli_test(python_bad_scripts_app_survives 0
    ARGS --plugin-path;${py_bad};apply;${points};--filter;python_identity;-o;${contrib_out}/identity.vtp;--json
    CHECKS "-DSTDOUT_REGEX=\"points\": 4")
endif()
