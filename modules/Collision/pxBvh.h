// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBvh_h
#define pxBvh_h

#include "ParallaxCollisionModule.h"
#include "pxAabb.h"

#include <array>
#include <vector>

namespace parallax
{
/** One node of a Bvh: an AABB and a bounding sphere of the same triangles. */
struct BvhNode
{
  Aabb Box;
  BoundingSphere Sphere;
  int Left = -1;  // children (both or none)
  int Right = -1; //
  int First = 0;  // leaf: triangles Order[First, First + Count)
  int Count = 0;
  int Depth = 0; // the refinement level: the root is level 0
  bool leaf() const { return this->Left < 0; }
};

/**
 * A binary bounding-volume hierarchy over the triangles of a mesh, in the mesh's own frame.
 * Its levels are the refinement steps of interruptible detection: level 0 bounds the whole
 * mesh, each level below splits a node's triangles in two at the median of their centroids
 * along the longest axis, down to leaves of at most leafSize triangles. Both bounding volumes
 * of a node enclose all its triangles (closed sets), so they are conservative.
 */
class PARALLAXCOLLISION_EXPORT Bvh
{
public:
  Bvh() = default;
  /** triangles lists the triangle indices to include (e.g. all non-degenerate ones). */
  Bvh(const std::vector<std::array<double, 3>>& points,
    const std::vector<std::array<int, 3>>& triangles,
    const std::vector<int>& include,
    int leafSize = 1);

  const std::vector<BvhNode>& nodes() const { return this->Nodes; }
  /** Triangle indices in leaf order. */
  const std::vector<int>& order() const { return this->Order; }
  /** Number of levels (1 for a single leaf, 0 when empty). */
  int levels() const { return this->Levels; }
  bool empty() const { return this->Nodes.empty(); }

private:
  std::vector<BvhNode> Nodes;
  std::vector<int> Order;
  int Levels = 0;
};
} // namespace parallax

#endif
