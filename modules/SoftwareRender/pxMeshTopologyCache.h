// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeshTopologyCache_h
#define pxMeshTopologyCache_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxMeshTopology.h"

#include <vtkType.h>
#include <vtkWeakPointer.h>

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>

namespace parallax
{
/**
 * MeshTopology per surface, so that repeated frames of the same scene skip the serial cell
 * traversal of stage 1. An entry is keyed on the surface (held weakly: a deleted surface's
 * entry is dropped), the representation and whether lines are drawn, and it is valid while
 * the surface's MTime (vtkPolyData::GetMTime: its points, cells and attributes) is the one
 * it was built at. Thread-safe; the topology is shared read-only.
 */
class PARALLAXSOFTWARERENDER_EXPORT MeshTopologyCache
{
public:
  /** The process-wide cache SoftwareRenderer uses. */
  static MeshTopologyCache& instance();

  /** The cached topology, or null when there is none or it is out of date. */
  std::shared_ptr<const MeshTopology> find(vtkPolyData* surface, Representation style, bool lines);
  /** Store a topology built from `surface` at its current MTime. */
  void insert(vtkPolyData* surface,
    Representation style,
    bool lines,
    std::shared_ptr<const MeshTopology> topology);
  /** find(), or build and insert. */
  std::shared_ptr<const MeshTopology> get(vtkPolyData* surface, Representation style, bool lines);

  /** Entries held (those of deleted surfaces are dropped at the next insert). */
  std::size_t size() const;
  /** Topologies inserted since the start (each one cell traversal). */
  std::size_t builds() const;
  void clear();

private:
  using Key = std::tuple<const vtkPolyData*, int, bool>;
  struct Entry
  {
    vtkWeakPointer<vtkPolyData> Surface;
    vtkMTimeType MTime = 0;
    std::shared_ptr<const MeshTopology> Topology;
  };
  mutable std::mutex Lock;
  std::map<Key, Entry> Entries;
  std::size_t Builds = 0;
};
} // namespace parallax

#endif
