// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSoftwareCamera.h"

#include "pxPerspectiveProjection.h"
#include "pxScene.h"

namespace parallax
{
SoftwareCamera SoftwareCamera::fromSpec(const CameraSpec& spec,
  int width,
  int height,
  double nearZ,
  double farZ)
{
  SoftwareCamera c;
  c.View = PerspectiveProjection::lookAt(spec.Position, spec.FocalPoint, spec.ViewUp);
  c.Projection = PerspectiveProjection::symmetric(
    spec.ViewAngle, static_cast<double>(width) / height, nearZ, farZ);
  c.Width = width;
  c.Height = height;
  return c;
}
} // namespace parallax
