# The command-line front end: build/bin/parallax.
add_executable(parallax main.cxx pxCommandLine.cxx)
target_link_libraries(parallax PRIVATE Parallax::SoftwareRender Parallax::Display Parallax::Scene Parallax::IO Parallax::Core CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(parallax PRIVATE PARALLAX_GUI_EXECUTABLE="parallax-gui")
# The CLI renders through OSMesa and never opens an X window (it execs parallax-gui instead).
parallax_use_offscreen(parallax)
install(TARGETS parallax RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
