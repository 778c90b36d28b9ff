// SPDX-License-Identifier: GPL-3.0-or-later
// Registers a tracker driver and then the same render pass name twice: the whole plugin is
// rejected, so neither the tracker driver nor the pass reaches a registry.
#include "pxPluginApi.h"
#include "pxRenderPassRegistry.h"
#include "pxTrackerDriverRegistry.h"

#include <vtkRenderPass.h>

void parallaxRegisterPlugin_bad_duplicate_pass(parallax::PluginRegistrar& registrar)
{
  parallax::TrackerDriverEntry tracker;
  tracker.Name = "duplicate_pass_tracker";
  tracker.Create = [] { return std::unique_ptr<parallax::TrackerDriver>(); };
  registrar.addTrackerDriver(tracker);
  parallax::RenderPassEntry pass;
  pass.Name = "duplicate_pass";
  pass.Create = [](const parallax::RenderPassContext& c)
  { return vtkSmartPointer<vtkRenderPass>(c.Delegate); };
  registrar.addRenderPass(pass);
  registrar.addRenderPass(pass);
}
