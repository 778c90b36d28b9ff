# px-bench-spatial: the point-cloud octree against PCL's OctreePointCloudSearch,
# vtkOctreePointLocator and vtkStaticPointLocator (build and radius search, 1 M and 10 M
# points), BSP build and traversal, and the region octree of a 1 M-triangle mesh. Never a test.
find_library(PARALLAX_PCL_OCTREE_LIBRARY NAMES pcl_octree REQUIRED)
find_library(PARALLAX_BENCH_PCL_COMMON_LIBRARY NAMES pcl_common REQUIRED)
find_path(PARALLAX_BENCH_PCL_INCLUDE_DIR pcl/octree/octree_search.h PATH_SUFFIXES pcl-1.13 pcl-1.12 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
add_executable(px-bench-spatial pxBenchSpatial.cxx)
target_include_directories(px-bench-spatial SYSTEM PRIVATE ${PARALLAX_BENCH_PCL_INCLUDE_DIR})
target_link_libraries(px-bench-spatial PRIVATE Parallax::Spatial Parallax::Core
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOPLY
  ${PARALLAX_PCL_OCTREE_LIBRARY} ${PARALLAX_BENCH_PCL_COMMON_LIBRARY} Eigen3::Eigen Boost::headers
  benchmark::benchmark)
target_compile_definitions(px-bench-spatial PRIVATE
  PARALLAX_SHARED_DATA_DIR="${PARALLAX_SHARED_DATA_DIR}")

# px-bench-spatial-lod: point-cloud level of detail on 10 M points, frame times through OSMesa
# (llvmpipe) at 1280x720 against drawing every point. Plain timings printed as a table.
add_executable(px-bench-spatial-lod pxBenchPointLOD.cxx)
target_link_libraries(px-bench-spatial-lod PRIVATE Parallax::Spatial Parallax::Core
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2)
parallax_use_offscreen(px-bench-spatial-lod)
