// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxClipPlaneDragger_h
#define pxClipPlaneDragger_h

#include "ParallaxRenderingModule.h"

#include "pxClipPlane.h"

#include <functional>
#include <memory>

class vtkRenderWindowInteractor;
class vtkRenderer;

namespace parallax
{
/**
 * Drag a user clipping plane (ClipPlane, n . x + d >= 0 kept) in a 3D view with VTK's
 * vtkImplicitPlaneWidget2: the plane inside an outline of the given bounds, its normal as an
 * arrow. Dragging the plane moves it along the normal, dragging the arrow turns the normal;
 * the kept side stays the side the arrow points to. Every move reports the plane (finished
 * false), the release once more (finished true), so a caller can make one undo step per drag.
 */
class PARALLAXRENDERING_EXPORT ClipPlaneDragger
{
public:
  /** plane: the widget's plane (unit normal, Enabled as given to show()). */
  using Callback = std::function<void(const ClipPlane& plane, bool finished)>;

  ClipPlaneDragger();
  ~ClipPlaneDragger();
  ClipPlaneDragger(const ClipPlaneDragger&) = delete;
  ClipPlaneDragger& operator=(const ClipPlaneDragger&) = delete;

  /**
   * Show the widget for plane in renderer (events from interactor), with the outline around
   * bounds (xmin, xmax, ymin, ymax, zmin, zmax); its origin is the point of the plane nearest
   * the centre of bounds.
   */
  void show(vtkRenderWindowInteractor* interactor,
    vtkRenderer* renderer,
    const double bounds[6],
    const ClipPlane& plane);
  /** Remove the widget from the view. */
  void hide();
  bool visible() const;
  /** Follow an edit made elsewhere (a spin box, undo) without reporting it. */
  void setPlane(const ClipPlane& plane);
  /** The widget's plane now. */
  ClipPlane plane() const;
  void setCallback(Callback callback);

  /**
   * Move the widget's plane as a mouse drag would, with its start, interaction and end
   * events (for tests and scripted demos).
   */
  void dragTo(const Vec3& origin, const Vec3& normal);

  /** The plane through origin with normal (n . x + d >= 0 on the normal's side). */
  static ClipPlane through(const Vec3& origin, const Vec3& normal, bool enabled = true);
  /** The point of plane nearest p. */
  static Vec3 nearestPoint(const ClipPlane& plane, const Vec3& p);

private:
  struct Internals;
  std::unique_ptr<Internals> P;
};
} // namespace parallax

#endif
