# The example plugin: a reader for a small text format (.pxpts), a filter with two declared
# properties (example_wave) and a GUI panel. It builds in the Parallax tree and, unchanged,
# out of tree against an installed SDK:
#   cmake -S plugins/example -B build-example -DCMAKE_PREFIX_PATH=<parallax prefix>
cmake_minimum_required(VERSION 3.16)
if(NOT PROJECT_NAME)
  # C too: Debian's VTK package links MPI::MPI_C.
  project(ParallaxExamplePlugin VERSION 1.0.0 LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(Parallax REQUIRED COMPONENTS PluginSDK)
endif()

# The chirp sound source needs Parallax::Acoustics (a build may leave that module out).
set(example_sound_modules)
set(example_sound_sources)
if(TARGET Parallax::Acoustics)
  set(example_sound_modules Parallax::Acoustics)
  set(example_sound_sources example_chirp)
endif()
parallax_add_plugin(NAME example
  VERSION 1.0.0
  DESCRIPTION "Example: point-list reader (.pxpts), wave filter, scene panel, posterise pass, circling head tracker, chirp sound"
  GUI
  MIME_TYPES "text/x-parallax-point-list:*.pxpts"
  SOURCES
    vtkExamplePointListReader.h vtkExamplePointListReader.cxx
    vtkExampleWaveFilter.h vtkExampleWaveFilter.cxx
    pxExamplePanel.h pxExamplePanel.cxx
    vtkExamplePosterizePass.h vtkExamplePosterizePass.cxx
    pxExampleCircleTracker.h pxExampleCircleTracker.cxx
    pxExamplePlugin.cxx
  MODULES Parallax::Scene Parallax::IO Parallax::Rendering Parallax::Display
    ${example_sound_modules}
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingOpenGL2
  READERS "Point list (example plugin)"
  FILTERS example_wave
  PANELS example_panel
  RENDER_PASSES example_posterize
  TRACKER_DRIVERS example_circle
  SOUND_SOURCES ${example_sound_sources})
if(TARGET Parallax::Acoustics)
  target_compile_definitions(example PRIVATE EXAMPLE_WITH_SOUND)
endif()

# The plugin's own tests (in the Parallax tree; tests/sdk runs the out-of-tree build).
if(PROJECT_NAME STREQUAL "Parallax" AND PARALLAX_BUILD_TESTING)
  set(data "${CMAKE_CURRENT_SOURCE_DIR}/data")
  set(out "${CMAKE_BINARY_DIR}/Testing/Temporary/plugins")
  file(MAKE_DIRECTORY "${out}")
  function(example_plugin_test name rc)
    cmake_parse_arguments(arg "" "" "ARGS;CHECKS" ${ARGN})
    string(REPLACE ";" "|" cmd "$<TARGET_FILE:parallax>;${arg_ARGS}")
    add_test(NAME plugins.example.${name}
      COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_RC=${rc} ${arg_CHECKS}
        -P "${CMAKE_SOURCE_DIR}/tests/cli/RunAndCheck.cmake")
    set_tests_properties(plugins.example.${name} PROPERTIES LABELS "cli;plugins"
      ENVIRONMENT "DISPLAY=" TIMEOUT 120)
  endfunction()
  example_plugin_test(listed 0 ARGS plugins;--json
    CHECKS "-DSTDOUT_REGEX=\"name\": \"example\".*\"status\": \"loaded\"")
  example_plugin_test(reader 0 ARGS info;--json;${data}/triangle.pxpts
    CHECKS "-DSTDOUT_REGEX=\"format\": \"Point list \\(example plugin\\)\".*\"points\": 4")
  example_plugin_test(filter 0
    ARGS apply;${data}/triangle.pxpts;--filter;example_wave;--set;amplitude=2;--set;wavelength=4;-o;${out}/wave.vtp;--json
    CHECKS "-DSTDOUT_REGEX=\"bounds\": \\[[^]]*[^0-9.]2\\.0[^0-9]")
  example_plugin_test(bad_file 2 ARGS info;${data}/broken.pxpts
    CHECKS "-DSTDERR_REGEX=broken\\.pxpts.*line 3: expected 3 or 4 numbers" -DSTDERR_ONE_LINE=ON)
  example_plugin_test(bad_property 2
    ARGS apply;${data}/triangle.pxpts;--filter;example_wave;--set;wavelength=0;-o;${out}/never.vtp
    CHECKS "-DSTDERR_REGEX=wavelength.*must lie in" -DSTDERR_ONE_LINE=ON)
endif()
