vtk_module_add_module(Parallax::Collision
  CLASSES
    vtkPxCollisionFilter
  SOURCES
    pxBroadPhase.cxx
    pxBvh.cxx
    pxCgalPredicates.cxx
    pxCollisionMesh.cxx
    pxCollisionScene.cxx
    pxCollisionSimulation.cxx
    pxMeshDistance.cxx
    pxMeshFile.cxx
    pxNarrowPhase.cxx
    pxPenetration.cxx
    pxSpaceTimeQueue.cxx
    pxTimeOfImpact.cxx
    pxTriangleMesh.cxx
  # Plain C++ (namespace parallax): installed, not wrapped for Python.
  NOWRAP_HEADERS
    pxAabb.h
    pxBroadPhase.h
    pxBvh.h
    pxCollisionMesh.h
    pxCollisionScene.h
    pxCollisionSimulation.h
    pxMeshDistance.h
    pxMeshFile.h
    pxNarrowPhase.h
    pxPenetration.h
    pxPose.h
    pxRigidBody.h
    pxRigidMotion.h
    pxSpaceTimeQueue.h
    pxTimeOfImpact.h
    pxTriangleMesh.h
  PRIVATE_HEADERS
    pxCgalPredicates.h)

# CGAL (exact predicates, polygon soups, Side_of_triangle_mesh) stays inside
# pxCgalPredicates.cxx: no CGAL type appears in a header of this module.
vtk_module_find_package(PRIVATE PACKAGE CGAL)
vtk_module_link(Parallax::Collision PRIVATE CGAL::CGAL)
