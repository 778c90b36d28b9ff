// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxOffscreenWindow.h"

#include "pxError.h"

#include <GL/osmesa.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace parallax
{
struct OffscreenWindow::Impl
{
  OSMesaContext Context = nullptr;
  std::vector<unsigned char> Buffer;
  int Width = 0;
  int Height = 0;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> Window;
  vtkNew<vtkCallbackCommand> Callback;

  void makeCurrent()
  {
    if (!OSMesaMakeCurrent(
          this->Context, this->Buffer.data(), GL_UNSIGNED_BYTE, this->Width, this->Height))
    {
      throw Error("OSMesa", "cannot make the offscreen OpenGL context current");
    }
  }

  static void onEvent(vtkObject*, unsigned long eventId, void* clientData, void* callData)
  {
    auto* self = static_cast<Impl*>(clientData);
    switch (eventId)
    {
      case vtkCommand::WindowMakeCurrentEvent:
        self->makeCurrent();
        break;
      case vtkCommand::WindowIsCurrentEvent:
        *static_cast<bool*>(callData) = OSMesaGetCurrentContext() == self->Context;
        break;
      case vtkCommand::WindowSupportsOpenGLEvent:
        *static_cast<int*>(callData) = 1;
        break;
      case vtkCommand::WindowIsDirectEvent:
        *static_cast<int*>(callData) = 1;
        break;
      case vtkCommand::WindowFrameEvent:
        glFinish();
        break;
      default:
        break;
    }
  }
};

OffscreenWindow::OffscreenWindow(int width, int height)
  : P(std::make_unique<Impl>())
{
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
  {
    throw Error("render", "image size must be between 1x1 and 16384x16384");
  }
  const int attributes[] = { OSMESA_FORMAT,
    OSMESA_RGBA,
    OSMESA_DEPTH_BITS,
    24,
    OSMESA_STENCIL_BITS,
    8,
    OSMESA_PROFILE,
    OSMESA_CORE_PROFILE,
    OSMESA_CONTEXT_MAJOR_VERSION,
    3,
    OSMESA_CONTEXT_MINOR_VERSION,
    2,
    0 };
  this->P->Context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!this->P->Context)
  {
    throw Error("OSMesa", "cannot create an OpenGL 3.2 core context (is libosmesa6 installed?)");
  }
  this->P->Width = width;
  this->P->Height = height;
  this->P->Buffer.resize(static_cast<std::size_t>(width) * height * 4);
  this->P->makeCurrent();

  auto& w = this->P->Window;
  w = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  this->P->Callback->SetClientData(this->P.get());
  this->P->Callback->SetCallback(&Impl::onEvent);
  for (unsigned long e : { vtkCommand::WindowMakeCurrentEvent,
         vtkCommand::WindowIsCurrentEvent,
         vtkCommand::WindowSupportsOpenGLEvent,
         vtkCommand::WindowIsDirectEvent,
         vtkCommand::WindowFrameEvent })
  {
    w->AddObserver(e, this->P->Callback);
  }
  w->SetOwnContext(false);
  // OSMesa is single-buffered: every VTK buffer is the front buffer.
  w->SetFrontLeftBuffer(GL_FRONT_LEFT);
  w->SetFrontRightBuffer(GL_FRONT_LEFT);
  w->SetBackLeftBuffer(GL_FRONT_LEFT);
  w->SetBackRightBuffer(GL_FRONT_LEFT);
  w->SetSwapBuffers(false);
  w->SetMultiSamples(0);
  w->SetSize(width, height);
  w->SetReadyForRendering(true);
}

OffscreenWindow::~OffscreenWindow()
{
  if (this->P->Window)
  {
    this->P->makeCurrent();
    this->P->Window->Finalize();
    this->P->Window = nullptr;
  }
  if (this->P->Context)
  {
    // Release the context before destroying it: destroying the current context left Mesa
    // 22.3 with a dangling current context that crashed the next context's MakeCurrent.
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(this->P->Context);
  }
}

vtkGenericOpenGLRenderWindow* OffscreenWindow::window() const
{
  return this->P->Window;
}

int OffscreenWindow::width() const
{
  return this->P->Width;
}

int OffscreenWindow::height() const
{
  return this->P->Height;
}
} // namespace parallax
