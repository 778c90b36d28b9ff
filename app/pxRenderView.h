// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxRenderView_h
#define pxRenderView_h

#include <QImage>

class QWidget;
class vtkRenderWindow;
class vtkRenderWindowInteractor;
class vtkRenderer;

namespace parallax
{
namespace gui
{
/**
 * The 3D view as the main window sees it. The mono implementation is QVTKRenderView
 * (QVTKOpenGLNativeWidget); a quad-buffer stereo view (QVTKOpenGLStereoWidget, which cannot
 * live in every container) can replace it without the rest of the GUI changing.
 */
class RenderView
{
public:
  virtual ~RenderView();

  /** The widget to put in the window; owned by its Qt parent. */
  virtual QWidget* widget() = 0;
  virtual vtkRenderWindow* renderWindow() = 0;
  virtual vtkRenderWindowInteractor* interactor() = 0;
  /** The renderer the scene goes into. */
  virtual vtkRenderer* renderer() = 0;
  /** Render now if the view is on screen (otherwise when it first appears). */
  virtual void render() = 0;
  /** The current frame of the view (rendered first); a null image before it is shown. */
  virtual QImage grabFrame() = 0;

protected:
  RenderView() = default;
  RenderView(const RenderView&) = delete;
  RenderView& operator=(const RenderView&) = delete;
};
} // namespace gui
} // namespace parallax

#endif
