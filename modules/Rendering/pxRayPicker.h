// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxRayPicker_h
#define pxRayPicker_h

#include "ParallaxRenderingModule.h"

#include "pxTransform.h"
#include "pxVectorMath.h"

#include <vtkType.h>

#include <map>
#include <memory>

class vtkProp3D;
class vtkRenderer;

namespace parallax
{
/**
 * Picks the nearest surface along a world-space ray among a renderer's visible, pickable
 * actors. VTK's pickers cast their ray from the active camera, which is wrong when the view
 * is rendered for a tracked eye with a navigation transform (vtkPxStereoPass); this one takes
 * the ray itself (vtkPxStereoPass::GetPickRay). Each actor's data gets a cell locator, kept
 * until the data changes, so repeated clicks on a big mesh cost a tree walk each.
 */
class PARALLAXRENDERING_EXPORT RayPicker
{
public:
  RayPicker();
  ~RayPicker();
  RayPicker(const RayPicker&) = delete;
  RayPicker& operator=(const RayPicker&) = delete;

  struct Hit
  {
    vtkProp3D* Prop = nullptr; // nullptr: the ray hits nothing
    Vec3 Position{ 0, 0, 0 };  // world coordinates
    vtkIdType CellId = -1;
    double Distance = 0.0; // from the ray's origin, world units
  };

  /** The first surface in front of `origin` along `direction` (any length, not zero). */
  Hit pick(vtkRenderer* renderer, const Vec3& origin, const Vec3& direction);

private:
  struct Cache;
  std::unique_ptr<Cache> C;
};
} // namespace parallax

#endif
