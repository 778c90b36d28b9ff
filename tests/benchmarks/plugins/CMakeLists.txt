# Start-up cost of plugins: 20 generated plugins (each a reader and a filter) in their own
# folder, a Google Benchmark of scanning metadata without loading, and bench_plugins.sh for
# process start-up and the GUI's first frame with and without them (see docs/benchmarks.md).
set(twenty "${CMAKE_CURRENT_BINARY_DIR}/twenty")
set(bench_plugins)
foreach(i RANGE 1 20)
  string(LENGTH "${i}" n)
  if(n EQUAL 1)
    set(i "0${i}")
  endif()
  set(name "bench_plugin_${i}")
  file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${name}.cxx" CONTENT
"// Generated: a benchmark plugin with one reader and one filter.
#include \"pxPluginApi.h\"
#include <vtkPassThrough.h>
#include <vtkPolyDataReader.h>
void parallaxRegisterPlugin_${name}(parallax::PluginRegistrar& registrar)
{
  parallax::ReaderEntry reader;
  reader.Name = \"Benchmark format ${i}\";
  reader.Extensions = { \".bench${i}\" };
  reader.Create = [](const std::string& path) {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(path.c_str());
    return vtkSmartPointer<vtkAlgorithm>(r);
  };
  registrar.addReader(reader);
  parallax::FilterEntry filter;
  filter.Name = \"bench_${i}\";
  filter.Label = \"Benchmark ${i}\";
  filter.Create = [](const parallax::FilterParameters&) {
    return vtkSmartPointer<vtkAlgorithm>(vtkSmartPointer<vtkPassThrough>::New());
  };
  registrar.addFilter(filter);
}
")
  parallax_add_plugin(NAME ${name} VERSION 1.0 DESCRIPTION "benchmark plugin ${i}"
    OUTPUT_DIRECTORY "${twenty}" SOURCES "${CMAKE_CURRENT_BINARY_DIR}/${name}.cxx"
    MODULES Parallax::Scene VTK::FiltersCore VTK::IOLegacy)
  list(APPEND bench_plugins ${name})
endforeach()

add_executable(px-bench-plugins pxBenchPlugins.cxx)
target_link_libraries(px-bench-plugins PRIVATE ParallaxPluginHost benchmark::benchmark)
target_compile_definitions(px-bench-plugins PRIVATE PARALLAX_BENCH_PLUGIN_DIR="${twenty}")
add_dependencies(px-bench-plugins ${bench_plugins})
