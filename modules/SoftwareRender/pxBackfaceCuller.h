// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBackfaceCuller_h
#define pxBackfaceCuller_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxTransform.h"

#include <array>
#include <cstddef>
#include <vector>

namespace parallax
{
/**
 * Stage 2: backface elimination as in the seed (II.3). The polygon normal N_p comes from
 * three (non-collinear) corners, V1 = P1 - P0, V2 = P2 - P0, N_p = V1 x V2, which with VTK's
 * counter-clockwise front faces points out of the surface. The line of sight N is taken from
 * the polygon towards the viewer, N = E - P0 (E the centre of projection; the origin of the
 * view coordinate system for a perspective camera), so the seed's "invisible if the angle
 * between N_p and N exceeds 90 degrees" reads: culled if N_p . N <= 0. Edge-on polygons
 * (N_p . N == 0, which cover no pixels) and degenerate ones (N_p == 0) are culled too.
 *
 * The test is exact in view coordinates before projection, which is where the seed puts it,
 * and agrees with the sign of the projected (screen) area for a perspective projection.
 */
class PARALLAXSOFTWARERENDER_EXPORT BackfaceCuller
{
public:
  static Vec3 polygonNormal(const Vec3& p0, const Vec3& p1, const Vec3& p2);
  static bool isBackFace(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& eye);
  /** How many of the triangles (indices into points) are back faces seen from eye. */
  static std::size_t countBackFaces(const std::vector<Vec3>& points,
    const std::vector<std::array<int, 3>>& triangles,
    const Vec3& eye);
};
} // namespace parallax

#endif
