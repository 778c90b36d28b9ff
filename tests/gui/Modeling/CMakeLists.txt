# GUI tests of the modeling part (Tools > Boolean operation, Edit > Add sources) under Xvfb.
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestModelingGui.cxx)
parallax_gui_cases(ModelingGui.BooleanOfTwoObjects ModelingGui.AddSourcesAndErrors)
