# GUI tests of the motion-capture dock (run under Xvfb like every gui test).
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestMocapGui.cxx)
parallax_gui_cases(MocapGui.LoadPlayAndStep MocapGui.ChartsAndTrailsShowTheTrialsValues
  MocapGui.BvhShowsTheSkeleton MocapGui.BadTrialIsReported)
