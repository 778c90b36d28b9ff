// SPDX-License-Identifier: GPL-3.0-or-later
// Parallax::Exploration in the CLI: its readers in the registry (info, render, scene files)
// the render extension behind `render --color-by/--colormap/--volume/--slice` and the scene
// decorator that shows the nodes' "exploration" sections of a scene file.
#include "pxCliCommand.h"
#include "pxColorMapping.h"
#include "pxError.h"
#include "pxExplorationCli.h"
#include "pxExplorationDecorator.h"
#include "pxExplorationFilters.h"
#include "pxExplorationReaders.h"
#include "pxExplorationView.h"
#include "pxHeadlessRenderer.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "pxScene.h"
#include "pxSceneRenderer.h"
#include "pxTimeRange.h"

#include <vtkActor.h>
#include <vtkDataObject.h>
#include <vtkRenderer.h>

#include <string>
#include <vector>

namespace parallax
{
bool& renderRangeOverTime()
{
  static bool overTime = false;
  return overTime;
}
} // namespace parallax

namespace
{
void renderExploration(vtkRenderer* renderer,
  const parallax::SceneRenderer& staged,
  const parallax::Scene& scene,
  const parallax::RenderOptions& options,
  parallax::Reporter* reporter)
{
  parallax::ExplorationView view;
  view.ColorBy = options.ColorBy;
  view.ColorMap = options.ColorMap;
  view.Range = options.ColorRange;
  view.LogScale = options.LogScale;
  view.ScalarBar = options.ScalarBar;
  view.Volume = options.Volume;
  view.VolumePreset = options.VolumePreset;
  view.Slices = options.Slices;
  bool colored = false, volume = false, sliced = false, bar = false;
  std::string why;
  std::vector<std::string> skipped;
  const bool overTime = parallax::renderRangeOverTime();
  if (overTime && options.ColorBy.empty())
  {
    throw parallax::Error("--range-over-time", "needs --color-by (the array whose range is taken)");
  }
  if (overTime && options.ColorRange)
  {
    throw parallax::Error("--range-over-time", "give either --range or --range-over-time");
  }
  for (parallax::NodeId id : scene.depthFirst())
  {
    const parallax::Node& node = scene.at(id);
    vtkActor* actor = staged.actor(id);
    if (!actor)
    {
      continue;
    }
    vtkSmartPointer<vtkDataObject> data;
    if (view.needsData() && node.Object.Type == parallax::ObjectSpec::Kind::File)
    {
      data = parallax::ReaderRegistry::instance().read(scene.resolvePath(node.Object.File));
    }
    view.Range = options.ColorRange;
    if (overTime && node.Object.Type == parallax::ObjectSpec::Kind::File)
    {
      parallax::ColorBy spec = parallax::ColorBy::parse(options.ColorBy);
      spec.LogScale = options.LogScale;
      try
      {
        const auto overTimeRange =
          parallax::TimeRange::ofFile(scene.resolvePath(node.Object.File), spec);
        if (overTimeRange.Range[0] < overTimeRange.Range[1])
        {
          view.Range = overTimeRange.Range;
        }
      }
      catch (const parallax::Error& e)
      {
        why = node.Name + ": " + e.what();
        skipped.push_back(why);
        continue;
      }
    }
    const auto outcome = view.apply(renderer, actor, data, !bar);
    colored = colored || outcome.Colored;
    volume = volume || outcome.Volume;
    sliced = sliced || outcome.Slices > 0;
    bar = bar || (outcome.Colored || outcome.Slices > 0);
    if (!outcome.Skipped.empty())
    {
      why = node.Name + ": " + outcome.Skipped;
      skipped.push_back(why);
    }
  }
  if (!options.ColorBy.empty() && !colored)
  {
    throw parallax::Error("--color-by", "no object could be coloured (" + why + ")");
  }
  if (options.Volume && !volume)
  {
    throw parallax::Error("--volume", "no object is image data (" + why + ")");
  }
  if (!options.Slices.empty() && !sliced)
  {
    throw parallax::Error("--slice", "no object is image data (" + why + ")");
  }
  for (const std::string& text : skipped)
  {
    if (reporter)
    {
      reporter->warning(text);
    }
  }
}

const bool registered = parallax::registerCliStartup(
  []
  {
    parallax::registerExplorationReaders(parallax::ReaderRegistry::instance());
    parallax::registerExplorationFilters(); // clip_box
    parallax::setRenderExtension(renderExploration);
    // Scene files' per-node "exploration" sections (colouring saved by the app).
    parallax::installExplorationDecorator();
  });
} // namespace
