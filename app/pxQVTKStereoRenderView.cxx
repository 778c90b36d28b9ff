// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxQVTKStereoRenderView.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QVTKOpenGLStereoWidget.h>
#include <QVTKOpenGLWindow.h>
#include <vtkRenderWindowInteractor.h>

namespace parallax
{
namespace gui
{
QVTKStereoRenderView::QVTKStereoRenderView(QWidget* parent)
  : Widget(new QVTKOpenGLStereoWidget(parent))
{
  this->Widget->setObjectName("RenderView");
  this->Widget->setMinimumSize(160, 120);
  this->Widget->setFocusPolicy(Qt::StrongFocus);
  this->QuadBuffer = displaySupportsQuadBuffer();
  this->Widget->setFormat(QVTKOpenGLStereoWidget::defaultFormat(this->QuadBuffer));
  this->Window->SetStereoCapableWindow(this->QuadBuffer);
  this->Window->AddRenderer(this->Renderer);
  this->Renderer->SetUseFXAA(false);
  this->Widget->setRenderWindow(this->Window.Get());
}

QVTKStereoRenderView::~QVTKStereoRenderView() = default;

QWidget* QVTKStereoRenderView::widget()
{
  return this->Widget;
}

vtkRenderWindow* QVTKStereoRenderView::renderWindow()
{
  return this->Window;
}

vtkRenderWindowInteractor* QVTKStereoRenderView::interactor()
{
  return this->Window->GetInteractor();
}

vtkRenderer* QVTKStereoRenderView::renderer()
{
  return this->Renderer;
}

void QVTKStereoRenderView::render()
{
  if (this->Widget->isValid())
  {
    this->Window->Render();
  }
  else
  {
    this->Widget->update();
  }
}

QImage QVTKStereoRenderView::grabFrame()
{
  if (!this->Widget->isValid())
  {
    return {};
  }
  this->Window->Render();
  QImage image = this->Widget->grabFramebuffer();
  return image.isNull() ? image : image.convertToFormat(QImage::Format_RGB888);
}

bool QVTKStereoRenderView::displaySupportsQuadBuffer(QString* why)
{
  const QSurfaceFormat format = QVTKOpenGLStereoWidget::defaultFormat(true);
  QOffscreenSurface surface;
  surface.setFormat(format);
  surface.create();
  QOpenGLContext context;
  context.setFormat(format);
  if (!surface.isValid() || !context.create())
  {
    if (why)
    {
      *why = QStringLiteral("no OpenGL context could be created to test for stereo");
    }
    return false;
  }
  if (!context.format().stereo())
  {
    if (why)
    {
      *why = QStringLiteral("the display offers no stereo (quad-buffer) OpenGL visual");
    }
    return false;
  }
  return true;
}
} // namespace gui
} // namespace parallax
