vtk_module_add_module(Parallax::Collision
  CLASSES
    vtkPxCollisionFilter
  SOURCES
    pxBroadPhase.cxx
    pxBvh.cxx
    pxCgalPredicates.cxx
    pxCollisionMesh.cxx
    pxCollisionSimulation.cxx
    pxMeshFile.cxx
    pxNarrowPhase.cxx
    pxTriangleMesh.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxAabb.h
    pxBroadPhase.h
    pxBvh.h
    pxCollisionMesh.h
    pxCollisionSimulation.h
    pxMeshFile.h
    pxNarrowPhase.h
    pxPose.h
    pxRigidBody.h
    pxTriangleMesh.h
  PRIVATE_HEADERS
    pxCgalPredicates.h)

# CGAL (exact predicates, polygon soups, Side_of_triangle_mesh) stays inside
# pxCgalPredicates.cxx: no CGAL type appears in a header of this module.
vtk_module_find_package(PRIVATE PACKAGE CGAL)
vtk_module_link(Parallax::Collision PRIVATE CGAL::CGAL)
