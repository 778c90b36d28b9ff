vtk_module_add_module(Parallax::Rendering
  CLASSES
    vtkPxStereoPass
  SOURCES
    pxDepthPrecision.cxx
    pxGpuShading.cxx
    pxStereoMode.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxDepthPrecision.h
    pxGpuShading.h
    pxStereoMode.h)
