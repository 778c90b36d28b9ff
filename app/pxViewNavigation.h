// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxViewNavigation_h
#define pxViewNavigation_h

#include <QObject>
#include <QPoint>
#include <QString>

#include <vtkInteractorStyleFlight.h>          // for a vtkNew member
#include <vtkInteractorStyleTrackballCamera.h> // for a vtkNew member
#include <vtkNew.h>                            // for the members
#include <vtkPropPicker.h>                     // for a vtkNew member

#include <functional>
#include <optional>

class vtkCallbackCommand;
class vtkObject;
class vtkProp;

namespace parallax
{
namespace gui
{
class RenderView;

/**
 * How the mouse and keys move the camera in the 3D view, and clicking to select.
 *
 * Two modes: Trackball (vtkInteractorStyleTrackballCamera: left drag rotates, middle drag or
 * Shift+left pans, wheel or right drag zooms) and Fly (vtkInteractorStyleFlight: hold left to
 * fly forward, right to fly back, steer with the mouse or the arrow keys, A/Z forward/back,
 * Shift faster, Ctrl sidestep, +/- change the step). VTK's own single-key commands that would
 * change the scene behind the undo stack (w/s wireframe/surface, 3 stereo, p pick box, e/q
 * exit, r reset, u user) are swallowed; the menus provide those that matter.
 *
 * A left click without dragging picks the prop under the cursor and reports it with
 * propClicked (nullptr for the background). Clicks are watched on the Qt widget, because the
 * VTK styles grab the interactor's mouse events between press and release.
 */
class ViewNavigation : public QObject
{
  Q_OBJECT

public:
  enum class Mode
  {
    Trackball,
    Fly
  };

  ViewNavigation(RenderView& view, QObject* parent = nullptr);
  ~ViewNavigation() override;

  void setMode(Mode mode);
  Mode mode() const { return this->Current; }

  /** "trackball" / "fly" (the values stored in the settings). */
  static QString modeName(Mode mode);
  static Mode parseMode(const QString& text, Mode fallback = Mode::Trackball);

  /** Clicks select (default). */
  void setPickingEnabled(bool on) { this->Picking = on; }
  bool pickingEnabled() const { return this->Picking; }

  /**
   * Another way to pick, given the display pixel (VTK: device pixels from the lower left);
   * it returns std::nullopt to leave the click to VTK's prop picker. The viewer-centred view
   * picks along the tracked eye's line of sight this way.
   */
  using PickFunction = std::function<std::optional<vtkProp*>(double x, double y)>;
  void setPickFunction(PickFunction pick) { this->Pick = std::move(pick); }

  /** Pick at a widget position (Qt coordinates, origin top left); nullptr if nothing is there. */
  vtkProp* pickAt(const QPoint& widgetPosition);

signals:
  void propClicked(vtkProp* prop);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  static void onChar(vtkObject* caller, unsigned long eventId, void* clientData, void* callData);

  RenderView& View;
  Mode Current = Mode::Trackball;
  vtkNew<vtkInteractorStyleTrackballCamera> Trackball;
  vtkNew<vtkInteractorStyleFlight> Flight;
  vtkNew<vtkPropPicker> Picker;
  vtkCallbackCommand* KeyFilter;
  unsigned long KeyTag = 0;
  QPoint PressPosition;
  bool Pressed = false;
  bool Picking = true;
  PickFunction Pick;
};
} // namespace gui
} // namespace parallax

#endif
