parallax_add_gtest(RenderTests LABEL render OFFSCREEN
  SOURCES TestRenderScenes.cxx pxImageComparison.cxx
  LIBRARIES Parallax::Scene Parallax::IO Parallax::Core VTK::ImagingCore VTK::IOImage
    VTK::RenderingOpenGL2)
