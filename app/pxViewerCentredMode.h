// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxViewerCentredMode_h
#define pxViewerCentredMode_h

#include "pxSceneRenderer.h"
#include "pxTransform.h"
#include "pxViewerSettings.h"

#include <vtkSmartPointer.h> // for the members

#include <memory>

class vtkCallbackCommand;
class vtkMatrix4x4;
class vtkObject;
class vtkProp;
class vtkPxStereoPass;
class vtkRenderWindow;
class vtkRenderer;

namespace parallax
{
class RayPicker;
namespace gui
{
class RenderView;

/**
 * Viewer-centred rendering of the main view: installs a vtkPxStereoPass on the view's
 * renderer for one screen of a display configuration, with the chosen stereo mode, eye
 * parameters and head pose, and takes it off again (the normal camera comes back).
 *
 * Navigation (the pass's world-to-room transform) is fit * inverse(V0) * V: `fit` scales and
 * moves the scene's bounding sphere to the centre of the screens with a radius of 0.4 times
 * the smallest screen side (the rule of `parallax render --display`); V is the view
 * transform of the renderer's interactive camera, which the mouse still moves with the
 * trackball or fly styles, and V0 the same camera when the mode was turned on (or the
 * navigation reset). So the user's interaction turns, moves and zooms the scene in the room,
 * about the scene's centre, as seen from the head. The interactive camera starts on the line
 * from the head to the screens' centre, so dragging sideways turns the scene about the room's
 * vertical and wheel zooming brings it towards the viewer.
 *
 * The physical screen fills the whole frustum, so the view keeps the screen's aspect ratio
 * (twice it for side-by-side): the renderer gets the largest centred viewport of that shape
 * and two black bar renderers fill the rest of the window.
 */
class ViewerCentredMode
{
public:
  ViewerCentredMode();
  ~ViewerCentredMode();
  ViewerCentredMode(const ViewerCentredMode&) = delete;
  ViewerCentredMode& operator=(const ViewerCentredMode&) = delete;

  /** The view and scene to work on (nullptr: none). Turn the mode off before switching. */
  void attach(RenderView* view, SceneRenderer* scene);

  /** Install the pass (saving the normal camera). */
  void enable(const ViewerSettings& settings);
  /** Remove the pass and restore the normal camera. */
  void disable();
  bool isEnabled() const { return this->Enabled; }

  /** New parameters (screen, mode, eyes, head); a new configuration refits the scene. */
  void apply(const ViewerSettings& settings);
  const ViewerSettings& settings() const { return this->Current; }

  /** Recompute the fit before the next frame (the scene's objects changed). */
  void invalidateFit() { this->FitDirty = true; }
  /** Back to the fit alone (Reset View in this mode). */
  void resetNavigation();

  /** The camera to restore when the mode is turned off (and to store when saving). */
  CameraSpec normalCamera() const { return this->Normal; }
  void setNormalCamera(const CameraSpec& camera) { this->Normal = camera; }

  vtkPxStereoPass* pass() const { return this->Pass; }
  /** World (scene) to room, as of the last frame (or the fit before the first). */
  Transform navigation() const;
  Transform fit() const { return this->Fit; }
  /** The scene's bounds (world) that the fit used. */
  const double* fittedBounds() const { return this->Bounds; }

  /**
   * The eyes the stereo mode needs are in front of the screen. When not, the pass could draw
   * nothing, so the view shows black instead of a stale frame.
   */
  bool eyesInFront() const;

  /**
   * What the tracked viewer sees at a display pixel of the view (VTK: device pixels from the
   * lower left): the nearest actor along the eye's line of sight through that point of the
   * physical screen (vtkPxStereoPass::GetPickRay), nullptr for none, on the black bars or
   * with the eye behind the screen. World position of the hit in `position` when given.
   */
  vtkProp* pick(double x, double y, Vec3* position = nullptr);

  /** The view's window does quad-buffer stereo (a stereo visual, CrystalEyes stereo). */
  bool windowHasQuadBuffer() const;
  /** What the pass shows for `requested` on this window (quad-buffer may fall back). */
  StereoMode expectedMode(StereoMode requested) const;

  /** The fit-to-display transform (world to room) for bounds (VTK order) and a display. */
  static Transform fitToDisplay(const double bounds[6], const DisplayConfiguration& display);
  /** View transform (world to camera) of a camera at position looking at focal. */
  static Transform lookAt(const Vec3& position, const Vec3& focal, const Vec3& up);

private:
  static void onStart(vtkObject*, unsigned long, void* clientData, void*);
  void updateViewports();
  void updateFit();
  void updateNavigation();
  void makeReferenceCamera();
  void configurePass();
  void updateWindowStereo();

  RenderView* View = nullptr;
  SceneRenderer* Scene = nullptr;
  vtkRenderer* Renderer = nullptr;
  vtkSmartPointer<vtkPxStereoPass> Pass;
  std::unique_ptr<RayPicker> Picker;
  vtkSmartPointer<vtkMatrix4x4> Navigation;
  vtkSmartPointer<vtkRenderer> Bars[2];
  vtkCallbackCommand* StartObserver = nullptr;
  unsigned long StartTag = 0;
  vtkRenderWindow* Window = nullptr;
  ViewerSettings Current;
  CameraSpec Normal;
  Transform Fit;
  Transform ReferenceInverse; // inverse(V0)
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  bool Enabled = false;
  bool FitDirty = true;
};
} // namespace gui
} // namespace parallax

#endif
