// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxScreenWindows_h
#define pxScreenWindows_h

#include "pxSceneDocument.h"

#include <QObject>

#include <memory>
#include <vector>

class QWidget;
class vtkPxStereoPass;

namespace parallax
{
namespace gui
{
class MainWindow;
class RenderView;

/**
 * One top-level window per screen of the viewer-centred display (a CAVE's walls, a
 * workbench's table and wall), each rendering its screen for the tracked head with the main
 * view's stereo mode, eye parameters and navigation, so the windows can be moved onto the
 * projectors or monitors of the real set-up. The windows follow the main view live: after each
 * of its frames they take over its settings and navigation (mouse navigation happens in the
 * main view) and render; scene edits reach them through the document. Turning them on turns
 * the viewer-centred mode on; a configuration with another number of screens gets as many
 * windows.
 */
class ScreenWindows : public QObject
{
  Q_OBJECT
public:
  explicit ScreenWindows(MainWindow& window);
  ~ScreenWindows() override;

  void setOpen(bool on);
  bool isOpen() const { return this->Open; }
  int count() const { return static_cast<int>(this->Windows.size()); }
  /** The i-th screen's window and view (for tests and the screen-placement of users). */
  QWidget* window(int i) const;
  RenderView& view(int i) const;
  vtkPxStereoPass* pass(int i) const;

  /** The main view finished a frame: update and render the windows (soon, not inside it). */
  void mainFrameDone();
  /** Update and render now. */
  void refresh();

signals:
  /** The windows opened or closed (also when the user closes one of them). */
  void openChanged(bool open);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  struct ScreenWindow;
  void rebuild();
  void onSceneChanged(const SceneChange& change);

  MainWindow& Main;
  std::vector<std::unique_ptr<ScreenWindow>> Windows;
  std::vector<SceneChange> Pending;
  int ListenerHandle = -1;
  bool Open = false;
  bool Scheduled = false;
};
} // namespace gui
} // namespace parallax

#endif
