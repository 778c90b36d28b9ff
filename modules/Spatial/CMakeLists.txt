vtk_module_add_module(Parallax::Spatial
  CLASSES
    vtkPxBSPDepthSortFilter
    vtkPxBSPTree
    vtkPxOctreeFilter
    vtkPxOctreeLeavesFilter
    vtkPxPointCloudLODFilter
  SOURCES
    pxBSPPowerWeights.cxx
    pxBSPTree.cxx
    pxMeshInsideTest.cxx
    pxPointOctree.cxx
    pxRegionOctree.cxx
    pxSpatialRegistration.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxBSPTree.h
    pxMeshInsideTest.h
    pxPointOctree.h
    pxRegionOctree.h
    pxSpatialRegistration.h
  PRIVATE_HEADERS
    pxBSPPowerWeights.h)

# CGAL stays inside pxMeshInsideTest.cxx (exact predicates for inside/outside of a closed mesh).
vtk_module_find_package(PRIVATE PACKAGE CGAL)
vtk_module_link(Parallax::Spatial PRIVATE CGAL::CGAL)
