vtk_module_add_module(Parallax::Display
  SOURCES
    pxDisplayConfiguration.cxx
    pxHeadPose.cxx
    pxOffAxisProjection.cxx
    pxPerception.cxx
    pxTrackerDriver.cxx
    pxTrackerDriverCsv.cxx
    pxTrackerDriverOpenTrack.cxx
    pxTrackerDriverRegistry.cxx
    pxViewerSetup.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxDisplayConfiguration.h
    pxHeadPose.h
    pxOffAxisProjection.h
    pxPerception.h
    pxTrackerDriver.h
    pxTrackerDriverCsv.h
    pxTrackerDriverOpenTrack.h
    pxTrackerDriverRegistry.h
    pxViewerSetup.h)
vtk_module_find_package(PRIVATE PACKAGE nlohmann_json)
vtk_module_link(Parallax::Display PRIVATE nlohmann_json::nlohmann_json)
