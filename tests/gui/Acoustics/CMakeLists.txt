# GUI tests of the Audio dock (Tools > Audio), under Xvfb.
target_sources(ParallaxGuiTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/TestAcousticsGui.cxx)
# Play through ALSA's file plugin: a "parallax_test" device that writes what it gets to a file.
set(gui_alsa_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/alsa-gui")
file(MAKE_DIRECTORY "${gui_alsa_dir}")
file(WRITE "${gui_alsa_dir}/parallax-test.asoundrc" "pcm.parallax_test {
  type file
  slave.pcm \"null\"
  file \"${gui_alsa_dir}/parallax_test.raw\"
  format \"raw\"
}
")
target_compile_definitions(ParallaxGuiTests PRIVATE
  PARALLAX_KEMAR_SOFA="/usr/share/libmysofa/MIT_KEMAR_normal_pinna.sofa"
  PARALLAX_GUI_ALSA_CONF="${gui_alsa_dir}/parallax-test.asoundrc"
  PARALLAX_GUI_ALSA_RAW="${gui_alsa_dir}/parallax_test.raw")
parallax_gui_cases(AcousticsGui.AttachRenderAndDirections AcousticsGui.ListenerFollowsTheHeadPose
  AcousticsGui.PlayWithoutADeviceSaysWhy AcousticsGui.PlayOnAnAlsaFileDeviceWithTheLiveHead
  AcousticsGui.ListenerFromAMotionCaptureTrial AcousticsGui.HeadTrialFromTheMocapDock)
