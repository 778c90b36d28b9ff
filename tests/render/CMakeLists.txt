parallax_add_gtest(RenderTests LABEL render OFFSCREEN
  SOURCES TestRenderScenes.cxx TestStereo.cxx TestDepthPrecision.cxx pxImageComparison.cxx
  LIBRARIES Parallax::SoftwareRender Parallax::Rendering Parallax::Display Parallax::Scene Parallax::IO Parallax::Core VTK::ImagingCore VTK::IOImage
    VTK::RenderingOpenGL2)
target_compile_definitions(RenderTests PRIVATE PARALLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Shading section (materials, R.V / N.H, lights, clipping planes): GPU against software.
target_sources(RenderTests PRIVATE TestShadingMaterials.cxx)
# The shading section's lights and the default highlight colour: GPU against software.
target_sources(RenderTests PRIVATE TestShadingLights.cxx)
# ClipPlaneDragger: the clipping-plane widget's planes.
target_sources(RenderTests PRIVATE TestClipPlaneDragger.cxx)
