vtk_module_add_module(Parallax::Rendering
  CLASSES
    vtkPxStereoPass
  SOURCES
    pxStereoMode.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxStereoMode.h)
