// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxRoomView_h
#define pxRoomView_h

#include "pxTransform.h"
#include "pxViewerSettings.h"

#include <vtkSmartPointer.h> // for the members

#include <memory>
#include <string>
#include <vector>

class QWidget;
class vtkActor;
class vtkBillboardTextActor3D;
class vtkCallbackCommand;
class vtkInteractorStyleTrackballCamera;
class vtkObject;
class vtkPolyData;

namespace parallax
{
namespace gui
{
class QVTKRenderView;
class RenderView;

/**
 * The "Room" view: a small third-person 3D view of the display set-up in room coordinates
 * (metres, y up). Each screen is a translucent quad with its name (the main view's screen in
 * amber, the others blue); the head is a sphere with a nose along its view direction and the
 * two eyes (left red, right cyan); each eye's frustum to the main view's screen is drawn as
 * four lines to the screen's corners; the scene's fitted bounding box shows where the scene
 * sits in the room; short axes mark the room origin (x red, y green, z blue). Drag to turn
 * the room view (trackball); it has no other keys.
 */
class RoomView
{
public:
  explicit RoomView(QWidget* parent);
  ~RoomView();
  RoomView(const RoomView&) = delete;
  RoomView& operator=(const RoomView&) = delete;

  QWidget* widget();
  RenderView& view();

  /**
   * Show this set-up. sceneBounds (world, VTK order; invalid = none) are drawn through
   * navigation (world to room). A new configuration also resets the room camera.
   */
  void update(const ViewerSettings& settings,
    const Transform& navigation,
    const double sceneBounds[6]);
  /** Look at all of the room's geometry from behind and above the default viewer. */
  void resetCamera();
  /** Render now (if shown). */
  void render();

  // For tests.
  int screenCount() const { return static_cast<int>(this->Screens.size()); }
  vtkActor* screenActor(int index) const;
  std::string screenLabel(int index) const;
  vtkActor* headActor() const { return this->Head; }
  vtkActor* frustumActor(int eye) const
  {
    return eye == 0 ? this->LeftFrustum : this->RightFrustum;
  }
  /** Points of the frustum lines of one eye (0 left, 1 right): eye, corner, eye, corner, ... */
  vtkPolyData* frustumLines(int eye) const;
  vtkActor* sceneBoxActor() const { return this->SceneBox; }

private:
  struct ScreenProps
  {
    vtkSmartPointer<vtkActor> Quad;
    vtkSmartPointer<vtkBillboardTextActor3D> Label;
  };
  void rebuildScreens(const ViewerSettings& settings);

  std::unique_ptr<QVTKRenderView> View;
  vtkSmartPointer<vtkInteractorStyleTrackballCamera> Style;
  vtkCallbackCommand* KeyFilter = nullptr;
  unsigned long KeyTag = 0;
  std::vector<ScreenProps> Screens;
  vtkSmartPointer<vtkActor> Head;
  vtkSmartPointer<vtkActor> Nose;
  vtkSmartPointer<vtkActor> LeftEye;
  vtkSmartPointer<vtkActor> RightEye;
  vtkSmartPointer<vtkActor> LeftFrustum;
  vtkSmartPointer<vtkActor> RightFrustum;
  vtkSmartPointer<vtkActor> SceneBox;
  vtkSmartPointer<vtkActor> Axes;
  ViewerSettings Shown;
  bool HaveShown = false;
  int ShownScreen = -1;
};
} // namespace gui
} // namespace parallax

#endif
