// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPerspectiveProjection_h
#define pxPerspectiveProjection_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxSeedTransform.h"
#include "pxTransform.h"

#include <array>

namespace parallax
{
/** A vertex after the viewport mapping: window x, y (pixels, y up), depth in [0, 1], 1/w. */
struct PARALLAXSOFTWARERENDER_EXPORT WindowPoint
{
  double X = 0, Y = 0, Depth = 0, InvW = 1;
};

/**
 * Stage 3: perspective projection into the canonical view volume. Matrices are column-vector
 * Transforms in OpenGL's convention -- the one OffAxisProjection::kooima() returns and
 * vtkCamera uses: eye at the origin looking down -z, clip space -w <= x, y, z <= w, the near
 * plane at z_ndc = -1 and the far plane at +1. (The seed's six steps, II.6.4, end with the
 * near plane at +1 and a z-buffer that keeps the largest z; here the smallest depth wins. It
 * is the same test mirrored.)
 *
 * Window coordinates: pixel (i, j) is the unit square [i, i+1) x [j, j+1) with its centre at
 * (i + 0.5, j + 0.5); row 0 is the bottom row (VTK's image order); depth = (z_ndc + 1) / 2.
 */
class PARALLAXSOFTWARERENDER_EXPORT PerspectiveProjection
{
public:
  /** World -> view (eye) coordinates as vtkCamera / gluLookAt: eye at 0, looking down -z. */
  static Transform lookAt(const Vec3& eye, const Vec3& focalPoint, const Vec3& viewUp);
  /** glFrustum: extents of the window on the near plane, 0 < near < far. */
  static Transform frustum(double left,
    double right,
    double bottom,
    double top,
    double nearZ,
    double farZ);
  /** Symmetric frustum from a vertical view angle (degrees) and aspect = width / height. */
  static Transform symmetric(double viewAngleDeg, double aspect, double nearZ, double farZ);

  /**
   * The centre of projection in view coordinates: the point that the projection sends to
   * x = y = w = 0. (0, 0, 0) for frustum(), symmetric() and OffAxisProjection::kooima().
   * Throws parallax::Error when there is none (a parallel projection).
   */
  static Vec3 centreOfProjection(const Transform& projection);

  /** Divide by w and map the canonical view volume to a width x height window. */
  static WindowPoint toWindow(const Vec4& clip, int width, int height);
};
} // namespace parallax

#endif
