// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCollisionScene_h
#define pxCollisionScene_h

#include "ParallaxCollisionModule.h"
#include "pxAabb.h"
#include "pxCollisionSimulation.h"
#include "pxRigidBody.h"

#include <string>
#include <vector>

namespace parallax
{
class Scene;

/**
 * Rigid bodies for a simulation from a Parallax scene: every visible node with an object
 * becomes a body (its surface in world coordinates, triangulated); the scene's top-level
 * section "extensions": { "collision": { ... } } sets them in motion:
 *
 *   "collision": {
 *     "world": { "min": [x, y, z], "max": [x, y, z] },   walls that reflect (default: the
 *                                                        bodies' bounds, grown by half)
 *     "restitution": 0.8, "max_acceleration": 0.0, "frame_seconds": 0.0166667,
 *     "bodies": { "<node name>": { "velocity": [..], "angular_velocity": [..] (rad/s),
 *                                  "max_acceleration": 2.0, "mass": 1.0, "fixed": false }, ... }
 *   }
 *
 * Nodes not listed under "bodies" (and "fixed": true) are immovable obstacles. Throws
 * parallax::Error(source, ...) naming the key or the node for bad values, unknown node
 * names, nodes whose surface has no triangles, and scenes without a movable body.
 */
struct PARALLAXCOLLISION_EXPORT CollisionScene
{
  std::vector<RigidBody> Bodies;
  std::vector<std::string> Names;
  Aabb World;
  /** Restitution, acceleration bound and frame length from the section (others default). */
  SimulationOptions Options;

  static CollisionScene fromScene(const Scene& scene, const std::string& source);
  /** Scene::load(path), then fromScene. */
  static CollisionScene load(const std::string& path);
};
} // namespace parallax

#endif
