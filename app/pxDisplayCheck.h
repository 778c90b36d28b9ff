// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDisplayCheck_h
#define pxDisplayCheck_h

#include <string>

namespace parallax
{
namespace gui
{
/**
 * Is there an X server to open windows on? Must be asked before QApplication is constructed:
 * without one, Qt's xcb platform aborts the process. Debian's VTK 9.1 renders through GLX
 * only, so the GUI needs X11 (or XWayland) and cannot use Qt's offscreen platform.
 */
class DisplayCheck
{
public:
  /**
   * True if the X display can be opened. Otherwise message is the complete line to print
   * (it names the reason and the headless alternative).
   *
   * The connection stays open until release(): an X server started without -noreset (Xvfb's
   * default) resets when its last client disconnects and refuses connections meanwhile, so
   * closing this probe right before Qt connects would race with that reset. A refused first
   * attempt is retried a few times for the same reason (the previous client just left).
   */
  static bool available(std::string& message);

  /** Close the probe connection (after QApplication has made its own). */
  static void release();

  /**
   * Make Qt use its xcb platform (QVTKOpenGLNativeWidget needs a GLX context); returns a
   * note if QT_QPA_PLATFORM asked for something else, or "".
   */
  static std::string forceXcbPlatform();

  DisplayCheck() = delete;
};
} // namespace gui
} // namespace parallax

#endif
