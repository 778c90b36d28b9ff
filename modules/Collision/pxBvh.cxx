// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBvh.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace
{
struct Builder
{
  const std::vector<std::array<double, 3>>& Points;
  const std::vector<std::array<int, 3>>& Triangles;
  std::vector<BvhNode>& Nodes;
  std::vector<int>& Order;
  std::vector<std::array<double, 3>> Centroids;
  int LeafSize;
  int Levels = 0;

  Aabb triangleBox(int t) const
  {
    Aabb box;
    for (int v : this->Triangles[static_cast<std::size_t>(t)])
    {
      box.add(this->Points[static_cast<std::size_t>(v)]);
    }
    return box;
  }

  int build(int first, int count, int depth)
  {
    const int index = static_cast<int>(this->Nodes.size());
    this->Nodes.emplace_back();
    this->Levels = std::max(this->Levels, depth + 1);
    Aabb box;
    Aabb centroidBox;
    for (int i = first; i < first + count; ++i)
    {
      const int t = this->Order[static_cast<std::size_t>(i)];
      box.add(this->triangleBox(t));
      centroidBox.add(this->Centroids[static_cast<std::size_t>(t)]);
    }
    BvhNode node;
    node.Box = box;
    node.First = first;
    node.Count = count;
    node.Depth = depth;
    node.Sphere.Center = box.center();
    double r2 = 0.0;
    for (int i = first; i < first + count; ++i)
    {
      for (int v :
        this->Triangles[static_cast<std::size_t>(this->Order[static_cast<std::size_t>(i)])])
      {
        const auto& p = this->Points[static_cast<std::size_t>(v)];
        const double dx = p[0] - node.Sphere.Center[0];
        const double dy = p[1] - node.Sphere.Center[1];
        const double dz = p[2] - node.Sphere.Center[2];
        r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
      }
    }
    // Rounding of the distance: a relative 1e-12 keeps the sphere conservative.
    node.Sphere.Radius = std::sqrt(r2) * (1.0 + 1e-12) + 1e-300;
    if (count > this->LeafSize)
    {
      const auto extent = centroidBox.halfExtent();
      int axis = 0;
      if (extent[1] > extent[axis])
      {
        axis = 1;
      }
      if (extent[2] > extent[axis])
      {
        axis = 2;
      }
      const int half = count / 2;
      auto begin = this->Order.begin() + first;
      std::nth_element(begin,
        begin + half,
        begin + count,
        [this, axis](int a, int b)
        {
          return this->Centroids[static_cast<std::size_t>(a)][static_cast<std::size_t>(axis)] <
                 this->Centroids[static_cast<std::size_t>(b)][static_cast<std::size_t>(axis)];
        });
      const int left = this->build(first, half, depth + 1);
      const int right = this->build(first + half, count - half, depth + 1);
      node.Left = left;
      node.Right = right;
    }
    this->Nodes[static_cast<std::size_t>(index)] = node;
    return index;
  }
};
} // namespace

Bvh::Bvh(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 3>>& triangles,
  const std::vector<int>& include,
  int leafSize)
{
  if (include.empty())
  {
    return;
  }
  this->Order = include;
  Builder builder{ points, triangles, this->Nodes, this->Order, {}, std::max(1, leafSize) };
  builder.Centroids.resize(triangles.size());
  for (int t : include)
  {
    const auto& tri = triangles[static_cast<std::size_t>(t)];
    auto& c = builder.Centroids[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k)
    {
      c[static_cast<std::size_t>(k)] =
        (points[static_cast<std::size_t>(tri[0])][static_cast<std::size_t>(k)] +
          points[static_cast<std::size_t>(tri[1])][static_cast<std::size_t>(k)] +
          points[static_cast<std::size_t>(tri[2])][static_cast<std::size_t>(k)]) /
        3.0;
    }
  }
  this->Nodes.reserve(2 * include.size());
  builder.build(0, static_cast<int>(include.size()), 0);
  this->Levels = builder.Levels;
}
} // namespace parallax
