# The plugin host: finds, describes and loads plugins (QPluginLoader) for the CLI and the GUI.
# A static library on Qt Core only; app/pluginapi/ holds the headers a plugin includes.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core)
add_library(ParallaxPluginHost STATIC pxPluginManager.h pxPluginManager.cxx
  pxSceneChoices.h pxSceneChoices.cxx ../pluginapi/pxPluginApi.h)
set_target_properties(ParallaxPluginHost PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(ParallaxPluginHost PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/../pluginapi")
target_link_libraries(ParallaxPluginHost PUBLIC Parallax::Scene Parallax::IO Qt5::Core)
target_compile_definitions(ParallaxPluginHost PUBLIC QT_NO_CAST_FROM_BYTEARRAY
  PRIVATE PARALLAX_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
# Render passes (Rendering), tracker drivers (Display) and, where built, sound sources
# (Acoustics) contributed by plugins go to those modules' registries.
target_link_libraries(ParallaxPluginHost PUBLIC Parallax::Rendering Parallax::Display)
if(TARGET Parallax::Acoustics)
  target_link_libraries(ParallaxPluginHost PUBLIC Parallax::Acoustics)
  target_compile_definitions(ParallaxPluginHost PUBLIC PARALLAX_HAVE_ACOUSTICS)
endif()

# Headers-only target for plugins built in this tree (the SDK exports the same as
# Parallax::PluginAPI).
add_library(ParallaxPluginAPI INTERFACE)
add_library(Parallax::PluginAPI ALIAS ParallaxPluginAPI)
target_include_directories(ParallaxPluginAPI INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../pluginapi>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/parallax>")
target_link_libraries(ParallaxPluginAPI INTERFACE Parallax::Scene Parallax::IO Qt5::Core)
# The registries of the newer contribution kinds (pxRenderPassRegistry.h, ...).
target_link_libraries(ParallaxPluginAPI INTERFACE Parallax::Rendering Parallax::Display)
if(TARGET Parallax::Acoustics)
  target_link_libraries(ParallaxPluginAPI INTERFACE Parallax::Acoustics)
endif()
install(FILES ../pluginapi/pxPluginApi.h DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/parallax"
  COMPONENT development)
