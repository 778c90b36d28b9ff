vtk_module_add_module(Parallax::Exploration
  CLASSES
    vtkPxLASReader
    vtkPxPVDReader
  SOURCES
    pxArrayStatistics.cxx
    pxColorMap.cxx
    pxColorMapping.cxx
    pxExplorationDecorator.cxx
    pxExplorationFilters.cxx
    pxExplorationReaders.cxx
    pxExplorationSection.cxx
    pxExplorationView.cxx
    pxGeoFrame.cxx
    pxGeoReader.cxx
    pxMeasure.cxx
    pxMeasureWidgets.cxx
    pxImageSlice.cxx
    pxProbe.cxx
    pxTimeRange.cxx
    pxVolumePresets.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxArrayStatistics.h
    pxColorMap.h
    pxColorMapping.h
    pxExplorationDecorator.h
    pxExplorationFilters.h
    pxExplorationReaders.h
    pxExplorationSection.h
    pxExplorationView.h
    pxGeoFrame.h
    pxGeoReader.h
    pxMeasure.h
    pxMeasureWidgets.h
    pxImageSlice.h
    pxProbe.h
    pxTimeRange.h
    pxVolumePresets.h)

# GDCM (DICOM through its VTK bridge), GDAL/OGR and GeographicLib stay inside the .cxx files.
# GDCM's and GDAL's CMake configs are not needed: link the libraries by path.
find_library(PARALLAX_VTKGDCM_LIBRARY NAMES vtkgdcm-9.1 vtkgdcm REQUIRED)
find_library(PARALLAX_GDCM_MSFF_LIBRARY NAMES gdcmMSFF REQUIRED)
find_library(PARALLAX_GDCM_DSED_LIBRARY NAMES gdcmDSED REQUIRED)
find_library(PARALLAX_GDCM_COMMON_LIBRARY NAMES gdcmCommon REQUIRED)
find_path(PARALLAX_GDCM_INCLUDE_DIR gdcmIPPSorter.h PATH_SUFFIXES gdcm-3.0 REQUIRED)
find_path(PARALLAX_VTKGDCM_INCLUDE_DIR vtkGDCMImageReader.h
  PATH_SUFFIXES gdcm-3.0/vtk-9.1 REQUIRED)
find_library(PARALLAX_GDAL_LIBRARY NAMES gdal REQUIRED)
find_path(PARALLAX_GDAL_INCLUDE_DIR ogrsf_frmts.h PATH_SUFFIXES gdal REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
vtk_module_include(Parallax::Exploration SYSTEM PRIVATE
  ${PARALLAX_GDCM_INCLUDE_DIR} ${PARALLAX_VTKGDCM_INCLUDE_DIR} ${PARALLAX_GDAL_INCLUDE_DIR}
  ${GeographicLib_INCLUDE_DIRS})
vtk_module_link(Parallax::Exploration PRIVATE
  ${PARALLAX_VTKGDCM_LIBRARY} ${PARALLAX_GDCM_MSFF_LIBRARY} ${PARALLAX_GDCM_DSED_LIBRARY}
  ${PARALLAX_GDCM_COMMON_LIBRARY} ${PARALLAX_GDAL_LIBRARY} ${GeographicLib_LIBRARIES})
vtk_module_find_package(PRIVATE PACKAGE nlohmann_json)
vtk_module_link(Parallax::Exploration PRIVATE nlohmann_json::nlohmann_json)
