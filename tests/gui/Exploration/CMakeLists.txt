# The Exploration docks under Xvfb (label gui).
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestExplorationGui.cxx)
parallax_gui_cases(ExplorationGui.ColorDockColoursSelectedObject
  ExplorationGui.VolumeSliceDragPickUndo
  ExplorationGui.LineProbeChartAndStatistics
  ExplorationGui.GeoImportInLocalFrame
  ExplorationGui.MouseModesOnAtClose
  ExplorationGui.ColorRangeOverTime
  ExplorationGui.ColorCustomColourMapEditUndo
  ExplorationGui.MeasureWidgetsShowDistanceAndAngle
  ExplorationGui.MouseModesFollowTheViewSwap)
# The test reads the volume a second time with VTK's own MetaImage reader (the reference).
target_link_libraries(ParallaxGuiTests PRIVATE VTK::IOImage)
# Volume rendering on llvmpipe under Xvfb: about a minute on the shared 2-core machine.
set_tests_properties(gui.ExplorationGui.VolumeSliceDragPickUndo PROPERTIES TIMEOUT 300)
