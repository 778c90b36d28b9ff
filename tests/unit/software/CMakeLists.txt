parallax_add_gtest(SoftwareRenderTests LABEL unit
  SOURCES
    TestSeedTransform.cxx
    TestBackfaceCuller.cxx
    TestPolygonClipper.cxx
    TestScanConverter.cxx
    TestBresenhamLine.cxx
    TestDepthBuffer.cxx
    TestShading.cxx
    TestSoftwareRenderer.cxx
  LIBRARIES Parallax::SoftwareRender Parallax::Display Parallax::Scene Parallax::Core
    VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::RenderingCore)

# Not a test: renders a scene, prints median timings, compares with a reference PNG
# (modules/SoftwareRender/README.md shows how the numbers there were made).
add_executable(px-software-render pxSoftwareRenderTool.cxx)
target_link_libraries(px-software-render PRIVATE Parallax::SoftwareRender Parallax::Scene
  Parallax::Core VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
