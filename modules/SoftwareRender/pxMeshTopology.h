// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMeshTopology_h
#define pxMeshTopology_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxScene.h"

#include <array>
#include <utility>
#include <vector>

class vtkPolyData;

namespace parallax
{
/**
 * The cell part of stage 1 as flat arrays: what the pipeline draws of a surface in one
 * representation, read once from VTK's cell arrays (MeshTopologyCache keeps it per surface).
 *
 * - Triangles: polygons triangulated (a fan when convex, VTK's ear cutting otherwise) and
 *   strips decomposed, in cell order; none for the wireframe and points styles.
 * - Lines: for surface_with_edges and wireframe (when lines are drawn) the polygons' and
 *   strips' edges, each once, sorted by (smaller id, larger id); then, when lines are drawn,
 *   the segments of the lines cells in cell order.
 * - Points: when lines are drawn, the vertices cells' points in cell order (the points style:
 *   every point of the surface instead).
 */
struct PARALLAXSOFTWARERENDER_EXPORT MeshTopology
{
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::pair<int, int>> Lines;
  std::vector<int> Points;

  /** Traverse the cells of `surface` (null or without points: empty). */
  static MeshTopology build(vtkPolyData* surface, Representation style, bool lines);

  bool operator==(const MeshTopology& o) const
  {
    return this->Triangles == o.Triangles && this->Lines == o.Lines && this->Points == o.Points;
  }
};
} // namespace parallax

#endif
