// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxQVTKStereoRenderView_h
#define pxQVTKStereoRenderView_h

#include "pxRenderView.h"

#include <vtkGenericOpenGLRenderWindow.h> // for a vtkNew member
#include <vtkNew.h>                       // for the render window and renderer members
#include <vtkRenderer.h>                  // for a vtkNew member

#include <QString>

class QVTKOpenGLStereoWidget;

namespace parallax
{
namespace gui
{
/**
 * The 3D view for quad-buffer stereo: a QVTKOpenGLStereoWidget (a QWindow in a container,
 * so it cannot live in a QScrollArea or QMdiArea; the main window's centre is fine) that asks
 * for a stereo OpenGL format of its own. The window is made stereo-capable (VTK's CrystalEyes
 * left and right back buffers) only if the display really offers a stereo visual; otherwise it
 * renders like the mono view and the stereo pass falls back to anaglyph.
 */
class QVTKStereoRenderView : public RenderView
{
public:
  explicit QVTKStereoRenderView(QWidget* parent);
  ~QVTKStereoRenderView() override;

  QWidget* widget() override;
  vtkRenderWindow* renderWindow() override;
  vtkRenderWindowInteractor* interactor() override;
  vtkRenderer* renderer() override;
  void render() override;
  QImage grabFrame() override;

  /** The display offered a stereo visual, so the window renders left and right buffers. */
  bool hasQuadBuffer() const { return this->QuadBuffer; }

  /**
   * Whether this display can give an OpenGL context with quad-buffer stereo: creates a
   * context with a stereo format and checks what it got (Qt drops stereo when no visual has
   * it). why says what is missing.
   */
  static bool displaySupportsQuadBuffer(QString* why = nullptr);

private:
  QVTKOpenGLStereoWidget* Widget;
  vtkNew<vtkGenericOpenGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  bool QuadBuffer = false;
};
} // namespace gui
} // namespace parallax

#endif
