vtk_module_add_module(Parallax::Rendering
  CLASSES
    vtkPxStereoPass
  SOURCES
    pxStereoMode.cxx
  HEADERS
    pxStereoMode.h)
