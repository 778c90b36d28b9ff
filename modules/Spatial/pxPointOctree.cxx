// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPointOctree.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace parallax
{
namespace
{
constexpr int kBits = 21;

std::uint64_t spread(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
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

double pointDistance2(const double* p, const double q[3])
{
  const double dx = p[0] - q[0];
  const double dy = p[1] - q[1];
  const double dz = p[2] - q[2];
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
  this->Sorted.resize(3 * n);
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

  // Morton codes, then an LSD radix sort of (code, index).
  detail::Buffer<std::uint64_t> codes(n);
  detail::Buffer<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::uint64_t cell[3];
    for (std::size_t a = 0; a < 3; ++a)
    {
      const double t = (static_cast<double>(xyz[3 * i + a]) - lo[a]) * scale;
      cell[a] = std::min<std::uint64_t>(maxCell, static_cast<std::uint64_t>(std::max(0.0, t)));
    }
    codes[i] = spread(cell[0]) | spread(cell[1]) << 1 | spread(cell[2]) << 2;
    order[i] = static_cast<std::uint32_t>(i);
  }
  // LSD radix sort on the top 30 bits of the codes (ten levels: three passes of 10 bits,
  // all histograms in one read); runs that share those bits and are larger than a leaf are
  // then sorted on the full code.
  constexpr int kDigit = 10;
  constexpr int kPasses = 3;
  constexpr int kLow = 3 * kBits - kPasses * kDigit; // bits below the radix-sorted ones
  constexpr std::size_t kBuckets = std::size_t(1) << kDigit;
  std::vector<std::size_t> histograms(kPasses * kBuckets, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint64_t c = codes[i] >> kLow;
    for (int pass = 0; pass < kPasses; ++pass)
    {
      ++histograms[static_cast<std::size_t>(pass) * kBuckets +
                   ((c >> (pass * kDigit)) & (kBuckets - 1))];
    }
  }
  detail::Buffer<std::uint64_t> codes2(n);
  detail::Buffer<std::uint32_t> order2(n);
  for (int pass = 0; pass < kPasses; ++pass)
  {
    std::size_t* count = &histograms[static_cast<std::size_t>(pass) * kBuckets];
    if (*std::max_element(count, count + kBuckets) == n)
    {
      continue; // every code has this digit: nothing to reorder
    }
    std::size_t sum = 0;
    for (std::size_t b = 0; b < kBuckets; ++b)
    {
      const std::size_t c = count[b];
      count[b] = sum;
      sum += c;
    }
    const int shift = kLow + pass * kDigit;
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t dst = count[(codes[i] >> shift) & (kBuckets - 1)]++;
      codes2[dst] = codes[i];
      order2[dst] = order[i];
    }
    codes.swap(codes2);
    order.swap(order2);
  }
  {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> run;
    for (std::size_t begin = 0; begin < n;)
    {
      std::size_t end = begin + 1;
      while (end < n && (codes[end] >> kLow) == (codes[begin] >> kLow))
      {
        ++end;
      }
      if (end - begin > static_cast<std::size_t>(leafSize))
      {
        run.clear();
        for (std::size_t i = begin; i < end; ++i)
        {
          run.emplace_back(codes[i], order[i]);
        }
        std::sort(run.begin(), run.end());
        for (std::size_t i = begin; i < end; ++i)
        {
          codes[i] = run[i - begin].first;
          order[i] = run[i - begin].second;
        }
      }
      begin = end;
    }
  }
  detail::Buffer<std::uint64_t>().swap(codes2);
  detail::Buffer<std::uint32_t>().swap(order2);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (i + 16 < n)
    {
      __builtin_prefetch(xyz + 3 * static_cast<std::size_t>(order[i + 16]));
    }
    const std::size_t src = order[i];
    this->Sorted[3 * i] = static_cast<double>(xyz[3 * src]);
    this->Sorted[3 * i + 1] = static_cast<double>(xyz[3 * src + 1]);
    this->Sorted[3 * i + 2] = static_cast<double>(xyz[3 * src + 2]);
  }
  this->Order.swap(order);
  this->Codes.swap(codes);

  // Nodes, breadth first: children of a node are contiguous.
  Node root;
  root.Begin = 0;
  root.End = static_cast<std::uint32_t>(n);
  this->Nodes.reserve(2 * n / static_cast<std::size_t>(leafSize) + 16);
  this->Nodes.push_back(root);
  for (std::size_t i = 0; i < this->Nodes.size(); ++i)
  {
    const Node node = this->Nodes[i];
    if (node.End - node.Begin <= static_cast<std::uint32_t>(leafSize) || node.Level >= kBits)
    {
      continue;
    }
    const int shift = 3 * (kBits - 1 - node.Level);
    const auto first = this->Codes.begin() + node.Begin;
    const auto last = this->Codes.begin() + node.End;
    auto begin = first;
    const auto firstChild = static_cast<std::int32_t>(this->Nodes.size());
    std::uint8_t childCount = 0;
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
        ++childCount;
      }
      begin = end;
    }
    this->Nodes[i].FirstChild = firstChild;
    this->Nodes[i].ChildCount = childCount;
  }
  // Tight boxes, leaves from their points, inner nodes from their children (which follow).
  for (std::size_t i = this->Nodes.size(); i-- > 0;)
  {
    Node& node = this->Nodes[i];
    this->Depth = std::max<int>(this->Depth, node.Level);
    node.Min = { std::numeric_limits<double>::max(),
      std::numeric_limits<double>::max(),
      std::numeric_limits<double>::max() };
    node.Max = { -node.Min[0], -node.Min[1], -node.Min[2] };
    if (node.FirstChild < 0)
    {
      for (std::uint32_t p = node.Begin; p < node.End; ++p)
      {
        for (std::size_t a = 0; a < 3; ++a)
        {
          node.Min[a] = std::min(node.Min[a], this->Sorted[3 * p + a]);
          node.Max[a] = std::max(node.Max[a], this->Sorted[3 * p + a]);
        }
      }
    }
    else
    {
      for (int c = 0; c < node.ChildCount; ++c)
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
        if (pointDistance2(&this->Sorted[3 * static_cast<std::size_t>(p)], q) <= r2)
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
        const double d2 = pointDistance2(&this->Sorted[3 * static_cast<std::size_t>(p)], q);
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
  std::vector<std::int32_t> stack{ 0 };
  while (!stack.empty())
  {
    const std::int32_t id = stack.back();
    stack.pop_back();
    const Node& node = this->Nodes[static_cast<std::size_t>(id)];
    bool outside = false;
    for (const auto& p : view.Planes)
    {
      const double best = p[3] + std::max(p[0] * node.Min[0], p[0] * node.Max[0]) +
                          std::max(p[1] * node.Min[1], p[1] * node.Max[1]) +
                          std::max(p[2] * node.Min[2], p[2] * node.Max[2]);
      if (best < 0)
      {
        outside = true;
        break;
      }
    }
    if (outside)
    {
      continue;
    }
    const double size = projectedSize(node, view);
    const bool small = size < view.PixelThreshold;
    if (small || node.FirstChild < 0)
    {
      const std::uint32_t count = node.End - node.Begin;
      std::uint32_t emit = 1;
      if (!(view.PixelThreshold > 0))
      {
        emit = count;
      }
      else if (!small)
      {
        const double ratio = size / view.PixelThreshold;
        emit = ratio * ratio >= static_cast<double>(count)
                 ? count
                 : std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::ceil(ratio * ratio)));
      }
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
      continue;
    }
    for (int c = node.ChildCount; c-- > 0;)
    {
      stack.push_back(node.FirstChild + c);
    }
  }
  return result;
}
} // namespace parallax
