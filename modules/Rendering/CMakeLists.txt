vtk_module_add_module(Parallax::Rendering
  CLASSES
    vtkPxStereoPass
  SOURCES
    pxGpuShading.cxx
    pxStereoMode.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxGpuShading.h
    pxStereoMode.h)
