# px-bench-exploration: decimation against vtkQuadricDecimation / vtkDecimatePro (triangles,
# time, Hausdorff distance) and the slice-drag frame rate against vtkImageResliceMapper.
# Not a test: run it by hand (docs/benchmarks/Exploration.md).
add_executable(px-bench-exploration pxBenchExploration.cxx)
target_link_libraries(px-bench-exploration PRIVATE
  Parallax::Exploration Parallax::Scene Parallax::IO Parallax::Core
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersModeling
  VTK::ImagingCore VTK::ImagingSources VTK::RenderingCore VTK::RenderingImage
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 benchmark::benchmark)
target_compile_definitions(px-bench-exploration PRIVATE
  PARALLAX_SHARED_DATA_DIR="${PARALLAX_SHARED_DATA_DIR}")
parallax_use_offscreen(px-bench-exploration)
vtk_module_autoinit(TARGETS px-bench-exploration MODULES VTK::RenderingVolumeOpenGL2)
