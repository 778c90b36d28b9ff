# GUI tests of the Segments dock (run under Xvfb like every gui test).
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestKinematicsGui.cxx)
target_compile_definitions(ParallaxGuiTests PRIVATE
  PARALLAX_KINEMATICS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
parallax_gui_cases(KinematicsGui.FitDrawsAxesAndResiduals KinematicsGui.BadFilesAreReported)
