# Stereo and viewer-centred rendering benchmarks (never ctest tests: see docs/benchmarks.md).
find_package(benchmark REQUIRED)
add_executable(px-bench-stereo pxBenchStereo.cxx)
target_link_libraries(px-bench-stereo PRIVATE Parallax::Rendering Parallax::Display
  Parallax::Scene Parallax::Core VTK::RenderingOpenGL2 VTK::FiltersSources benchmark::benchmark)
target_compile_definitions(px-bench-stereo PRIVATE
  PARALLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
parallax_use_offscreen(px-bench-stereo)
