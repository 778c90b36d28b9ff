vtk_module_add_module(Parallax::Modeling
  CLASSES
    vtkPxBooleanFilter
    vtkPxImplicitShapeFunction
  SOURCES
    pxCsgTree.cxx
    pxImplicitShape.cxx
    pxMeshBoolean.cxx
    pxMeshMeasures.cxx
    pxModelingRegistration.cxx
    pxSplineSurface.cxx
    pxTeapot.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxCsgTree.h
    pxImplicitShape.h
    pxMeshBoolean.h
    pxMeshMeasures.h
    pxModelingRegistration.h
    pxSplineSurface.h)

# CGAL stays inside pxMeshBoolean.cxx (the one CGAL translation unit of this module);
# nlohmann-json inside the .cxx files that parse descriptions.
vtk_module_find_package(PRIVATE PACKAGE CGAL)
vtk_module_find_package(PRIVATE PACKAGE nlohmann_json)
vtk_module_link(Parallax::Modeling PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json)
# GCC 12 reports false maybe-uninitialized warnings inside CGAL's inlined templates.
set_source_files_properties(pxMeshBoolean.cxx PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
