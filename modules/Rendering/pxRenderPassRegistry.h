// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxRenderPassRegistry_h
#define pxRenderPassRegistry_h

#include "ParallaxRenderingModule.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

class vtkRenderPass;
class vtkRenderer;

namespace parallax
{
/** What a render pass factory gets. */
struct PARALLAXRENDERING_EXPORT RenderPassContext
{
  /**
   * The scene's own steps (a vtkRenderStepsPass: camera, lights, opaque, translucent, volumes,
   * overlay). A post-processing pass renders it into a texture and draws the processed image;
   * a pass that replaces the scene's steps may ignore it.
   */
  vtkRenderPass* Delegate = nullptr;
  /** The renderer the pass is for (its props are staged; a pass may size itself by them). */
  vtkRenderer* Renderer = nullptr;
};

/** A named render pass (a post-processing effect or another way of drawing the scene). */
struct PARALLAXRENDERING_EXPORT RenderPassEntry
{
  /** Unique name: `parallax render --pass NAME`, View > Render pass, scene tools. */
  std::string Name;
  /** One line for menus and listings. */
  std::string Label;
  std::string Help;
  /** Build the pass around context.Delegate; return null or throw parallax::Error to fail. */
  std::function<vtkSmartPointer<vtkRenderPass>(const RenderPassContext& context)> Create;
  /** "built-in" or the name of the plugin that registered it. */
  std::string Provider = "built-in";
};

/**
 * The one registry of render passes behind `parallax render --pass`, the desktop app's
 * View > Render pass menu and plugins (PluginRegistrar::addRenderPass). Built-in passes wrap
 * VTK 9.1's post-processing passes: default (the scene's steps only), sobel, blur, ssao, edl,
 * fxaa, tone-mapping, depth-of-field, ssaa. A pass registered later under the same name
 * replaces the earlier one.
 */
class PARALLAXRENDERING_EXPORT RenderPassRegistry
{
public:
  RenderPassRegistry() = default;
  /** The process-wide registry, with the built-ins. */
  static RenderPassRegistry& instance();
  static void registerBuiltins(RenderPassRegistry& registry);

  void add(RenderPassEntry entry);
  const RenderPassEntry* find(const std::string& name) const;
  const std::vector<RenderPassEntry>& entries() const { return this->Entries; }
  /** "a, b, c" for messages. */
  std::string names() const;

  /**
   * The named pass around delegate (nullptr: a new vtkRenderStepsPass), for renderer. For
   * viewer-centred stereo, delegate is vtkPxStereoPass::GetEyeScenePass() and the result goes
   * to vtkPxStereoPass::SetEyePass. Throws parallax::Error naming the pass: unknown (with the
   * known names), or its factory failed.
   */
  vtkSmartPointer<vtkRenderPass> create(const std::string& name,
    vtkRenderer* renderer,
    vtkRenderPass* delegate = nullptr) const;

private:
  std::vector<RenderPassEntry> Entries;
};
} // namespace parallax

#endif
