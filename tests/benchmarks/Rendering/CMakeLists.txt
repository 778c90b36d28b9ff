# px-bench-shading: GPU (OSMesa llvmpipe) frame time per shading model on a 1-million-triangle
# mesh at 1280x720 side by side with the software pipeline (1 and 2 threads); see
# docs/benchmarks/Rendering.md. Never registered with ctest.
add_executable(px-bench-shading pxBenchShading.cxx)
target_link_libraries(px-bench-shading PRIVATE
  Parallax::SoftwareRender Parallax::Rendering Parallax::Scene Parallax::Core
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2)
parallax_use_offscreen(px-bench-shading)

# px-bench-software-threads: wall-clock 1 against 2 threads of the software pipeline (Google
# Benchmark, UseRealTime; the demo scene and a 1-million-triangle sphere; llvmpipe on the demo).
find_package(benchmark REQUIRED)
add_executable(px-bench-software-threads pxBenchSoftwareThreads.cxx)
target_link_libraries(px-bench-software-threads PRIVATE
  Parallax::SoftwareRender Parallax::Scene Parallax::IO Parallax::Core
  VTK::RenderingCore VTK::RenderingOpenGL2 benchmark::benchmark)
parallax_use_offscreen(px-bench-software-threads)
target_compile_definitions(px-bench-software-threads PRIVATE
  PARALLAX_DEMO_SCENE="${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json")
