// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTriangleMesh_h
#define pxTriangleMesh_h

#include "ParallaxCollisionModule.h"
#include "pxAabb.h"

#include <array>
#include <string>
#include <vector>

namespace parallax
{
/**
 * A triangle mesh in double precision: the geometry of a rigid body in its own frame. Points
 * may be shared between triangles or not (a triangle soup is fine).
 */
struct PARALLAXCOLLISION_EXPORT TriangleMesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<int, 3>> Triangles;

  Aabb bounds() const;
  /**
   * Throws parallax::Error(subject, reason) when the mesh cannot be used: no triangles, a
   * point with a NaN or infinite coordinate (naming the point), a triangle index out of range
   * (naming the triangle).
   */
  void validate(const std::string& subject) const;

  /** An axis-aligned box [min, max] as 12 triangles (outward orientation, closed). */
  static TriangleMesh box(const std::array<double, 3>& min, const std::array<double, 3>& max);
  /** A closed icosphere of the given radius around center (subdivisions 0: 20 triangles). */
  static TriangleMesh icosphere(const std::array<double, 3>& center,
    double radius,
    int subdivisions);
};
} // namespace parallax

#endif
