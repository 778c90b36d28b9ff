# px-bench-modeling: CSG of two offset spheres, our filter against CGAL's corefinement alone,
# vtkBooleanOperationPolyDataFilter and vtkLoopBooleanPolyDataFilter (docs/benchmarks/Modeling.md).
find_package(CGAL REQUIRED)
add_executable(px-bench-modeling pxBenchModeling.cxx)
target_link_libraries(px-bench-modeling PRIVATE
  Parallax::Modeling Parallax::Core
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
  VTK::IOGeometry CGAL::CGAL benchmark::benchmark)
target_compile_definitions(px-bench-modeling PRIVATE
  PARALLAX_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
# GCC 12 reports false maybe-uninitialized warnings inside CGAL's inlined templates.
set_source_files_properties(pxBenchModeling.cxx PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized")
