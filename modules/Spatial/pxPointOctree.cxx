// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPointOctree.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <type_traits>
#include <utility>

namespace parallax
{
namespace
{
constexpr int kBits = 21;

std::uint64_t spreadSlow(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

/**
 * The 21 low bits of v spread to every third bit, by three lookups of 8, 8 and 5 bits (a
 * third fewer CPU cycles for the keys of a 10 M-point build than the shift-and-mask form).
 */
inline std::uint64_t spread(std::uint64_t v)
{
  static const std::array<std::uint64_t, 256> table = []
  {
    std::array<std::uint64_t, 256> t{};
    for (std::uint64_t i = 0; i < 256; ++i)
    {
      t[i] = spreadSlow(i);
    }
    return t;
  }();
  return table[v & 255] | table[(v >> 8) & 255] << 24 | table[(v >> 16) & 31] << 48;
}

double minDistance2(const PointOctree::Node& n, const double q[3])
{
  double d2 = 0;
  for (std::size_t a = 0; a < 3; ++a)
  {
    const double d = q[a] < n.Min[a] ? n.Min[a] - q[a] : (q[a] > n.Max[a] ? q[a] - n.Max[a] : 0.0);
    d2 += d * d;
  }
  return d2;
}

double maxDistance2(const PointOctree::Node& n, const double q[3])
{
  double d2 = 0;
  for (std::size_t a = 0; a < 3; ++a)
  {
    const double d = std::max(std::abs(q[a] - n.Min[a]), std::abs(q[a] - n.Max[a]));
    d2 += d * d;
  }
  return d2;
}

template<typename T>
double pointDistance2(const T* p, const double q[3])
{
  const double dx = static_cast<double>(p[0]) - q[0];
  const double dy = static_cast<double>(p[1]) - q[1];
  const double dz = static_cast<double>(p[2]) - q[2];
  return dx * dx + dy * dy + dz * dz;
}
} // namespace

void PointOctree::build(const double* xyz, std::size_t n, int leafSize)
{
  this->buildFrom(xyz, n, leafSize);
}

void PointOctree::build(const float* xyz, std::size_t n, int leafSize)
{
  this->buildFrom(xyz, n, leafSize);
}

template<typename T>
void PointOctree::buildFrom(const T* xyz, std::size_t n, int leafSize)
{
  if (n >= std::numeric_limits<std::uint32_t>::max())
  {
    throw Error("point octree", "more than 2^32 points");
  }
  if (leafSize < 1)
  {
    throw Error("point octree", "the leaf size must be at least 1");
  }
  this->Nodes.clear();
  this->Depth = 0;
  // The points in Morton order keep the input's precision (float input: half the traffic).
  this->FloatPoints = std::is_same<T, float>::value;
  this->Sorted.clear();
  this->SortedFloat.clear();
  T* sorted = nullptr;
  if constexpr (std::is_same<T, float>::value)
  {
    this->SortedFloat.resize(3 * n);
    sorted = this->SortedFloat.data();
  }
  else
  {
    this->Sorted.resize(3 * n);
    sorted = this->Sorted.data();
  }
  this->Order.resize(n);
  this->Codes.resize(n);
  if (n == 0)
  {
    return;
  }
  double lo[3] = { std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t a = 0; a < 3; ++a)
    {
      const double v = static_cast<double>(xyz[3 * i + a]);
      if (!std::isfinite(v))
      {
        throw Error("point octree", "point " + std::to_string(i) + " is not finite");
      }
      lo[a] = std::min(lo[a], v);
      hi[a] = std::max(hi[a], v);
    }
  }
  double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  if (!(extent > 0))
  {
    extent = 1;
  }
  const double scale = static_cast<double>(1u << kBits) / extent;
  const std::uint64_t maxCell = (1u << kBits) - 1;
  const auto fullCode = [&](const double* p)
  {
    std::uint64_t cell[3];
    for (std::size_t a = 0; a < 3; ++a)
    {
      const double t = (p[a] - lo[a]) * scale;
      cell[a] = std::min<std::uint64_t>(maxCell, static_cast<std::uint64_t>(std::max(0.0, t)));
    }
    return spread(cell[0]) | spread(cell[1]) << 1 | spread(cell[2]) << 2;
  };

