vtk_module_add_module(Parallax::Mocap
  SOURCES
    pxMarkerTrial.cxx
  HEADERS
    pxMarkerTrial.h)
