// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxRenderPassRegistry.h"

#include "pxError.h"

#include <vtkDepthOfFieldPass.h>
#include <vtkEDLShading.h>
#include <vtkGaussianBlurPass.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOpenGLFXAAPass.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkSSAAPass.h>
#include <vtkSSAOPass.h>
#include <vtkSobelGradientMagnitudePass.h>
#include <vtkToneMappingPass.h>

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace
{
/** Diagonal of the visible props' bounds (1 for an empty renderer). */
double sceneSize(vtkRenderer* renderer)
{
  if (!renderer)
  {
    return 1.0;
  }
  double b[6];
  renderer->ComputeVisiblePropBounds(b);
  if (!vtkMath::AreBoundsInitialized(b))
  {
    return 1.0;
  }
  const double d = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  return d > 0 ? d : 1.0;
}

template<class T>
vtkSmartPointer<vtkRenderPass> around(const RenderPassContext& c)
{
  auto pass = vtkSmartPointer<T>::New();
  pass->SetDelegatePass(c.Delegate);
  return pass;
}
} // namespace

RenderPassRegistry& RenderPassRegistry::instance()
{
  static RenderPassRegistry registry = []
  {
    RenderPassRegistry r;
    registerBuiltins(r);
    return r;
  }();
  return registry;
}

void RenderPassRegistry::registerBuiltins(RenderPassRegistry& r)
{
  r.add({ "default",
    "Default (the scene's steps)",
    "Lights, opaque, translucent and volumetric geometry and overlays, nothing else "
    "(vtkRenderStepsPass); the same image as no pass",
    [](const RenderPassContext& c) { return vtkSmartPointer<vtkRenderPass>(c.Delegate); } });
  r.add({ "sobel",
    "Edges (Sobel gradient magnitude)",
    "Post-processing: the gradient magnitude of each colour channel of the rendered image, a "
    "3x3 Sobel kernel (vtkSobelGradientMagnitudePass)",
    around<vtkSobelGradientMagnitudePass> });
  r.add({ "blur",
    "Gaussian blur",
    "Post-processing: a 5x5 Gaussian blur of the rendered image (vtkGaussianBlurPass)",
    around<vtkGaussianBlurPass> });
  r.add({ "ssao",
    "Ambient occlusion (SSAO)",
    "Screen-space ambient occlusion, hemisphere radius 5 % of the scene's diagonal, 64 "
    "samples, blurred (vtkSSAOPass)",
    [](const RenderPassContext& c)
    {
      const double size = sceneSize(c.Renderer);
      auto pass = vtkSmartPointer<vtkSSAOPass>::New();
      pass->SetDelegatePass(c.Delegate);
      pass->SetRadius(0.05 * size);
      pass->SetBias(0.001 * size);
      pass->SetKernelSize(64);
      pass->BlurOn();
      return vtkSmartPointer<vtkRenderPass>(pass);
    } });
  r.add({ "edl",
    "Eye-dome lighting",
    "Depth-based shading that outlines shapes, made for point clouds (vtkEDLShading)",
    around<vtkEDLShading> });
  r.add({ "fxaa",
    "Anti-aliasing (FXAA)",
    "Post-processing: fast approximate anti-aliasing of the rendered image (vtkOpenGLFXAAPass)",
    around<vtkOpenGLFXAAPass> });
  r.add({ "tone-mapping",
    "Tone mapping (Reinhard)",
    "Post-processing: Reinhard tone mapping c / (1 + c) in linear colour (vtkToneMappingPass)",
    [](const RenderPassContext& c)
    {
      auto pass = vtkSmartPointer<vtkToneMappingPass>::New();
      pass->SetDelegatePass(c.Delegate);
      pass->SetToneMappingType(vtkToneMappingPass::Reinhard);
      return vtkSmartPointer<vtkRenderPass>(pass);
    } });
  r.add({ "depth-of-field",
    "Depth of field",
    "Post-processing: blur growing with the distance from the focal point "
    "(vtkDepthOfFieldPass, automatic focal distance)",
    [](const RenderPassContext& c)
    {
      auto pass = vtkSmartPointer<vtkDepthOfFieldPass>::New();
      pass->SetDelegatePass(c.Delegate);
      pass->AutomaticFocalDistanceOn();
      return vtkSmartPointer<vtkRenderPass>(pass);
    } });
  r.add({ "ssaa",
    "Super-sampling anti-aliasing",
    "Renders at a higher resolution and filters it down (vtkSSAAPass)",
    around<vtkSSAAPass> });
}

void RenderPassRegistry::add(RenderPassEntry entry)
{
  auto same = std::find_if(this->Entries.begin(),
    this->Entries.end(),
    [&](const RenderPassEntry& e) { return e.Name == entry.Name; });
  if (same != this->Entries.end())
  {
    *same = std::move(entry);
  }
  else
  {
    this->Entries.push_back(std::move(entry));
  }
}

const RenderPassEntry* RenderPassRegistry::find(const std::string& name) const
{
  for (const auto& e : this->Entries)
  {
    if (e.Name == name)
    {
      return &e;
    }
  }
  return nullptr;
}

std::string RenderPassRegistry::names() const
{
  std::string out;
  for (const auto& e : this->Entries)
  {
    out += (out.empty() ? "" : ", ") + e.Name;
  }
  return out;
}

vtkSmartPointer<vtkRenderPass> RenderPassRegistry::create(const std::string& name,
  vtkRenderer* renderer,
  vtkRenderPass* delegate) const
{
  const RenderPassEntry* entry = this->find(name);
  if (!entry)
  {
    throw Error("render pass", "unknown render pass '" + name + "' (known: " + this->names() + ")");
  }
  if (!entry->Create)
  {
    throw Error("render pass '" + name + "'", "has no factory");
  }
  vtkNew<vtkRenderStepsPass> steps;
  RenderPassContext context;
  context.Delegate = delegate ? delegate : steps.Get();
  context.Renderer = renderer;
  vtkSmartPointer<vtkRenderPass> pass;
  try
  {
    pass = entry->Create(context);
  }
  catch (const Error&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    throw Error("render pass '" + name + "' (" + entry->Provider + ")", e.what());
  }
  if (!pass)
  {
    throw Error("render pass '" + name + "' (" + entry->Provider + ")", "the factory made no pass");
  }
  return pass;
}
} // namespace parallax
