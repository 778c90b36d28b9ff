# The Exploration Colour dock under Xvfb (label gui).
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestExplorationGui.cxx)
parallax_gui_cases(ExplorationGui.ColorDockColoursSelectedObject)
