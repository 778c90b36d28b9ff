# GUI tests (label "gui"). They need an X server: CI starts Xvfb and exports DISPLAY; locally
#   Xvfb :55 -screen 0 1280x1024x24 &   DISPLAY=:55 ctest --test-dir build -L gui
# Without DISPLAY every test here FAILS with a message saying so (it never skips silently).
if(NOT TARGET ParallaxGui)
  return()
endif()

set(gui_out "${CMAKE_BINARY_DIR}/Testing/Temporary/gui")
file(MAKE_DIRECTORY "${gui_out}")

add_executable(ParallaxGuiTests
  pxGuiTestMain.cxx
  pxGuiTestUtilities.cxx
  pxGuiTestUtilities.h
  TestDisplayPanel.cxx
  TestGuiParts.cxx
  TestMainWindow.cxx
  TestPlugins.cxx)
target_link_libraries(ParallaxGuiTests PRIVATE
  ParallaxGui VTK::IOXML VTK::FiltersSources Qt5::Test GTest::gtest)
target_compile_definitions(ParallaxGuiTests PRIVATE
  PARALLAX_GUI_TEST_OUTPUT_DIR="${gui_out}"
  PARALLAX_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  PARALLAX_EXAMPLE_PLUGIN_DATA="${CMAKE_SOURCE_DIR}/plugins/example/data"
  PARALLAX_BAD_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins/bad")
add_dependencies(ParallaxGuiTests example parallax_bad_plugins)
# Feature-area tests in tests/gui/<Module>/ include pxGuiTestUtilities.h from here.
target_include_directories(ParallaxGuiTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_autoinit(TARGETS ParallaxGuiTests
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)

# One ctest test per case (plain add_test: no discovery step that would itself need a display).
set(gui_cases
  MainWindow.DemoSceneRendersNonBlank
  MainWindow.OpenDataFileAddsNode
  MainWindow.CorruptFileReportsError
  MainWindow.PropertiesEditsUndoRedo
  MainWindow.SaveAndReopen
  MainWindow.AddSourcesDeleteAndNew
  MainWindow.TreeReparentAndDrop
  MainWindow.DropFilesOnWindow
  MainWindow.ClickSelectsNode
  MainWindow.ViewMenu
  MainWindow.VtkMessagesReachLog
  MainWindow.SettingsAndRecentFiles
  MainWindow.HelpDialogs
  MainWindow.SceneWithMissingObject
  MainWindow.CloseWhileLoading
  MainWindow.ShortcutsAndFocus
  MainWindow.StartupSceneAndData
  SceneLoader.CancelledRequest
  CommandLine.Options
  DisplayPanel.DrivesStereoPass
  DisplayPanel.NavigationComposesWithFit
  DisplayPanel.QuadBufferReportsFallback
  DisplayPanel.InvalidFilesReported
  DisplayPanel.PlaysHeadTrajectory
  DisplayPanel.SceneRoundTrip
  DisplayPanel.ClickPicksAlongTheEyesLineOfSight
  ScreenWindows.OnePerScreenFollowingTheHead
  RoomView.ShowsEveryScreen
  Plugins.ExamplePluginReaderFilterAndPanel
  Plugins.BuiltinFilterEditsRebuildGeometry
  Plugins.BadPluginsReportedAppKeepsRunning
  ShadingComparison.FourModelsOneCameraAndTheSeedsDemos)
# parallax_gui_cases(Suite.Case ...): one ctest test per gtest case of ParallaxGuiTests.
function(parallax_gui_cases)
  foreach(case IN LISTS ARGN)
    add_test(NAME gui.${case} COMMAND ParallaxGuiTests --gtest_filter=${case})
    set_tests_properties(gui.${case} PROPERTIES
      LABELS gui
      TIMEOUT 120
      ENVIRONMENT "PARALLAX_GUI_NONINTERACTIVE=1")
  endforeach()
endfunction()
parallax_gui_cases(${gui_cases})

# GUI tests of the feature areas: tests/gui/<Module>/CMakeLists.txt, added when
# Parallax::<Module> is built, adds its sources with target_sources(ParallaxGuiTests ...) and
# its cases with parallax_gui_cases().
foreach(module IN LISTS parallax_modules)
  string(REPLACE "Parallax::" "" name "${module}")
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/CMakeLists.txt")
    add_subdirectory(${name})
  endif()
endforeach()

# Frame times of the viewer-centred main view are a benchmark, not a test (never run by
# ctest); run them by hand under an X server, see docs/benchmarks.md:
#   build/bin/ParallaxGuiTests --gtest_filter=Timing.ViewerCentredFrameTimes

# The real executable, end to end.
# parallax_gui_run(name RC n ARGS a;b [PNG file] [STDOUT_REGEX r] [STDERR_REGEX r] [NO_DISPLAY])
function(parallax_gui_run name rc)
  cmake_parse_arguments(arg "NO_DISPLAY" "PNG;STDOUT_REGEX;STDERR_REGEX" "ARGS" ${ARGN})
  string(REPLACE ";" "|" args "${arg_ARGS}")
  set(env "PARALLAX_GUI_NONINTERACTIVE=1" "XDG_CONFIG_HOME=${gui_out}/xdg-config")
  set(need_display ON)
  if(arg_NO_DISPLAY)
    list(APPEND env "DISPLAY=")
    set(need_display OFF)
  endif()
  add_test(NAME gui.exe.${name}
    COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:parallax-gui>" "-DARGS=${args}"
      "-DEXPECT_RC=${rc}" "-DEXPECT_PNG=${arg_PNG}" "-DSTDOUT_REGEX=${arg_STDOUT_REGEX}"
      "-DSTDERR_REGEX=${arg_STDERR_REGEX}" "-DNEED_DISPLAY=${need_display}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGuiExecutable.cmake")
  set_tests_properties(gui.exe.${name} PROPERTIES LABELS gui TIMEOUT 180 ENVIRONMENT "${env}")
endfunction()

set(demo "${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json")
parallax_gui_run(screenshot_demo 0 ARGS --screenshot;${gui_out}/exe-demo.png;--size;800x600
  PNG "${gui_out}/exe-demo.png")
parallax_gui_run(screenshot_missing_file 2
  ARGS --screenshot;${gui_out}/exe-missing.png;/nonexistent.ply
  PNG "${gui_out}/exe-missing.png" STDERR_REGEX "/nonexistent\\.ply")
parallax_gui_run(screenshot_scene_file 0 ARGS --screenshot;${gui_out}/exe-scene.png;${demo}
  PNG "${gui_out}/exe-scene.png")
file(WRITE "${gui_out}/missing-object.parallax.json" [=[
{ "format": "parallax-scene", "version": 1,
  "nodes": [ { "name": "Ghost", "object": { "file": "gone.ply" } },
             { "name": "Ball", "object": { "source": "sphere" } } ] }
]=])
parallax_gui_run(screenshot_scene_missing_object 2
  ARGS --screenshot;${gui_out}/exe-partial.png;${gui_out}/missing-object.parallax.json
  PNG "${gui_out}/exe-partial.png" STDERR_REGEX "Ghost.*gone\\.ply")
parallax_gui_run(timing 0 ARGS --timing;--screenshot;${gui_out}/exe-timing.png
  STDOUT_REGEX "first-frame-ms: [0-9]+")
set(workbench "${CMAKE_SOURCE_DIR}/data/demo/workbench.parallax.json")
parallax_gui_run(screenshot_viewer_centred 0
  ARGS --screenshot;${gui_out}/exe-workbench.png;--size;900x700;${workbench}
  PNG "${gui_out}/exe-workbench.png")
parallax_gui_run(help 0 ARGS --help STDOUT_REGEX "--screenshot PNG.*--size WxH")
parallax_gui_run(version 0 ARGS --version STDOUT_REGEX "^parallax-gui [0-9]+\\.[0-9]+")
parallax_gui_run(bad_size 2 ARGS --size;big STDERR_REGEX "invalid --size")
parallax_gui_run(no_display 2 NO_DISPLAY
  STDERR_REGEX "no display available \\(DISPLAY is not set\\)\\. Render headless instead: parallax render")
