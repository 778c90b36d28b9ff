# Benchmarks (see README.md): built with the project, never registered with ctest, because
# timings are not tests. Run them by hand or through bench_render.sh.
find_package(benchmark REQUIRED CONFIG)

# The plain-VTK peer of bench_render.sh: the demo scene written out by hand, rendered on the
# same OSMesa window glue as `parallax render`.
add_executable(px-bench-plain-vtk pxBenchPlainVtk.cxx)
target_link_libraries(px-bench-plain-vtk PRIVATE
  VTK::CommonCore VTK::CommonComputationalGeometry VTK::CommonDataModel VTK::CommonTransforms
  VTK::FiltersCore VTK::FiltersSources VTK::IOGeometry VTK::IOImage VTK::IOPLY VTK::IOXML
  VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
parallax_use_offscreen(px-bench-plain-vtk)

# Google Benchmark timings of library operations (scene load, readers, surfaces, a frame).
add_executable(px-bench-library pxBenchLibrary.cxx)
target_link_libraries(px-bench-library PRIVATE
  Parallax::Scene Parallax::IO Parallax::Core
  VTK::CommonCore VTK::CommonDataModel VTK::IOPLY VTK::IOXML
  benchmark::benchmark)
target_compile_definitions(px-bench-library PRIVATE
  PARALLAX_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  PARALLAX_SHARED_DATA_DIR="${PARALLAX_SHARED_DATA_DIR}"
  PARALLAX_DEMO_SCENE="${CMAKE_SOURCE_DIR}/data/demo/demo.parallax.json")
parallax_use_offscreen(px-bench-library)

# px-bench-stereo: vtkPxStereoPass frame times (its own folder).
add_subdirectory(stereo)
# Plugin start-up cost (20 generated plugins).
add_subdirectory(plugins)

# Benchmarks of the feature modules: tests/benchmarks/<Module>/ when Parallax::<Module> is built.
file(GLOB parallax_module_bench_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS parallax_module_bench_dirs)
  get_filename_component(module "${dir}" NAME)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt" AND TARGET "Parallax::${module}")
    add_subdirectory("${dir}")
  endif()
endforeach()
