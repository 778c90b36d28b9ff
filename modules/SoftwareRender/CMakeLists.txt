vtk_module_add_module(Parallax::SoftwareRender
  CLASSES
    vtkPxVertexNormals
  SOURCES
    pxBackfaceCuller.cxx
    pxBresenhamLine.cxx
    pxClipPlane.cxx
    pxClipVertex.cxx
    pxDepthBuffer.cxx
    pxFrameBuffer.cxx
    pxMeshTopology.cxx
    pxMeshTopologyCache.cxx
    pxPerspectiveProjection.cxx
    pxPhongReflection.cxx
    pxPolygonClipper.cxx
    pxPolygonRasterizer.cxx
    pxScanConverter.cxx
    pxSeedTransform.cxx
    pxShadingMaterial.cxx
    pxShadingOverrides.cxx
    pxShadingSettings.cxx
    pxSoftwareCamera.cxx
    pxSoftwareImageComparison.cxx
    pxSoftwareLight.cxx
    pxSoftwareRenderer.cxx
    pxVertexNormals.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxBackfaceCuller.h
    pxBresenhamLine.h
    pxClipPlane.h
    pxClipVertex.h
    pxDepthBuffer.h
    pxFrameBuffer.h
    pxMeshTopology.h
    pxMeshTopologyCache.h
    pxPerspectiveProjection.h
    pxPhongReflection.h
    pxPolygonClipper.h
    pxPolygonRasterizer.h
    pxScanConverter.h
    pxSeedTransform.h
    pxShadingMaterial.h
    pxShadingOverrides.h
    pxShadingSettings.h
    pxSoftwareCamera.h
    pxSoftwareFrame.h
    pxSoftwareImageComparison.h
    pxSoftwareLight.h
    pxSoftwareMesh.h
    pxSoftwareOptions.h
    pxSoftwareRenderer.h
    pxVertexNormals.h)
vtk_module_find_package(PRIVATE PACKAGE Threads)
vtk_module_find_package(PRIVATE PACKAGE nlohmann_json)
# OpenMesh stays inside pxVertexNormals.cxx (no OpenMesh type in a header).
vtk_module_find_package(PRIVATE CONFIG_MODE PACKAGE OpenMesh)
vtk_module_link(Parallax::SoftwareRender PRIVATE Threads::Threads nlohmann_json::nlohmann_json
  OpenMeshCore)
# GCC 12 reports false maybe-uninitialized warnings inside OpenMesh's inlined templates.
set_source_files_properties(pxVertexNormals.cxx PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized")