  // One counting sort on the Morton cell of a coarse grid level L, chosen so that a uniform
  // cloud has at most leafSize / 2 points per cell on average (8^L >= 2 n / leafSize, L <= 7:
  // 2^21 counters at most). The counts double as the node ranges of the levels 0..L (prefix
  // sums), so no node is partitioned; only cells of level L still holding more than leafSize
  // points get their full codes and a local sort.
  int coarse = 0;
  while (
    coarse < 7 && (std::size_t(1) << (3 * coarse)) * static_cast<std::size_t>(leafSize) < 2 * n)
  {
    ++coarse;
  }
  const int coarseShift = 3 * (kBits - coarse);
  const std::size_t cells = std::size_t(1) << (3 * coarse);
  detail::Buffer<std::uint32_t> keys(n);
  std::vector<std::uint32_t> start(cells + 1, 0);
  const auto keyOf = [&](std::size_t i)
  {
    const double p[3] = { static_cast<double>(xyz[3 * i]),
      static_cast<double>(xyz[3 * i + 1]),
      static_cast<double>(xyz[3 * i + 2]) };
    return static_cast<std::uint32_t>(fullCode(p) >> coarseShift);
  };
  // Above 2^18 cells (large clouds) the counters and the scattered writes no longer fit the
  // caches: the sort goes in two cache-sized steps instead, first on the top three levels
  // (512 buckets, points, indices and keys copied out in sequential streams), then within
  // each bucket on the rest.
  constexpr int kTopLevels = 3;
  if (coarse <= 6)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::uint32_t key = keyOf(i);
      keys[i] = key;
      ++start[key + 1];
    }
    for (std::size_t c = 0; c < cells; ++c)
    {
      start[c + 1] += start[c];
    }
    // Scatter with start[key] as the cursor: afterwards start[c] holds the old start[c + 1].
    for (std::size_t i = 0; i < n; ++i)
    {
      this->Order[start[keys[i]]++] = static_cast<std::uint32_t>(i);
    }
    std::copy_backward(start.begin(), start.end() - 1, start.end());
    start[0] = 0;
    detail::Buffer<std::uint32_t>().swap(keys);
    for (std::size_t i = 0; i < n; ++i)
    {
      if (i + 16 < n)
      {
        __builtin_prefetch(xyz + 3 * static_cast<std::size_t>(this->Order[i + 16]));
      }
      const std::size_t src = this->Order[i];
      sorted[3 * i] = xyz[3 * src];
      sorted[3 * i + 1] = xyz[3 * src + 1];
      sorted[3 * i + 2] = xyz[3 * src + 2];
    }
  }
  else
  {
    const int lowBits = 3 * (coarse - kTopLevels);
    const std::uint32_t lowMask = (std::uint32_t(1) << lowBits) - 1;
    constexpr std::size_t kBuckets = std::size_t(1) << (3 * kTopLevels);
    std::vector<std::uint32_t> top(kBuckets + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::uint32_t key = keyOf(i);
      keys[i] = key;
      ++top[(key >> lowBits) + 1];
    }
    for (std::size_t b = 0; b < kBuckets; ++b)
    {
      top[b + 1] += top[b];
    }
    detail::Buffer<std::uint32_t> bucketKeys(n);
    detail::Buffer<std::uint32_t> bucketOrder(n);
    detail::Buffer<T> bucketPoints(3 * n);
    {
      std::vector<std::uint32_t> cursor(top.begin(), top.end() - 1);
      for (std::size_t i = 0; i < n; ++i)
      {
        const std::uint32_t key = keys[i];
        const std::size_t dst = cursor[key >> lowBits]++;
        bucketKeys[dst] = key;
        bucketOrder[dst] = static_cast<std::uint32_t>(i);
        bucketPoints[3 * dst] = xyz[3 * i];
        bucketPoints[3 * dst + 1] = xyz[3 * i + 1];
        bucketPoints[3 * dst + 2] = xyz[3 * i + 2];
      }
    }
    detail::Buffer<std::uint32_t>().swap(keys);
    std::vector<std::uint32_t> cursor(std::size_t(lowMask) + 1);
    for (std::size_t b = 0; b < kBuckets; ++b)
    {
      std::fill(cursor.begin(), cursor.end(), 0);
      for (std::uint32_t j = top[b]; j < top[b + 1]; ++j)
      {
        ++cursor[bucketKeys[j] & lowMask];
      }
      std::uint32_t sum = top[b];
      for (std::size_t f = 0; f <= lowMask; ++f)
      {
        const std::uint32_t c = cursor[f];
        cursor[f] = sum;
        start[(b << lowBits) + f] = sum;
        sum += c;
      }
      for (std::uint32_t j = top[b]; j < top[b + 1]; ++j)
      {
        const std::size_t dst = cursor[bucketKeys[j] & lowMask]++;
        this->Order[dst] = bucketOrder[j];
        sorted[3 * dst] = bucketPoints[3 * static_cast<std::size_t>(j)];
        sorted[3 * dst + 1] = bucketPoints[3 * static_cast<std::size_t>(j) + 1];
        sorted[3 * dst + 2] = bucketPoints[3 * static_cast<std::size_t>(j) + 2];
      }
    }
    start[cells] = static_cast<std::uint32_t>(n);
  }

  // Nodes: children of a node are contiguous. Down to level L a node's range
  // is read from the prefix sums of its cell; below, from the full codes of its run (filled
  // and sorted when the run's cell at level L is split; the buffer's other entries stay
  // untouched).
  std::vector<std::pair<std::uint64_t, std::uint32_t>> run;
  std::vector<std::uint32_t> cellOf; // the cell index of node i at its level (level <= L)
  Node root;
  root.Begin = 0;
  root.End = static_cast<std::uint32_t>(n);
  this->Nodes.reserve(8 * n / static_cast<std::size_t>(leafSize) + 16);
  cellOf.reserve(this->Nodes.capacity());
  this->Nodes.push_back(root);
  cellOf.push_back(0);
  // Depth first in digit order, so leaves come in the order of their points: their tight
  // boxes are computed on the spot, reading the points sequentially.
  std::vector<std::size_t> pending{ 0 };
  while (!pending.empty())
  {
    const std::size_t i = pending.back();
    pending.pop_back();
    const Node node = this->Nodes[i];
    if (node.End - node.Begin <= static_cast<std::uint32_t>(leafSize) || node.Level >= kBits)
    {
      const T* q = sorted + 3 * static_cast<std::size_t>(node.Begin);
      T x0 = q[0], x1 = q[0], y0 = q[1], y1 = q[1], z0 = q[2], z1 = q[2];
      for (std::uint32_t p = node.Begin + 1; p < node.End; ++p)
      {
        q += 3;
        x0 = std::min(x0, q[0]);
        x1 = std::max(x1, q[0]);
        y0 = std::min(y0, q[1]);
        y1 = std::max(y1, q[1]);
        z0 = std::min(z0, q[2]);
        z1 = std::max(z1, q[2]);
      }
      this->Nodes[i].Min = {
        static_cast<double>(x0), static_cast<double>(y0), static_cast<double>(z0)
      };
      this->Nodes[i].Max = {
        static_cast<double>(x1), static_cast<double>(y1), static_cast<double>(z1)
      };
      continue;
    }
    const auto firstChild = static_cast<std::int32_t>(this->Nodes.size());
    std::uint8_t childCount = 0;
    if (node.Level < coarse)
    {
      const std::size_t span = std::size_t(1) << (3 * (coarse - node.Level - 1));
      for (std::uint32_t digit = 0; digit < 8; ++digit)
      {
        const std::uint32_t cell = cellOf[i] * 8 + digit;
        const std::uint32_t b = start[cell * span];
        const std::uint32_t e = start[(cell + 1) * span];
        if (e != b)
        {
          Node child;
          child.Begin = b;
          child.End = e;
          child.Level = static_cast<std::uint8_t>(node.Level + 1);
          this->Nodes.push_back(child);
          cellOf.push_back(cell);
          ++childCount;
        }
      }
    }
    else
    {
      if (node.Level == coarse)
      {
        // Sort this cell's run on the full codes (the points are in input order within it).
        run.clear();
        for (std::uint32_t p = node.Begin; p < node.End; ++p)
        {
          const T* q = sorted + 3 * static_cast<std::size_t>(p);
          const double d[3] = {
            static_cast<double>(q[0]), static_cast<double>(q[1]), static_cast<double>(q[2])
          };
          run.emplace_back(fullCode(d), this->Order[p]);
        }
        std::sort(run.begin(), run.end());
        for (std::uint32_t p = node.Begin; p < node.End; ++p)
        {
          const std::uint32_t src = run[p - node.Begin].second;
          this->Codes[p] = run[p - node.Begin].first;
          this->Order[p] = src;
          for (std::size_t a = 0; a < 3; ++a)
          {
            sorted[3 * static_cast<std::size_t>(p) + a] = xyz[3 * src + a];
          }
        }
      }
      const int shift = 3 * (kBits - 1 - node.Level);
      const auto first = this->Codes.begin() + node.Begin;
      const auto last = this->Codes.begin() + node.End;
      auto begin = first;
      for (std::uint64_t digit = 0; digit < 8 && begin != last; ++digit)
      {
        auto end = std::partition_point(
          begin, last, [&](std::uint64_t c) { return ((c >> shift) & 7) <= digit; });
        if (end != begin)
        {
          Node child;
          child.Begin = static_cast<std::uint32_t>(begin - this->Codes.begin());
          child.End = static_cast<std::uint32_t>(end - this->Codes.begin());
          child.Level = static_cast<std::uint8_t>(node.Level + 1);
          this->Nodes.push_back(child);
          cellOf.push_back(0);
          ++childCount;
        }
        begin = end;
      }
    }
    this->Nodes[i].FirstChild = firstChild;
    this->Nodes[i].ChildCount = childCount;
    for (int c = childCount; c-- > 0;)
    {
      pending.push_back(static_cast<std::size_t>(firstChild + c));
    }
  }
  // Tight boxes of the inner nodes from their children (which follow them).
  for (std::size_t i = this->Nodes.size(); i-- > 0;)
  {
    Node& node = this->Nodes[i];
    this->Depth = std::max<int>(this->Depth, node.Level);
    if (node.FirstChild < 0)
    {
      continue;
    }
    node.Min = this->Nodes[static_cast<std::size_t>(node.FirstChild)].Min;
    node.Max = this->Nodes[static_cast<std::size_t>(node.FirstChild)].Max;
    for (int c = 1; c < node.ChildCount; ++c)
    {
      const Node& child = this->Nodes[static_cast<std::size_t>(node.FirstChild + c)];
      for (std::size_t a = 0; a < 3; ++a)
      {
        node.Min[a] = std::min(node.Min[a], child.Min[a]);
        node.Max[a] = std::max(node.Max[a], child.Max[a]);
      }
    }
  }
}

