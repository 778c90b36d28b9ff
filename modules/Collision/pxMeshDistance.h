// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeshDistance_h
#define pxMeshDistance_h

#include "ParallaxCollisionModule.h"
#include "pxCollisionMesh.h"
#include "pxPose.h"

#include <array>
#include <cstddef>

namespace parallax
{
/** The closest points of two placed meshes (world coordinates). */
struct MeshDistance
{
  /** 0 when the surfaces meet (exact test, CGAL); otherwise the Euclidean distance. */
  double Distance = 0.0;
  std::array<double, 3> PointA{};
  std::array<double, 3> PointB{};
  int TriangleA = -1;
  int TriangleB = -1;
  std::size_t TriangleTests = 0;
};

/**
 * Distance of two triangles in double precision: 0 when they intersect (exact predicate);
 * otherwise the smallest of the six vertex-triangle and nine edge-edge distances, where the
 * minimum of two disjoint triangles is attained (Ericson, Real-Time Collision Detection, 5.1).
 * pa and pb receive the closest points.
 */
PARALLAXCOLLISION_EXPORT double triangleDistance(const double* const a[3],
  const double* const b[3],
  double pa[3],
  double pb[3]);

/**
 * Distance between the surfaces of A at poseA and B at poseB: branch and bound over both
 * hierarchies (a node pair is skipped when its bounding spheres are farther apart than the
 * best distance so far), triangleDistance() on leaf pairs. Containment is not considered: a
 * mesh inside another has a positive surface distance. stopBelow > 0 ends the search as soon
 * as a distance below it is found (a lower distance may exist then).
 */
PARALLAXCOLLISION_EXPORT MeshDistance meshDistance(const CollisionMesh& a,
  const Pose& poseA,
  const CollisionMesh& b,
  const Pose& poseB,
  double stopBelow = 0.0);
} // namespace parallax

#endif
