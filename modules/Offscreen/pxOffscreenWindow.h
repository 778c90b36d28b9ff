// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxOffscreenWindow_h
#define pxOffscreenWindow_h

#include <memory>

class vtkGenericOpenGLRenderWindow;

namespace parallax
{
/**
 * A vtkGenericOpenGLRenderWindow on an OSMesa (software, llvmpipe) OpenGL 3.2 core context
 * that this object owns. No display server is needed. Only usable in executables built with
 * parallax_use_offscreen(). Throws parallax::Error if no context can be created.
 */
class OffscreenWindow
{
public:
  OffscreenWindow(int width, int height);
  ~OffscreenWindow();
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  vtkGenericOpenGLRenderWindow* window() const;
  int width() const;
  int height() const;

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};
} // namespace parallax

#endif
