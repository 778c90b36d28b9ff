# GUI tests of the Audio dock (Tools > Audio), under Xvfb.
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestAcousticsGui.cxx)
target_compile_definitions(ParallaxGuiTests PRIVATE
  PARALLAX_KEMAR_SOFA="/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa")
parallax_gui_cases(AcousticsGui.AttachRenderAndDirections)
