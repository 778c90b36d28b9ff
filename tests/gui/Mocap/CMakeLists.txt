# GUI tests of the motion-capture dock (run under Xvfb like every gui test).
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestMocapGui.cxx)
target_compile_definitions(ParallaxGuiTests PRIVATE
  PARALLAX_MOCAP_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
parallax_gui_cases(MocapGui.LoadPlayAndStep MocapGui.ChartsAndTrailsShowTheTrialsValues
  MocapGui.BvhShowsTheSkeleton MocapGui.BadTrialIsReported MocapGui.SeveralSeriesZoomAndPan
  MocapGui.RotationsAreDrawnAsAxes MocapGui.LongSeriesFillQuickly)
