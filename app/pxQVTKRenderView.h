// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxQVTKRenderView_h
#define pxQVTKRenderView_h

#include "pxRenderView.h"

#include <vtkGenericOpenGLRenderWindow.h> // for a vtkNew member
#include <vtkNew.h>                       // for the render window and renderer members
#include <vtkRenderer.h>                  // for a vtkNew member

class QVTKOpenGLNativeWidget;

namespace parallax
{
namespace gui
{
/**
 * The mono 3D view: a QVTKOpenGLNativeWidget showing a vtkGenericOpenGLRenderWindow (the only
 * window type that works inside it) with one renderer. Needs
 * QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()) before
 * QApplication is constructed.
 */
class QVTKRenderView : public RenderView
{
public:
  explicit QVTKRenderView(QWidget* parent);
  ~QVTKRenderView() override;

  QWidget* widget() override;
  vtkRenderWindow* renderWindow() override;
  vtkRenderWindowInteractor* interactor() override;
  vtkRenderer* renderer() override;
  void render() override;
  QImage grabFrame() override;

private:
  QVTKOpenGLNativeWidget* Widget;
  vtkNew<vtkGenericOpenGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
};
} // namespace gui
} // namespace parallax

#endif
