// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxExplorationDecorator.h"

#include "pxColorMapping.h"
#include "pxError.h"
#include "pxExplorationSection.h"
#include "pxGeometryCache.h"
#include "pxScene.h"
#include "pxSceneRenderer.h"
#include "pxTimeRange.h"

#include <vtkActor.h>
#include <vtkDataObject.h>
#include <vtkProp.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <algorithm>
#include <deque>
#include <mutex>
#include <sstream>
#include <utility>

namespace parallax
{
namespace
{
struct DataCache
{
  std::mutex Mutex;
  std::deque<std::pair<std::string, vtkSmartPointer<vtkDataObject>>> Entries; // newest first
};

DataCache& dataCache()
{
  static DataCache cache;
  return cache;
}

struct VolumeCache
{
  std::mutex Mutex;
  std::deque<std::pair<std::string, vtkSmartPointer<vtkVolume>>> Entries; // newest first
};

VolumeCache& volumeCache()
{
  static VolumeCache cache;
  return cache;
}
} // namespace

vtkSmartPointer<vtkDataObject> explorationData(const ObjectSpec& object, const Scene& scene)
{
  const std::string key = GeometryCache::key(object, scene);
  DataCache& cache = dataCache();
  {
    std::lock_guard<std::mutex> lock(cache.Mutex);
    for (const auto& [k, data] : cache.Entries)
    {
      if (k == key)
      {
        return data;
      }
    }
  }
  vtkSmartPointer<vtkDataObject> data = GeometryCache::data(object, scene);
  std::lock_guard<std::mutex> lock(cache.Mutex);
  cache.Entries.emplace_front(key, data);
  while (cache.Entries.size() > 4)
  {
    cache.Entries.pop_back();
  }
  return data;
}

namespace
{
std::vector<vtkSmartPointer<vtkProp>> decorate(vtkRenderer* renderer,
  const Scene& scene,
  const Node& node,
  vtkActor* actor)
{
  const ExplorationSection section = ExplorationSection::of(node);
  if (section.empty())
  {
    return {};
  }
  ExplorationView view = section.view();
  if (section.RangeOverTime)
  {
    if (node.Object.Type != ObjectSpec::Kind::File)
    {
      throw Error("exploration",
        "\"range\": \"over_time\" needs an object read from a file (a time-varying one "
        "such as a .pvd collection)");
    }
    ColorBy spec = ColorBy::parse(section.ColorBy);
    spec.LogScale = section.LogScale;
    const TimeRange overTime = TimeRange::ofFile(scene.resolvePath(node.Object.File), spec);
    if (overTime.Range[0] < overTime.Range[1]) // else constant: the data's range is the same
    {
      view.Range = overTime.Range;
    }
  }
  vtkSmartPointer<vtkDataObject> data;
  if (view.needsData())
  {
    data = explorationData(node.Object, scene);
  }
  ExplorationView::Outcome outcome = view.apply(renderer, actor, data, true);
  if (outcome.Volume && !outcome.Props.empty())
  {
    // The same volume as last time (same renderer, node, data and transfer function) is
    // handed back, so an edit of the slices or colours does not upload it again (the scene
    // renderer keeps a decoration that is returned again).
    ExplorationSection volumePart;
    volumePart.Volume = true;
    volumePart.VolumePreset = section.VolumePreset;
    volumePart.Transfer = section.Transfer;
    volumePart.ColorBy = section.ColorBy;
    std::ostringstream key;
    key << renderer << "/" << node.Id << "/" << data.Get() << "/" << volumePart.toJson();
    auto* fresh = vtkVolume::SafeDownCast(outcome.Props.front());
    VolumeCache& cache = volumeCache();
    std::lock_guard<std::mutex> lock(cache.Mutex);
    auto it = std::find_if(cache.Entries.begin(),
      cache.Entries.end(),
      [&key](const auto& entry) { return entry.first == key.str(); });
    // Only a volume still in this renderer (the node's previous decoration) is reused; a new
    // renderer at the same address gets the fresh one.
    if (fresh && it != cache.Entries.end() && renderer->HasViewProp(it->second))
    {
      renderer->RemoveVolume(fresh);
      it->second->SetUserMatrix(fresh->GetUserMatrix());
      renderer->AddVolume(it->second);
      outcome.Props.front() = it->second;
    }
    else if (fresh)
    {
      if (it != cache.Entries.end())
      {
        cache.Entries.erase(it);
      }
      cache.Entries.emplace_front(key.str(), fresh);
      while (cache.Entries.size() > 8)
      {
        cache.Entries.pop_back();
      }
    }
  }
  for (const auto& prop : outcome.Props)
  {
    prop->SetVisibility(actor->GetVisibility());
  }
  if (!outcome.Skipped.empty())
  {
    for (const auto& prop : outcome.Props)
    {
      renderer->RemoveViewProp(prop);
    }
    throw Error("exploration", outcome.Skipped);
  }
  return outcome.Props;
}
} // namespace

void installExplorationDecorator()
{
  SceneRenderer::setNodeDecorator(decorate);
}

void clearExplorationDataCache()
{
  {
    DataCache& cache = dataCache();
    std::lock_guard<std::mutex> lock(cache.Mutex);
    cache.Entries.clear();
  }
  VolumeCache& volumes = volumeCache();
  std::lock_guard<std::mutex> lock(volumes.Mutex);
  volumes.Entries.clear();
}
} // namespace parallax
