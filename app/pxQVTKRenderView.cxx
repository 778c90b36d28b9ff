// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxQVTKRenderView.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cstring>

namespace parallax
{
namespace gui
{
QVTKRenderView::QVTKRenderView(QWidget* parent)
  : Widget(new QVTKOpenGLNativeWidget(parent))
{
  this->Widget->setObjectName("RenderView");
  this->Widget->setMinimumSize(160, 120);
  this->Widget->setFocusPolicy(Qt::StrongFocus);
  this->Window->AddRenderer(this->Renderer);
  this->Renderer->SetUseFXAA(false);
  this->Widget->setRenderWindow(this->Window.Get());
}

QVTKRenderView::~QVTKRenderView() = default;

QWidget* QVTKRenderView::widget()
{
  return this->Widget;
}

vtkRenderWindow* QVTKRenderView::renderWindow()
{
  return this->Window;
}

vtkRenderWindowInteractor* QVTKRenderView::interactor()
{
  return this->Window->GetInteractor();
}

vtkRenderer* QVTKRenderView::renderer()
{
  return this->Renderer;
}

void QVTKRenderView::render()
{
  if (this->Widget->isValid())
  {
    this->Window->Render();
  }
  else
  {
    this->Widget->update(); // renders in paintGL once the widget is shown
  }
}

QImage QVTKRenderView::grabFrame()
{
  if (!this->Widget->isValid())
  {
    return {};
  }
  // Render the current state first: paintGL (which grabFramebuffer calls) only copies VTK's
  // last frame unless VTK itself asked for a new one.
  this->Window->Render();
  QImage image = this->Widget->grabFramebuffer();
  if (!image.isNull())
  {
    return image.convertToFormat(QImage::Format_RGB888);
  }
  // Fallback: read VTK's own buffer.
  this->Window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->Window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* pixels = grab->GetOutput();
  int dims[3];
  pixels->GetDimensions(dims);
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(pixels->GetPointData()->GetScalars());
  if (!scalars || dims[0] <= 0 || dims[1] <= 0 || scalars->GetNumberOfComponents() != 3)
  {
    return {};
  }
  QImage out(dims[0], dims[1], QImage::Format_RGB888);
  for (int y = 0; y < dims[1]; ++y)
  {
    // VTK's rows go bottom-up.
    const unsigned char* row =
      scalars->GetPointer(static_cast<vtkIdType>(dims[1] - 1 - y) * dims[0] * 3);
    std::memcpy(out.scanLine(y), row, static_cast<std::size_t>(dims[0]) * 3);
  }
  return out;
}
} // namespace gui
} // namespace parallax
