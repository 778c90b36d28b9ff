// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxClipPlane_h
#define pxClipPlane_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxTransform.h"

#include <array>
#include <string>

namespace parallax
{
/**
 * A user clipping plane in world coordinates: the points x with n . x + d >= 0 are kept (the
 * side the normal points to, as VTK's mapper clipping planes and OpenGL's gl_ClipDistance).
 * The normal need not be unit; the plane is the same for every positive multiple of (n, d).
 */
struct PARALLAXSOFTWARERENDER_EXPORT ClipPlane
{
  Vec3 Normal{ 0, 0, 1 };
  double D = 0.0;
  bool Enabled = true;

  /** n . p + d (>= 0: kept). */
  double value(const Vec3& p) const;
  /** The other half space: (-n, -d). */
  ClipPlane flipped() const;
  /** A point on the plane (the foot of the perpendicular from the origin). */
  Vec3 origin() const;
  /**
   * The plane as a homogeneous 4-vector in clip coordinates for the column-vector
   * world-to-clip matrix M (projection * view): a clip-space point c keeps c . q >= 0 exactly
   * where its world point keeps n . x + d >= 0 (q = M^-T (n, d)). Throws parallax::Error for
   * a singular M.
   */
  std::array<double, 4> inClipSpace(const Transform& worldToClip) const;

  /**
   * "nx,ny,nz,d" (four numbers, the normal not zero); throws parallax::Error naming source
   * and the text.
   */
  static ClipPlane parse(const std::string& text, const std::string& source = "--clip-plane");

  bool operator==(const ClipPlane& o) const
  {
    return Normal == o.Normal && D == o.D && Enabled == o.Enabled;
  }
  bool operator!=(const ClipPlane& o) const { return !(*this == o); }
};
} // namespace parallax

#endif
