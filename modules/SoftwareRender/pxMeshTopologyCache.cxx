// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMeshTopologyCache.h"

#include <vtkPolyData.h>

#include <utility>

namespace parallax
{
MeshTopologyCache& MeshTopologyCache::instance()
{
  static MeshTopologyCache cache;
  return cache;
}

std::shared_ptr<const MeshTopology> MeshTopologyCache::find(vtkPolyData* surface,
  Representation style,
  bool lines)
{
  if (!surface)
  {
    return nullptr;
  }
  const vtkMTimeType now = surface->GetMTime();
  std::lock_guard<std::mutex> guard(this->Lock);
  const auto it = this->Entries.find(Key{ surface, static_cast<int>(style), lines });
  if (it == this->Entries.end() || it->second.Surface.GetPointer() != surface ||
      it->second.MTime != now)
  {
    return nullptr;
  }
  return it->second.Topology;
}

void MeshTopologyCache::insert(vtkPolyData* surface,
  Representation style,
  bool lines,
  std::shared_ptr<const MeshTopology> topology)
{
  if (!surface || !topology)
  {
    return;
  }
  const vtkMTimeType now = surface->GetMTime();
  std::lock_guard<std::mutex> guard(this->Lock);
  // Drop the entries of surfaces that no longer exist (their address may be reused).
  for (auto it = this->Entries.begin(); it != this->Entries.end();)
  {
    it = it->second.Surface ? std::next(it) : this->Entries.erase(it);
  }
  Entry& e = this->Entries[Key{ surface, static_cast<int>(style), lines }];
  e.Surface = surface;
  e.MTime = now;
  e.Topology = std::move(topology);
  ++this->Builds;
}

std::shared_ptr<const MeshTopology> MeshTopologyCache::get(vtkPolyData* surface,
  Representation style,
  bool lines)
{
  if (auto found = this->find(surface, style, lines))
  {
    return found;
  }
  auto built = std::make_shared<const MeshTopology>(MeshTopology::build(surface, style, lines));
  this->insert(surface, style, lines, built);
  return built;
}

std::size_t MeshTopologyCache::size() const
{
  std::lock_guard<std::mutex> guard(this->Lock);
  return this->Entries.size();
}

std::size_t MeshTopologyCache::builds() const
{
  std::lock_guard<std::mutex> guard(this->Lock);
  return this->Builds;
}

void MeshTopologyCache::clear()
{
  std::lock_guard<std::mutex> guard(this->Lock);
  this->Entries.clear();
}
} // namespace parallax
