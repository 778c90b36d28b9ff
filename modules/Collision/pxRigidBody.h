// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxRigidBody_h
#define pxRigidBody_h

#include "pxCollisionMesh.h"
#include "pxPose.h"

#include <array>
#include <memory>

namespace parallax
{
/**
 * A rigid body: a triangle mesh (shared between bodies of the same shape), its pose over time
 * and what bounds its motion. MaxAcceleration is the upper bound |a| <= A that time-critical
 * detection turns into space-time bounds: over a step of length dt the body stays within its
 * bounding sphere moved along v dt, grown by A dt^2 / 2. Bodies turn about the centre of
 * their bounding sphere, which therefore does not move the sphere. For the impulse response
 * the inertia is that of a solid ball of the bounding radius (2/5 m r^2).
 */
struct RigidBody
{
  std::shared_ptr<const CollisionMesh> Mesh;
  Pose Where;
  std::array<double, 3> Velocity{ 0, 0, 0 };
  /** Angular velocity (rad/s about a world axis) about the centre of the bounding sphere. */
  std::array<double, 3> AngularVelocity{ 0, 0, 0 };
  double MaxAcceleration = 0.0;
  /** 1 / mass; 0 makes the body immovable (a wall, the floor): it neither moves nor yields. */
  double InverseMass = 1.0;
  bool Colliding = false; // set by the last frame

  /** World centre of the mesh's bounding sphere. */
  std::array<double, 3> center() const { return this->Where.apply(this->Mesh->sphere().Center); }
  double radius() const { return this->Mesh->sphere().Radius; }
};
} // namespace parallax

#endif
