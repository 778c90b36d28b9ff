# OSMesa glue for headless executables; see README.md for why this is an OBJECT library.
add_library(ParallaxOffscreen OBJECT
  pxHeadlessRenderer.cxx
  pxLineChart.cxx
  pxOffscreenWindow.cxx
  pxOSMesaInterpose.cxx)
target_include_directories(ParallaxOffscreen PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ParallaxOffscreen PUBLIC
  Parallax::Rendering Parallax::SoftwareRender Parallax::Display Parallax::Scene Parallax::Core
  VTK::RenderingOpenGL2 VTK::RenderingCore VTK::IOImage VTK::CommonCore
  VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  PkgConfig::OSMESA ${CMAKE_DL_LIBS})
set_target_properties(ParallaxOffscreen PROPERTIES POSITION_INDEPENDENT_CODE ON)
vtk_module_autoinit(TARGETS ParallaxOffscreen MODULES VTK::RenderingOpenGL2
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType)

# Make target a headless OSMesa executable.
function(parallax_use_offscreen target)
  target_link_libraries(${target} PRIVATE ParallaxOffscreen)
  # libOSMesa must be the first DT_NEEDED so glClear, glReadPixels ... bind to it.
  target_link_options(${target} PRIVATE "LINKER:--no-as-needed" "-lOSMesa")
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  vtk_module_autoinit(TARGETS ${target} MODULES VTK::RenderingOpenGL2
    VTK::RenderingContextOpenGL2 VTK::RenderingFreeType)
endfunction()
