// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxClipVertex_h
#define pxClipVertex_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxSeedTransform.h"

namespace parallax
{
/**
 * A polygon corner on its way through the pipeline: homogeneous clip coordinates plus the
 * attributes the shading stages interpolate (view-space position and normal, a colour that
 * is the base colour -- or, for Gouraud shading, the lit colour of the corner).
 */
struct PARALLAXSOFTWARERENDER_EXPORT ClipVertex
{
  Vec4 Clip{ 0, 0, 0, 1 };
  Vec3 Position{ 0, 0, 0 };
  Vec3 Normal{ 0, 0, 1 };
  Vec3 Color{ 1, 1, 1 };

  /** a + t (b - a) for every member. Linear in clip space is linear in view space. */
  static ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t);
};
} // namespace parallax

#endif
