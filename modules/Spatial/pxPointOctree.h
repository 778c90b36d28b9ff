// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPointOctree_h
#define pxPointOctree_h

#include "ParallaxSpatialModule.h"

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace parallax
{
namespace detail
{
/** An allocator that leaves trivial elements uninitialised (no zero fill of large buffers). */
template<typename T>
struct DefaultInitAllocator : std::allocator<T>
{
  template<typename U>
  struct rebind
  {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template<typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept
  {
  }
  template<typename U>
  void construct(U* p) noexcept
  {
    ::new (static_cast<void*>(p)) U;
  }
  template<typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template<typename T>
using Buffer = std::vector<T, DefaultInitAllocator<T>>;
} // namespace detail

/**
 * An octree over a point cloud, used as a spatial index (radius and k-nearest searches) and
 * for level-of-detail display. Build: one counting sort of the points by their Morton cell on
 * a coarse level L (about leafSize / 2 points per cell), whose prefix sums give the node
 * ranges of the levels 0..L without partitioning; nodes split along the octal digits of the
 * Morton code on a 2^21 grid over the cloud's bounding cube until a node holds at most
 * LeafSize points (or the grid's resolution is reached), cells of level L that still hold
 * more being sorted locally on their full codes. The points are kept in (coarse) Morton order,
 * so every node is one contiguous range; each node carries the tight bounding
 * box of its points, so searches are exact: radiusSearch returns exactly the points with
 * squared distance <= r^2 (computed as (x-qx)^2 + (y-qy)^2 + (z-qz)^2 in double), as a brute
 * force loop does.
 */
class PARALLAXSPATIAL_EXPORT PointOctree
{
public:
  struct Node
  {
    std::array<double, 3> Min;
    std::array<double, 3> Max;
    std::uint32_t Begin = 0; ///< range in Morton order
    std::uint32_t End = 0;
    std::int32_t FirstChild = -1; ///< children are contiguous; -1 for a leaf
    std::uint8_t ChildCount = 0;
    std::uint8_t Level = 0;
  };

  /** xyz: 3 n coordinates. Throws parallax::Error for non-finite points or n >= 2^32. */
  void build(const double* xyz, std::size_t n, int leafSize = 32);
  void build(const float* xyz, std::size_t n, int leafSize = 32);

  std::size_t size() const { return this->Order.size(); }
  const std::vector<Node>& nodes() const { return this->Nodes; }
  int depth() const { return this->Depth; }
  /** Point i in Morton order and its index in the input. */
  std::array<double, 3> sortedPoint(std::size_t i) const;
  std::uint32_t originalIndex(std::size_t i) const { return this->Order[i]; }

  /** Input indices of all points within radius of q (unordered); out is cleared first. */
  void radiusSearch(const double q[3], double radius, std::vector<std::uint32_t>& out) const;
  /**
   * The k nearest points, nearest first (fewer if the cloud is smaller), with their squared
   * distances.
   */
  void nearest(const double q[3],
    std::size_t k,
    std::vector<std::uint32_t>& indices,
    std::vector<double>& squaredDistances) const;

  /** A view for level-of-detail selection. */
  struct View
  {
    std::array<double, 3> Eye{ { 0, 0, 0 } };
    /** Screen pixels per radian: viewport height / vertical view angle (radians). */
    double PixelsPerRadian = 1000;
    /** A node whose projected diagonal is at most this many pixels is drawn as one point. */
    double PixelThreshold = 2;
    /** Optional culling planes a x + b y + c z + d >= 0 inside (vtkCamera::GetFrustumPlanes). */
    std::vector<std::array<double, 4>> Planes;
    /**
     * At most this many points (0: no limit). With a budget the nodes are refined largest
     * projected size first (a priority queue), so when the budget stops the refinement the
     * screen is covered evenly at the finest level the budget allows.
     */
    std::size_t PointBudget = 0;
  };

  /** The result: the nodes chosen and the input indices of the points to draw. */
  struct Selection
  {
    std::vector<std::int32_t> Nodes;
    std::vector<std::uint32_t> Emitted; ///< per chosen node: how many of its points are drawn
    std::vector<std::uint32_t> Points;
  };

  /**
   * Choose the depth per node by projected screen size s (the bounding-box diagonal seen from
   * the eye at the distance of the box's nearest point): descend while s >= PixelThreshold; a
   * node with s < PixelThreshold contributes one point (its middle one in Morton order), a
   * leaf still larger min(count, ceil((s / PixelThreshold)^2)) points evenly spread over its
   * range (all of them for threshold 0). Nodes entirely outside a plane are skipped. With
   * View::PointBudget the nodes are refined in decreasing projected size while the points
   * fit the budget: then no chosen node of size >= PixelThreshold is smaller than a refined
   * one, and Points.size() <= PointBudget.
   */
  Selection selectLevelOfDetail(const View& view) const;

  /** The projected size in pixels of a node for view (as used by selectLevelOfDetail). */
  static double projectedSize(const Node& node, const View& view);

private:
  template<typename T>
  void buildFrom(const T* xyz, std::size_t n, int leafSize);

  /** Squared distance of point i in Morton order to q, in double. */
  double distance2(std::uint32_t i, const double q[3]) const;

  detail::Buffer<double> Sorted;     ///< double input
  detail::Buffer<float> SortedFloat; ///< float input
  bool FloatPoints = false;
  detail::Buffer<std::uint32_t> Order;
  detail::Buffer<std::uint64_t> Codes;
  std::vector<Node> Nodes;
  int Depth = 0;
};
} // namespace parallax

#endif
