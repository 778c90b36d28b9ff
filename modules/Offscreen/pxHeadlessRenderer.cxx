// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxHeadlessRenderer.h"

#include "pxGpuShading.h"
#include "pxSceneShading.h"
#include "pxShadingSettings.h"

#include "pxAtomicFile.h"
#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxOffscreenWindow.h"
#include "pxRenderPassRegistry.h" // plugins/#9: --pass
#include "vtkPxStereoPass.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkProperty.h>
#include <vtkRenderPass.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

  /** The window at this size. A new size gets a new context: re-pointing a current OSMesa
   * context at a larger buffer crashed inside Mesa 22.3 here. */
  vtkGenericOpenGLRenderWindow* window(int w, int h)
  {
    if (this->Window && (this->Window->width() != w || this->Window->height() != h))
    {
      this->Window.reset();
    }
    if (!this->Window)
    {
      this->Window = std::make_unique<OffscreenWindow>(w, h);
    }
    return this->Window->window();
  }

  /** Make renderer the window's only renderer and fill it with the scene's actors. */
  void stage(vtkGenericOpenGLRenderWindow* window,
    vtkRenderer* renderer,
    SceneRenderer& sceneRenderer,
    const Scene& scene,
    bool strict)
  {
    window->GetRenderers()->RemoveAllItems();
    window->AddRenderer(renderer);
    sceneRenderer.build(scene);
    if (strict && !sceneRenderer.errors().empty())
    {
      throw Error("", sceneRenderer.errors().front());
    }
  }
};

namespace
{
RenderExtension& renderExtension()
{
  static RenderExtension extension;
  return extension;
}

/** The rendered RGB pixels, copied out of the window. */
vtkSmartPointer<vtkImageData> grabImage(vtkGenericOpenGLRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}
} // namespace

void setRenderExtension(RenderExtension extension)
{
  renderExtension() = std::move(extension);
}

bool hasRenderExtension()
{
  return static_cast<bool>(renderExtension());
}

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
  vtkGenericOpenGLRenderWindow* window = this->P->window(options.Width, options.Height);
  vtkNew<vtkRenderer> renderer;
  // Strict: the first failure is thrown (and reported once, by the caller); lenient: every
  // failure is reported as it happens and the rest renders.
  SceneRenderer sceneRenderer(renderer, this->P->Cache, options.Strict ? nullptr : this->P->Target);
  this->P->stage(window, renderer, sceneRenderer, scene, options.Strict);
  ShadingModel shading = ShadingModel::Phong;
  if (!options.Shading.empty() && !parseShadingModel(options.Shading, shading))
  {
    window->RemoveRenderer(renderer);
    throw Error("render", "unknown shading model '" + options.Shading + "'");
  }
  // The scene's shading section (ka, kd, ks, n, R.V or N.H, lights, clipping planes).
  const ShadingSettings shadingSection = ShadingSettings::fromScene(scene, "render");
  if (!shadingSection.empty())
  {
    applySceneShading(renderer, sceneRenderer, scene, shadingSection, shading);
  }
  if (options.FlatShading || options.BackfaceCulling || !options.Shading.empty())
  {
    vtkActorCollection* actors = renderer->GetActors();
    actors->InitTraversal();
    while (vtkActor* actor = actors->GetNextActor())
    {
      // With a shading section applySceneShading set the model with its highlight term.
      if (!options.Shading.empty() && shadingSection.empty())
      {
        applyShadingModel(actor, shading);
      }
      if (options.FlatShading)
      {
        actor->GetProperty()->SetInterpolationToFlat();
      }
      actor->GetProperty()->SetBackfaceCulling(options.BackfaceCulling);
    }
  }
  if (options.hasExploration())
  {
    if (!renderExtension())
    {
      window->RemoveRenderer(renderer);
      throw Error("render",
        "--color-by, --volume and --slice need the Parallax::Exploration module, which this "
        "build leaves out");
    }
    renderExtension()(renderer, sceneRenderer, scene, options, this->P->Target);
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

  // Plugins/#9 hook: a named render pass (built-in or from a plugin) draws the frame.
  vtkSmartPointer<vtkRenderPass> pass;
  if (!options.Pass.empty())
  {
    try
    {
      pass = RenderPassRegistry::instance().create(options.Pass, renderer);
    }
    catch (...)
    {
      window->RemoveRenderer(renderer);
      throw;
    }
    renderer->SetPass(pass);
  }

  const auto start = std::chrono::steady_clock::now();
  window->Render();
  this->FrameMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  vtkSmartPointer<vtkImageData> image = grabImage(window);
  if (pass)
  {
    pass->ReleaseGraphicsResources(window);
    renderer->SetPass(nullptr);
  }
  window->RemoveRenderer(renderer);
  return image;
}

