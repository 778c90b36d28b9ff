vtk_module_add_module(Parallax::Scene
  CLASSES
    vtkPxFileReader
    vtkPxRegistryFilter
  SOURCES
    pxFilterRegistry.cxx
    pxGeometryCache.cxx
    pxProceduralSources.cxx
    pxScene.cxx
    pxSceneDocument.cxx
    pxSceneFile.cxx
    pxSceneRenderer.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxFilterRegistry.h
    pxGeometryCache.h
    pxProceduralSources.h
    pxScene.h
    pxSceneDocument.h
    pxSceneFile.h
    pxSceneRenderer.h)
vtk_module_find_package(PRIVATE PACKAGE nlohmann_json)
vtk_module_link(Parallax::Scene PRIVATE nlohmann_json::nlohmann_json)
