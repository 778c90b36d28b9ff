# The Qt desktop shell. ParallaxGui is a static library with every widget and all the logic
# (the GUI tests link it); parallax-gui is main.cxx only.
#
# Not linked on purpose: the OSMesa interposer objects of modules/Offscreen. They take over
# GLX for the whole process; this process renders through real GLX (X11 or Xvfb).

find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets OpenGL Concurrent)
find_package(X11 REQUIRED)

set(parallax_gui_classes
  pxAboutDialog
  pxCommandLineOptions
  pxDisplayCheck
  pxDisplayPanel
  pxExtensionEditCommand
  pxGuiReporter
  pxHeadTrajectory
  pxLogPanel
  pxMainWindow
  pxPropertiesPanel
  pxPropertyEditCommand
  pxQVTKRenderView
  pxQVTKStereoRenderView
  pxRecentFiles
  pxRenderView
  pxRoomView
  pxSceneLoader
  pxSceneTreeModel
  pxSceneTreeView
  pxSelectionHighlight
  pxShortcutsDialog
  pxStartupController
  pxUserPrompts
  pxViewerCentredMode
  pxViewerSettings
  pxViewNavigation)
set(parallax_gui_sources)
foreach(class IN LISTS parallax_gui_classes)
  list(APPEND parallax_gui_sources "${class}.h" "${class}.cxx")
endforeach()

add_library(ParallaxGui STATIC ${parallax_gui_sources})
set_target_properties(ParallaxGui PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(ParallaxGui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ParallaxGui
  PUBLIC
    Parallax::Rendering
    Parallax::Display
    Parallax::Scene
    Parallax::IO
    Parallax::Core
    VTK::GUISupportQt
    VTK::RenderingOpenGL2
    VTK::RenderingCore
    VTK::InteractionStyle
    VTK::FiltersSources
    VTK::CommonCore
    Qt5::Widgets
    Qt5::OpenGL
  PRIVATE
    nlohmann_json::nlohmann_json
    VTK::RenderingFreeType
    Qt5::Concurrent
    X11::X11)
# No silent QByteArray -> const char* conversions (they hide encoding mistakes).
target_compile_definitions(ParallaxGui PUBLIC QT_NO_CAST_FROM_BYTEARRAY)

add_executable(parallax-gui main.cxx)
target_link_libraries(parallax-gui PRIVATE ParallaxGui)

# Register VTK's object factories (OpenGL2 render window, interactor styles, FreeType text).
vtk_module_autoinit(
  TARGETS ParallaxGui parallax-gui
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)

install(TARGETS parallax-gui RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
