# The command-line front end: build/bin/parallax.
add_executable(parallax main.cxx pxCommandLine.cxx pxCliCommand.cxx pxCliPlugins.cxx
  pxCliPython.cxx)
target_link_libraries(parallax PRIVATE Parallax::SoftwareRender Parallax::Display Parallax::Scene Parallax::IO Parallax::Core CLI11::CLI11
  nlohmann_json::nlohmann_json ParallaxPluginHost)
target_include_directories(parallax PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(parallax PRIVATE PARALLAX_GUI_EXECUTABLE="parallax-gui")
if(PARALLAX_WRAP_PYTHON)
  target_compile_definitions(parallax PRIVATE
    PARALLAX_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}" PARALLAX_PYTHON_SITE="${PARALLAX_PYTHON_SITE}")
endif()

# Subcommands of the feature areas: tools/cli/commands/<Module>/*.cxx is built when the VTK
# module Parallax::<Module> is (see pxCliCommand.h); the executable links every Parallax module.
foreach(module IN LISTS parallax_modules)
  string(REPLACE "Parallax::" "" name "${module}")
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/commands/${name}")
    file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/commands/${name}/*.cxx")
    target_sources(parallax PRIVATE ${sources})
  endif()
endforeach()
target_link_libraries(parallax PRIVATE ${parallax_modules})

# The CLI renders through OSMesa and never opens an X window (it execs parallax-gui instead).
parallax_use_offscreen(parallax)
install(TARGETS parallax RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