std::array<double, 3> PointOctree::sortedPoint(std::size_t i) const
{
  if (this->FloatPoints)
  {
    return { static_cast<double>(this->SortedFloat[3 * i]),
      static_cast<double>(this->SortedFloat[3 * i + 1]),
      static_cast<double>(this->SortedFloat[3 * i + 2]) };
  }
  return { this->Sorted[3 * i], this->Sorted[3 * i + 1], this->Sorted[3 * i + 2] };
}

double PointOctree::distance2(std::uint32_t i, const double q[3]) const
{
  const std::size_t at = 3 * static_cast<std::size_t>(i);
  return this->FloatPoints ? pointDistance2(&this->SortedFloat[at], q)
                           : pointDistance2(&this->Sorted[at], q);
}

void PointOctree::radiusSearch(const double q[3],
  double radius,
  std::vector<std::uint32_t>& out) const
{
  out.clear();
  if (this->Nodes.empty() || !(radius >= 0))
  {
    return;
  }
  const double r2 = radius * radius;
  // A box whose farthest corner is this close holds only hits, with margin for rounding.
  const double inner2 = r2 * (1.0 - 1e-12);
  std::int32_t stack[8 * (kBits + 2)];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[static_cast<std::size_t>(stack[--top])];
    if (minDistance2(node, q) > r2)
    {
      continue;
    }
    if (maxDistance2(node, q) <= inner2)
    {
      out.insert(out.end(), this->Order.begin() + node.Begin, this->Order.begin() + node.End);
      continue;
    }
    if (node.FirstChild < 0)
    {
      for (std::uint32_t p = node.Begin; p < node.End; ++p)
      {
        if (this->distance2(p, q) <= r2)
        {
          out.push_back(this->Order[p]);
        }
      }
      continue;
    }
    for (int c = 0; c < node.ChildCount; ++c)
    {
      // Prune here: far children are never pushed.
      if (minDistance2(this->Nodes[static_cast<std::size_t>(node.FirstChild + c)], q) <= r2)
      {
        stack[top++] = node.FirstChild + c;
      }
    }
  }
}

