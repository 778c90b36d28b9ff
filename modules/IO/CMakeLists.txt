vtk_module_add_module(Parallax::IO
  CLASSES
    vtkPxOpenMeshReader
    vtkPxPCDReader
  SOURCES
    pxDataWriter.cxx
    pxDatasetInfo.cxx
    pxMeshFileChecks.cxx
    pxPlyCheck.cxx
    pxReaderRegistry.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxDataWriter.h
    pxDatasetInfo.h
    pxMeshFileChecks.h
    pxPlyCheck.h
    pxReaderRegistry.h)

# OpenMesh and PCL stay inside the .cxx files of this module (no third-party type in a header).
vtk_module_find_package(PRIVATE CONFIG_MODE PACKAGE OpenMesh)
vtk_module_find_package(PRIVATE PACKAGE nlohmann_json)
# PCL's imported targets drag in every VTK module PCL was built with (Qt included); link the two
# component libraries this module uses and their headers only.
find_library(PARALLAX_PCL_IO_LIBRARY NAMES pcl_io REQUIRED)
find_library(PARALLAX_PCL_COMMON_LIBRARY NAMES pcl_common REQUIRED)
find_path(PARALLAX_PCL_INCLUDE_DIR pcl/io/pcd_io.h PATH_SUFFIXES pcl-1.13 pcl-1.12 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
vtk_module_include(Parallax::IO SYSTEM PRIVATE ${PARALLAX_PCL_INCLUDE_DIR})
vtk_module_link(Parallax::IO PRIVATE OpenMeshCore nlohmann_json::nlohmann_json
  ${PARALLAX_PCL_IO_LIBRARY} ${PARALLAX_PCL_COMMON_LIBRARY} Eigen3::Eigen Boost::headers)
# GCC 12 reports false maybe-uninitialized warnings inside OpenMesh's inlined templates.
set_source_files_properties(vtkPxOpenMeshReader.cxx PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized")