std::vector<ScreenImage> HeadlessRenderer::renderViewerCentred(const Scene& scene,
  const ViewerOptions& options)
{
  std::vector<ScreenImage> result;
  vtkSmartPointer<vtkMatrix4x4> navigation;
  for (const Screen& screen : options.Display.Screens)
  {
    ScreenImage out;
    out.Screen = screen.Name;
    const int eyeW = options.EyeWidth > 0 ? options.EyeWidth : screen.PixelsX;
    const int eyeH = options.EyeHeight > 0 ? options.EyeHeight : screen.PixelsY;
    int w = 0, h = 0;
    stereoImageSize(options.Mode, eyeW, eyeH, w, h);
    vtkGenericOpenGLRenderWindow* window = this->P->window(w, h);
    vtkNew<vtkRenderer> renderer;
    SceneRenderer sceneRenderer(
      renderer, this->P->Cache, options.Strict ? nullptr : this->P->Target);
    this->P->stage(window, renderer, sceneRenderer, scene, options.Strict);
    sceneRenderer.applySettings(scene);
    if (!navigation)
    {
      navigation = vtkSmartPointer<vtkMatrix4x4>::New();
      if (options.FitToDisplay)
      {
        double bounds[6];
        sceneRenderer.visibleBounds(bounds);
        options.Display.fitToDisplay(bounds).toVtk(navigation);
      }
    }
    vtkNew<vtkPxStereoPass> pass;
    pass->SetScreen(screen);
    pass->SetHeadPose(options.Head);
    pass->SetIpd(options.Display.Ipd);
    pass->SetClippingDistances(options.Display.Near, options.Display.Far);
    pass->SetStereoMode(options.Mode);
    pass->SetNavigation(navigation);
    if (!options.Pass.empty())
    {
      // Plugins/#9 hook: the named pass draws each eye around the eye's scene steps.
      try
      {
        pass->SetEyePass(
          RenderPassRegistry::instance().create(options.Pass, renderer, pass->GetEyeScenePass()));
      }
      catch (...)
      {
        window->RemoveRenderer(renderer);
        throw;
      }
    }
    renderer->SetPass(pass);

    const auto start = std::chrono::steady_clock::now();
    window->Render();
    this->FrameMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!pass->GetLastRenderValid())
    {
      out.Skipped = "the eye is on or behind the screen plane";
    }
    else
    {
      out.Image = grabImage(window);
    }
    renderer->SetPass(nullptr);
    pass->ReleaseGraphicsResources(window);
    window->RemoveRenderer(renderer);
    result.push_back(out);
  }
  return result;
}

vtkSmartPointer<vtkImageData> HeadlessRenderer::tile(const std::vector<ScreenImage>& images)
{
  int tileW = 0, tileH = 0;
  for (const auto& i : images)
  {
    if (i.Image)
    {
      int d[3];
      i.Image->GetDimensions(d);
      tileW = std::max(tileW, d[0]);
      tileH = std::max(tileH, d[1]);
    }
  }
  if (tileW == 0)
  {
    throw Error("render", "no screen could be rendered from this head position");
  }
  const int n = static_cast<int>(images.size());
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + cols - 1) / cols;
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->SetDimensions(cols * tileW, rows * tileH, 1);
  out->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(out->GetScalarPointer());
  std::fill(dst, dst + static_cast<std::size_t>(cols) * tileW * rows * tileH * 3, 0);
  for (int k = 0; k < n; ++k)
  {
    if (!images[k].Image)
    {
      continue;
    }
    int d[3];
    images[k].Image->GetDimensions(d);
    const auto* src = static_cast<unsigned char*>(images[k].Image->GetScalarPointer());
    // Image rows run bottom-up; tile 0 is the top-left one.
    const int col = k % cols, row = rows - 1 - k / cols;
    for (int y = 0; y < d[1]; ++y)
    {
      std::copy(src + static_cast<std::size_t>(y) * d[0] * 3,
        src + static_cast<std::size_t>(y + 1) * d[0] * 3,
        dst + (static_cast<std::size_t>(row * tileH + y) * cols * tileW + col * tileW) * 3);
    }
  }
  return out;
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
