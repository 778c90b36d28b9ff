vtk_module_add_module(Parallax::Core
  CLASSES
    vtkPxOutputWindow
  SOURCES
    pxAlgorithmMonitor.cxx
    pxAtomicFile.cxx
    pxReporter.cxx
    pxResources.cxx
    pxShadingModel.cxx
    pxTransform.cxx
    pxUnits.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxAlgorithmMonitor.h
    pxAtomicFile.h
    pxError.h
    pxReporter.h
    pxResources.h
    pxShadingModel.h
    pxTransform.h
    pxUnits.h
    pxVectorMath.h)

vtk_module_definitions(Parallax::Core PRIVATE
  PARALLAX_VERSION="${PROJECT_VERSION}"
  PARALLAX_SOURCE_DATA_DIR="${PARALLAX_DATA_DIR}")
