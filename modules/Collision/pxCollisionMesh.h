// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCollisionMesh_h
#define pxCollisionMesh_h

#include "ParallaxCollisionModule.h"
#include "pxBvh.h"
#include "pxPose.h"
#include "pxTriangleMesh.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace parallax
{
/**
 * A triangle mesh prepared for collision queries: validated, its degenerate triangles found
 * (exactly: collinear or coincident corners), a Bvh over the others, and whether it is closed
 * (CGAL: after merging identical points the soup orients into a closed 2-manifold), which
 * decides whether containment can be tested against it.
 *
 * Degenerate triangles never reach CGAL's triangle predicates (their precondition); they are
 * listed by degenerateTriangles() so front ends report them, and left out of the hierarchy.
 */
class PARALLAXCOLLISION_EXPORT CollisionMesh
{
public:
  /** Throws parallax::Error(name, ...) for an unusable mesh (TriangleMesh::validate). */
  explicit CollisionMesh(TriangleMesh mesh, std::string name = "mesh", int leafSize = 1);
  ~CollisionMesh();
  CollisionMesh(const CollisionMesh&) = delete;
  CollisionMesh& operator=(const CollisionMesh&) = delete;

  const std::string& name() const { return this->Name; }
  const TriangleMesh& mesh() const { return this->Geometry; }
  const Bvh& bvh() const { return this->Hierarchy; }
  const std::vector<int>& degenerateTriangles() const { return this->Degenerate; }
  bool closed() const { return this->Closed; }
  /** Bounding sphere of the whole mesh in its own frame. */
  const BoundingSphere& sphere() const { return this->Sphere; }

  /**
   * Does the solid bounded by this closed mesh, placed at pose, contain the world point p (the
   * surface counts)? Exact (CGAL Side_of_triangle_mesh) for the identity pose; otherwise p is
   * first taken into the mesh's frame by the inverse pose (one rounding per coordinate), which
   * only matters for points within about 1e-15 relative of the surface. Requires closed().
   */
  bool contains(const Pose& pose, const double p[3]) const;
  /** Build the containment oracle now (it is built on first use otherwise). */
  void prepareContainment() const;

private:
  std::string Name;
  TriangleMesh Geometry;
  Bvh Hierarchy;
  std::vector<int> Degenerate;
  bool Closed = false;
  BoundingSphere Sphere;
  struct Internal;
  std::unique_ptr<Internal> Impl;
};
} // namespace parallax

#endif
