vtk_module_add_module(Parallax::Rendering
  CLASSES
    vtkPxStereoPass
  SOURCES
    pxClipPlaneDragger.cxx
    pxDepthPrecision.cxx
    pxGpuShading.cxx
    pxRayPicker.cxx
    pxSceneShading.cxx
    pxRenderPassRegistry.cxx
    pxStereoMode.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxClipPlaneDragger.h
    pxDepthPrecision.h
    pxGpuShading.h
    pxRayPicker.h
    pxSceneShading.h
    pxRenderPassRegistry.h
    pxStereoMode.h)
# vtkImplicitPlaneWidget2 for ClipPlaneDragger (only in its .cxx; VTK::InteractionWidgets is
# installed with VTK but not among the top level's components).
vtk_module_link(Parallax::Rendering PRIVATE VTK::InteractionWidgets)