void PointOctree::nearest(const double q[3],
  std::size_t k,
  std::vector<std::uint32_t>& indices,
  std::vector<double>& squaredDistances) const
{
  indices.clear();
  squaredDistances.clear();
  if (this->Nodes.empty() || k == 0)
  {
    return;
  }
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry> best; // max-heap of the k best (distance, sorted position)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> frontier;
  frontier.emplace(minDistance2(this->Nodes[0], q), 0u);
  while (!frontier.empty())
  {
    const Entry e = frontier.top();
    frontier.pop();
    if (best.size() == k && e.first > best.top().first)
    {
      break;
    }
    const Node& node = this->Nodes[e.second];
    if (node.FirstChild < 0)
    {
      for (std::uint32_t p = node.Begin; p < node.End; ++p)
      {
        const double d2 = this->distance2(p, q);
        if (best.size() < k)
        {
          best.emplace(d2, p);
        }
        else if (d2 < best.top().first)
        {
          best.pop();
          best.emplace(d2, p);
        }
      }
      continue;
    }
    for (int c = 0; c < node.ChildCount; ++c)
    {
      const auto child = static_cast<std::uint32_t>(node.FirstChild + c);
      const double d2 = minDistance2(this->Nodes[child], q);
      if (best.size() < k || d2 <= best.top().first)
      {
        frontier.emplace(d2, child);
      }
    }
  }
  indices.resize(best.size());
  squaredDistances.resize(best.size());
  for (std::size_t i = best.size(); i-- > 0;)
  {
    squaredDistances[i] = best.top().first;
    indices[i] = this->Order[best.top().second];
    best.pop();
  }
}

