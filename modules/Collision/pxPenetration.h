// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPenetration_h
#define pxPenetration_h

#include "ParallaxCollisionModule.h"
#include "pxCollisionMesh.h"
#include "pxNarrowPhase.h"
#include "pxPose.h"

#include <array>

namespace parallax
{
/** Contact of two intersecting meshes for the response: where, in which direction, how deep. */
struct Penetration
{
  bool Collide = false;
  /** Unit normal from A to B: moving B by Depth along it (or A against it) separates them. */
  std::array<double, 3> Normal{ 0, 0, 0 };
  double Depth = 0.0;
  /** The mean of the contact segments' midpoints (the contained mesh's centre for containment). */
  std::array<double, 3> Point{ 0, 0, 0 };
  ContactKind Kind = ContactKind::None;
};

/**
 * Contact normal and depth from the exact narrow phase: collide() gives the intersecting
 * triangle pairs and contact segments; the candidate directions are the normals of those
 * triangles, the cross products of their edges (A's edge x B's edge: the separating-axis
 * theorem's edge-edge axes, so two boxes in edge-edge contact get the depth along the common
 * perpendicular of the edges) and the line of centres, each with both signs; for each, the depth is
 * the overlap of the two meshes' projections, max over A of x.n - min over B of x.n, and the
 * direction with the smallest depth wins. Moving the meshes apart by more than Depth along Normal
 * separates them by a plane (so collide() says no afterwards). For convex meshes the depth is the
 * separation along that normal, exactly (up to rounding); for non-convex ones it can be more than
 * needed.
 */
PARALLAXCOLLISION_EXPORT Penetration penetration(const CollisionMesh& a,
  const Pose& poseA,
  const CollisionMesh& b,
  const Pose& poseB);
} // namespace parallax

#endif
