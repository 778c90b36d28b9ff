vtk_module_add_module(Parallax::Rendering
  CLASSES
    vtkPxStereoPass
  SOURCES
    pxDepthPrecision.cxx
    pxGpuShading.cxx
    pxRayPicker.cxx
    pxSceneShading.cxx
    pxRenderPassRegistry.cxx
    pxStereoMode.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxDepthPrecision.h
    pxGpuShading.h
    pxRayPicker.h
    pxSceneShading.h
    pxRenderPassRegistry.h
    pxStereoMode.h)
