// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoftwareCamera_h
#define pxSoftwareCamera_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxPhongReflection.h"
#include "pxTransform.h"

#include <optional>

namespace parallax
{
struct CameraSpec;

/**
 * What the software renderer looks through: a view matrix (world -> view coordinates, eye at
 * the origin looking down -z) and a projection matrix (view -> clip space, OpenGL
 * convention), both column-vector Transforms as PerspectiveProjection and
 * OffAxisProjection::kooima() make them, the image size and the background.
 */
struct PARALLAXSOFTWARERENDER_EXPORT SoftwareCamera
{
  Transform View;
  Transform Projection;
  int Width = 640;
  int Height = 480;
  /** The background; with BackgroundTop a vertical gradient from Background at the bottom. */
  Color3 Background{ 0, 0, 0 };
  std::optional<Color3> BackgroundTop;

  /** A scene camera (vtkCamera's conventions: vertical view angle) with a clipping range. */
  static SoftwareCamera fromSpec(const CameraSpec& spec,
    int width,
    int height,
    double nearZ,
    double farZ);
};
} // namespace parallax

#endif
