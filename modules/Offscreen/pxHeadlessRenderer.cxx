// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxHeadlessRenderer.h"

#include "pxAtomicFile.h"
#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxOffscreenWindow.h"

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkWindowToImageFilter.h>

#include <chrono>
#include <memory>

namespace parallax
{
struct HeadlessRenderer::Impl
{
  explicit Impl(Reporter* reporter)
    : Target(reporter)
  {
  }
  Reporter* Target;
  GeometryCache Cache;
  std::unique_ptr<OffscreenWindow> Window;
};

HeadlessRenderer::HeadlessRenderer(Reporter* reporter)
  : P(new Impl(reporter))
{
}

HeadlessRenderer::~HeadlessRenderer()
{
  delete this->P;
}

vtkSmartPointer<vtkImageData> HeadlessRenderer::render(const Scene& scene,
  const RenderOptions& options)
{
  // A new size gets a new context: re-pointing a current OSMesa context at a larger buffer
  // crashed inside Mesa 22.3 here.
  if (this->P->Window &&
      (this->P->Window->width() != options.Width || this->P->Window->height() != options.Height))
  {
    this->P->Window.reset();
  }
  if (!this->P->Window)
  {
    this->P->Window = std::make_unique<OffscreenWindow>(options.Width, options.Height);
  }
  vtkGenericOpenGLRenderWindow* window = this->P->Window->window();
  window->GetRenderers()->RemoveAllItems();

  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  SceneRenderer sceneRenderer(renderer, this->P->Cache, this->P->Target);
  sceneRenderer.build(scene);
  if (options.Strict && !sceneRenderer.errors().empty())
  {
    throw Error("", sceneRenderer.errors().front());
  }
  // The same lights as the GUI's view: VTK's default headlight.
  if (options.Preset)
  {
    sceneRenderer.applySettings(scene);
    sceneRenderer.resetCamera(*options.Preset);
  }
  else
  {
    sceneRenderer.applySettings(scene);
  }
  vtkCamera* cam = renderer->GetActiveCamera();
  if (options.Position)
  {
    cam->SetPosition(options.Position->data());
  }
  if (options.FocalPoint)
  {
    cam->SetFocalPoint(options.FocalPoint->data());
  }
  if (options.ViewUp)
  {
    cam->SetViewUp(options.ViewUp->data());
  }
  if (options.ViewAngle)
  {
    cam->SetViewAngle(*options.ViewAngle);
  }
  if (options.Zoom != 1.0)
  {
    cam->Zoom(options.Zoom);
  }
  cam->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();

  const auto start = std::chrono::steady_clock::now();
  window->Render();
  this->FrameMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  window->RemoveRenderer(renderer);
  return image;
}

void HeadlessRenderer::writePng(vtkImageData* image, const std::string& path)
{
  writeFileAtomically(path,
    [&](const std::string& temp)
    {
      vtkNew<vtkPNGWriter> writer;
      writer->SetFileName(temp.c_str());
      writer->SetInputData(image);
      writer->Write();
      if (writer->GetErrorCode() != 0)
      {
        throw Error(path, "the PNG could not be written (disk full or no permission?)");
      }
    });
}
} // namespace parallax