double PointOctree::projectedSize(const Node& node, const View& view)
{
  double diag2 = 0;
  for (std::size_t a = 0; a < 3; ++a)
  {
    diag2 += (node.Max[a] - node.Min[a]) * (node.Max[a] - node.Min[a]);
  }
  const double distance = std::sqrt(minDistance2(node, view.Eye.data()));
  if (distance <= 0)
  {
    return std::numeric_limits<double>::infinity();
  }
  return std::sqrt(diag2) / distance * view.PixelsPerRadian;
}

PointOctree::Selection PointOctree::selectLevelOfDetail(const View& view) const
{
  Selection result;
  if (this->Nodes.empty())
  {
    return result;
  }
  const auto culled = [&](const Node& node)
  {
    for (const auto& p : view.Planes)
    {
      const double best = p[3] + std::max(p[0] * node.Min[0], p[0] * node.Max[0]) +
                          std::max(p[1] * node.Min[1], p[1] * node.Max[1]) +
                          std::max(p[2] * node.Min[2], p[2] * node.Max[2]);
      if (best < 0)
      {
        return true;
      }
    }
    return false;
  };
  // Points a chosen node of projected size `size` contributes.
  const auto emitted = [&](const Node& node, double size)
  {
    const std::uint32_t count = node.End - node.Begin;
    if (!(view.PixelThreshold > 0))
    {
      return count;
    }
    if (size < view.PixelThreshold)
    {
      return std::uint32_t(1);
    }
    const double ratio = size / view.PixelThreshold;
    return ratio * ratio >= static_cast<double>(count)
             ? count
             : std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::ceil(ratio * ratio)));
  };
  const auto choose = [&](std::int32_t id, std::uint32_t emit)
  {
    const Node& node = this->Nodes[static_cast<std::size_t>(id)];
    const std::uint32_t count = node.End - node.Begin;
    result.Nodes.push_back(id);
    result.Emitted.push_back(emit);
    for (std::uint32_t k = 0; k < emit; ++k)
    {
      // Evenly spread; for emit == 1 the middle point.
      const std::uint32_t offset =
        emit == 1 ? count / 2
                  : static_cast<std::uint32_t>((static_cast<std::uint64_t>(k) * count) / emit);
      result.Points.push_back(this->Order[node.Begin + offset]);
    }
  };
  if (this->Nodes[0].End == this->Nodes[0].Begin || culled(this->Nodes[0]))
  {
    return result;
  }

  if (view.PointBudget == 0)
  {
    std::vector<std::int32_t> stack{ 0 };
    while (!stack.empty())
    {
      const std::int32_t id = stack.back();
      stack.pop_back();
      const Node& node = this->Nodes[static_cast<std::size_t>(id)];
      const double size = projectedSize(node, view);
      if (size < view.PixelThreshold || node.FirstChild < 0)
      {
        choose(id, emitted(node, size));
        continue;
      }
      for (int c = node.ChildCount; c-- > 0;)
      {
        const std::int32_t child = node.FirstChild + c;
        if (!culled(this->Nodes[static_cast<std::size_t>(child)]))
        {
          stack.push_back(child);
        }
      }
    }
    return result;
  }

  // With a budget: best first. Only nodes at or above the threshold wait in the queue (the
  // others are chosen as soon as they appear); `used` counts one point per node waiting or
  // chosen plus the extra points of chosen leaves.
  using Entry = std::pair<double, std::int32_t>; // projected size, node
  std::vector<Entry> frontier;                   // a max-heap (std::push_heap, pop_heap)
  frontier.reserve(std::min<std::size_t>(view.PointBudget, this->Nodes.size()) + 8);
  std::size_t used = 1;
  const double rootSize = projectedSize(this->Nodes[0], view);
  if (rootSize < view.PixelThreshold)
  {
    choose(0, 1);
    return result;
  }
  frontier.emplace_back(rootSize, 0);
  std::vector<std::pair<double, std::int32_t>> children;
  bool full = false;
  while (!frontier.empty() && !full)
  {
    std::pop_heap(frontier.begin(), frontier.end());
    const auto [size, id] = frontier.back();
    frontier.pop_back();
    const Node& node = this->Nodes[static_cast<std::size_t>(id)];
    if (node.FirstChild < 0)
    {
      // A leaf larger than the threshold: its points, as many as still fit.
      const std::uint32_t want = emitted(node, size);
      const std::size_t room = view.PointBudget > used ? view.PointBudget - used : 0;
      const auto emit = static_cast<std::uint32_t>(std::min<std::size_t>(want, room + 1));
      used += emit - 1;
      choose(id, emit);
      full = emit < want;
      continue;
    }
    children.clear();
    for (int c = 0; c < node.ChildCount; ++c)
    {
      const std::int32_t child = node.FirstChild + c;
      const Node& cn = this->Nodes[static_cast<std::size_t>(child)];
      if (!culled(cn))
      {
        children.emplace_back(projectedSize(cn, view), child);
      }
    }
    if (used - 1 + children.size() > view.PointBudget)
    {
      choose(id, 1); // refining would overrun the budget
      full = true;
      continue;
    }
    used = used - 1 + children.size();
    for (const auto& [childSize, child] : children)
    {
      if (childSize < view.PixelThreshold)
      {
        choose(child, 1);
      }
      else
      {
        frontier.emplace_back(childSize, child);
        std::push_heap(frontier.begin(), frontier.end());
      }
    }
  }
  for (const auto& entry : frontier)
  {
    choose(entry.second, 1);
  }
  return result;
}
} // namespace parallax
