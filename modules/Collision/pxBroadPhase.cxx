// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBroadPhase.h"

#include "pxError.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace parallax
{
namespace
{
using Pairs = std::vector<std::pair<int, int>>;

/** The lower corner of the intersection of two overlapping boxes: the reference point. */
inline void referencePoint(const Aabb& a, const Aabb& b, double p[3])
{
  p[0] = std::max(a.Min[0], b.Min[0]);
  p[1] = std::max(a.Min[1], b.Min[1]);
  p[2] = std::max(a.Min[2], b.Min[2]);
}

std::vector<int> nonEmpty(const std::vector<Aabb>& boxes)
{
  std::vector<int> ids;
  ids.reserve(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i)
  {
    const Aabb& b = boxes[i];
    if (b.Min[0] <= b.Max[0] && b.Min[1] <= b.Max[1] && b.Min[2] <= b.Max[2])
    {
      ids.push_back(static_cast<int>(i));
    }
  }
  return ids;
}

void addPair(Pairs& pairs, int i, int j)
{
  if (i < j)
  {
    pairs.emplace_back(i, j);
  }
  else
  {
    pairs.emplace_back(j, i);
  }
}

Pairs allPairs(const std::vector<Aabb>& boxes, const std::vector<int>& ids, std::size_t& tests)
{
  Pairs pairs;
  for (std::size_t a = 0; a < ids.size(); ++a)
  {
    const Aabb& ba = boxes[static_cast<std::size_t>(ids[a])];
    for (std::size_t b = a + 1; b < ids.size(); ++b)
    {
      if (ba.overlaps(boxes[static_cast<std::size_t>(ids[b])]))
      {
        addPair(pairs, ids[a], ids[b]);
      }
    }
  }
  tests += ids.size() * (ids.size() - (ids.empty() ? 0 : 1)) / 2;
  return pairs;
}

Pairs sweepAndPrune(const std::vector<Aabb>& boxes, std::vector<int> ids, std::size_t& tests)
{
  // The axis with the largest variance of the centres.
  double mean[3] = { 0, 0, 0 };
  double square[3] = { 0, 0, 0 };
  for (int id : ids)
  {
    const auto c = boxes[static_cast<std::size_t>(id)].center();
    for (int k = 0; k < 3; ++k)
    {
      mean[k] += c[k];
      square[k] += c[k] * c[k];
    }
  }
  int axis = 0;
  double best = -1.0;
  for (int k = 0; k < 3; ++k)
  {
    const double n = static_cast<double>(std::max<std::size_t>(1, ids.size()));
    const double variance = square[k] / n - (mean[k] / n) * (mean[k] / n);
    if (variance > best)
    {
      best = variance;
      axis = k;
    }
  }
  struct Entry
  {
    double Min;
    double Max;
    int Id;
  };
  std::vector<Entry> entries;
  entries.reserve(ids.size());
  for (int id : ids)
  {
    const Aabb& b = boxes[static_cast<std::size_t>(id)];
    entries.push_back({ b.Min[axis], b.Max[axis], id });
  }
  std::sort(
    entries.begin(), entries.end(), [](const Entry& x, const Entry& y) { return x.Min < y.Min; });
  Pairs pairs;
  for (std::size_t a = 0; a < entries.size(); ++a)
  {
    const double end = entries[a].Max;
    const Aabb& ba = boxes[static_cast<std::size_t>(entries[a].Id)];
    for (std::size_t b = a + 1; b < entries.size() && entries[b].Min <= end; ++b)
    {
      ++tests;
      if (ba.overlaps(boxes[static_cast<std::size_t>(entries[b].Id)]))
      {
        addPair(pairs, entries[a].Id, entries[b].Id);
      }
    }
  }
  return pairs;
}

Pairs uniformGrid(const std::vector<Aabb>& boxes, const std::vector<int>& ids, std::size_t& tests)
{
  Aabb world;
  double extent = 0.0;
  for (int id : ids)
  {
    const Aabb& b = boxes[static_cast<std::size_t>(id)];
    world.add(b);
    extent += std::max({ b.Max[0] - b.Min[0], b.Max[1] - b.Min[1], b.Max[2] - b.Min[2] });
  }
  const double n = static_cast<double>(ids.size());
  double cell = 2.0 * extent / n;
  const double size[3] = {
    world.Max[0] - world.Min[0], world.Max[1] - world.Min[1], world.Max[2] - world.Min[2]
  };
  const double largest = std::max({ size[0], size[1], size[2] });
  // At most about 2 N cells; a zero-size scene is one cell.
  const double volume = std::max(size[0], largest * 1e-9) * std::max(size[1], largest * 1e-9) *
                        std::max(size[2], largest * 1e-9);
  if (!(cell > 0.0) || volume / (cell * cell * cell) > 2.0 * n + 8.0)
  {
    cell = std::cbrt(volume / (2.0 * n + 8.0));
  }
  if (!(cell > 0.0) || !std::isfinite(cell))
  {
    cell = 1.0;
  }
  std::int64_t dims[3];
  const double limit = 4.0 * n + 64.0;
  for (;;)
  {
    double product = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      product *= std::floor(size[k] / cell) + 1.0;
    }
    if (product <= limit)
    {
      break;
    }
    cell *= 1.25;
  }
  const double inverse = 1.0 / cell;
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(size[k] * inverse) + 1);
  }
  auto coordinate = [&](double x, int k)
  {
    const double c = std::floor((x - world.Min[k]) * inverse);
    return std::min<std::int64_t>(
      dims[k] - 1, std::max<std::int64_t>(0, static_cast<std::int64_t>(c)));
  };
  // Counting sort of (cell, box) entries; boxes spanning very many cells are handled by a sweep.
  const std::size_t cells = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  std::vector<std::uint32_t> start(cells + 1, 0);
  std::vector<std::int64_t> range(ids.size() * 6);
  std::vector<int> large;
  std::vector<int> small;
  small.reserve(ids.size());
  for (std::size_t a = 0; a < ids.size(); ++a)
  {
    const Aabb& b = boxes[static_cast<std::size_t>(ids[a])];
    std::int64_t* r = &range[6 * a];
    std::int64_t count = 1;
    for (int k = 0; k < 3; ++k)
    {
      r[k] = coordinate(b.Min[k], k);
      r[3 + k] = coordinate(b.Max[k], k);
      count *= r[3 + k] - r[k] + 1;
    }
    if (count > 64)
    {
      large.push_back(static_cast<int>(a));
      continue;
    }
    small.push_back(static_cast<int>(a));
    for (std::int64_t z = r[2]; z <= r[5]; ++z)
    {
      for (std::int64_t y = r[1]; y <= r[4]; ++y)
      {
        for (std::int64_t x = r[0]; x <= r[3]; ++x)
        {
          ++start[static_cast<std::size_t>(x + dims[0] * (y + dims[1] * z)) + 1];
        }
      }
    }
  }
  for (std::size_t c = 0; c < cells; ++c)
  {
    start[c + 1] += start[c];
  }
  std::vector<int> entries(start[cells]);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (int a : small)
  {
    const std::int64_t* r = &range[6 * static_cast<std::size_t>(a)];
    for (std::int64_t z = r[2]; z <= r[5]; ++z)
    {
      for (std::int64_t y = r[1]; y <= r[4]; ++y)
      {
        for (std::int64_t x = r[0]; x <= r[3]; ++x)
        {
          entries[fill[static_cast<std::size_t>(x + dims[0] * (y + dims[1] * z))]++] = a;
        }
      }
    }
  }
  Pairs pairs;
  for (std::size_t c = 0; c < cells; ++c)
  {
    const std::uint32_t begin = start[c];
    const std::uint32_t end = start[c + 1];
    if (end - begin < 2)
    {
      continue;
    }
    const std::int64_t cx = static_cast<std::int64_t>(c) % dims[0];
    const std::int64_t cy = (static_cast<std::int64_t>(c) / dims[0]) % dims[1];
    const std::int64_t cz = static_cast<std::int64_t>(c) / (dims[0] * dims[1]);
    for (std::uint32_t i = begin; i < end; ++i)
    {
      const int a = entries[i];
      const Aabb& ba = boxes[static_cast<std::size_t>(ids[static_cast<std::size_t>(a)])];
      const std::int64_t* ra = &range[6 * static_cast<std::size_t>(a)];
      for (std::uint32_t j = i + 1; j < end; ++j)
      {
        const int b = entries[j];
        const std::int64_t* rb = &range[6 * static_cast<std::size_t>(b)];
        // The reference point's cell is the larger of the two lower cell coordinates.
        if (std::max(ra[0], rb[0]) != cx || std::max(ra[1], rb[1]) != cy ||
            std::max(ra[2], rb[2]) != cz)
        {
          continue;
        }
        ++tests;
        if (ba.overlaps(boxes[static_cast<std::size_t>(ids[static_cast<std::size_t>(b)])]))
        {
          addPair(pairs, ids[static_cast<std::size_t>(a)], ids[static_cast<std::size_t>(b)]);
        }
      }
    }
  }
  // Large boxes against every box (each pair once).
  std::vector<char> isLarge(ids.size(), 0);
  for (int a : large)
  {
    isLarge[static_cast<std::size_t>(a)] = 1;
  }
  for (int a : large)
  {
    const Aabb& ba = boxes[static_cast<std::size_t>(ids[static_cast<std::size_t>(a)])];
    for (std::size_t b = 0; b < ids.size(); ++b)
    {
      if (isLarge[b] && static_cast<int>(b) <= a)
      {
        continue;
      }
      ++tests;
      if (ba.overlaps(boxes[static_cast<std::size_t>(ids[b])]))
      {
        addPair(pairs, ids[static_cast<std::size_t>(a)], ids[b]);
      }
    }
  }
  return pairs;
}

/** Octree (8 children) or k-d tree (2 children) of half-open cells [Lo, Hi). */
struct Subdivision
{
  const std::vector<Aabb>& Boxes;
  bool Octree;
  std::size_t LeafSize;
  int MaxDepth;
  std::size_t& Tests;
  Pairs& Out;

  void leaf(const std::vector<int>& ids, const double lo[3], const double hi[3])
  {
    for (std::size_t a = 0; a < ids.size(); ++a)
    {
      const Aabb& ba = this->Boxes[static_cast<std::size_t>(ids[a])];
      for (std::size_t b = a + 1; b < ids.size(); ++b)
      {
        const Aabb& bb = this->Boxes[static_cast<std::size_t>(ids[b])];
        ++this->Tests;
        if (!ba.overlaps(bb))
        {
          continue;
        }
        double p[3];
        referencePoint(ba, bb, p);
        if (lo[0] <= p[0] && p[0] < hi[0] && lo[1] <= p[1] && p[1] < hi[1] && lo[2] <= p[2] &&
            p[2] < hi[2])
        {
          addPair(this->Out, ids[a], ids[b]);
        }
      }
    }
  }

  void split(std::vector<int>& ids, const double lo[3], const double hi[3], int depth)
  {
    if (ids.size() <= this->LeafSize || depth >= this->MaxDepth)
    {
      this->leaf(ids, lo, hi);
      return;
    }
    if (this->Octree)
    {
      double mid[3];
      for (int k = 0; k < 3; ++k)
      {
        mid[k] = 0.5 * (lo[k] + hi[k]);
      }
      std::vector<int> children[8];
      for (int id : ids)
      {
        const Aabb& b = this->Boxes[static_cast<std::size_t>(id)];
        const bool low[3] = { b.Min[0] < mid[0], b.Min[1] < mid[1], b.Min[2] < mid[2] };
        const bool high[3] = { b.Max[0] >= mid[0], b.Max[1] >= mid[1], b.Max[2] >= mid[2] };
        for (int c = 0; c < 8; ++c)
        {
          if (((c & 1) ? high[0] : low[0]) && ((c & 2) ? high[1] : low[1]) &&
              ((c & 4) ? high[2] : low[2]))
          {
            children[c].push_back(id);
          }
        }
      }
      bool progress = false;
      for (const auto& child : children)
      {
        progress = progress || child.size() < ids.size();
      }
      if (!progress)
      {
        this->leaf(ids, lo, hi);
        return;
      }
      ids.clear();
      ids.shrink_to_fit();
      for (int c = 0; c < 8; ++c)
      {
        const double clo[3] = {
          (c & 1) ? mid[0] : lo[0], (c & 2) ? mid[1] : lo[1], (c & 4) ? mid[2] : lo[2]
        };
        const double chi[3] = {
          (c & 1) ? hi[0] : mid[0], (c & 2) ? hi[1] : mid[1], (c & 4) ? hi[2] : mid[2]
        };
        this->split(children[c], clo, chi, depth + 1);
      }
      return;
    }
    // k-d: the longest axis of the cell, split at the median of the box centres.
    int axis = 0;
    for (int k = 1; k < 3; ++k)
    {
      if (hi[k] - lo[k] > hi[axis] - lo[axis])
      {
        axis = k;
      }
    }
    std::vector<double> centres;
    centres.reserve(ids.size());
    for (int id : ids)
    {
      const Aabb& b = this->Boxes[static_cast<std::size_t>(id)];
      centres.push_back(0.5 * (b.Min[axis] + b.Max[axis]));
    }
    auto middle = centres.begin() + static_cast<std::ptrdiff_t>(centres.size() / 2);
    std::nth_element(centres.begin(), middle, centres.end());
    double plane = *middle;
    if (!(plane > lo[axis] && plane < hi[axis]))
    {
      plane = 0.5 * (lo[axis] + hi[axis]);
    }
    std::vector<int> left;
    std::vector<int> right;
    for (int id : ids)
    {
      const Aabb& b = this->Boxes[static_cast<std::size_t>(id)];
      if (b.Min[axis] < plane)
      {
        left.push_back(id);
      }
      if (b.Max[axis] >= plane)
      {
        right.push_back(id);
      }
    }
    if (left.size() == ids.size() && right.size() == ids.size())
    {
      this->leaf(ids, lo, hi);
      return;
    }
    ids.clear();
    ids.shrink_to_fit();
    double leftHi[3] = { hi[0], hi[1], hi[2] };
    leftHi[axis] = plane;
    double rightLo[3] = { lo[0], lo[1], lo[2] };
    rightLo[axis] = plane;
    this->split(left, lo, leftHi, depth + 1);
    this->split(right, rightLo, hi, depth + 1);
  }
};

Pairs subdivision(const std::vector<Aabb>& boxes,
  std::vector<int> ids,
  bool octree,
  std::size_t& tests)
{
  Pairs pairs;
  if (ids.empty())
  {
    return pairs;
  }
  Aabb world;
  for (int id : ids)
  {
    world.add(boxes[static_cast<std::size_t>(id)]);
  }
  double lo[3];
  double hi[3];
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = world.Min[k];
    // Half-open root cell: its upper bound lies just above every box.
    hi[k] = std::nextafter(world.Max[k], std::numeric_limits<double>::infinity());
  }
  Subdivision tree{ boxes, octree, octree ? 16U : 12U, octree ? 10 : 24, tests, pairs };
  tree.split(ids, lo, hi, 0);
  return pairs;
}
} // namespace

const char* broadPhaseName(BroadPhase method)
{
  switch (method)
  {
    case BroadPhase::AllPairs:
      return "all";
    case BroadPhase::Grid:
      return "grid";
    case BroadPhase::Octree:
      return "octree";
    case BroadPhase::Kd:
      return "bsp";
    case BroadPhase::SweepAndPrune:
      return "sap";
  }
  return "all";
}

std::vector<BroadPhase> allBroadPhases()
{
  return { BroadPhase::AllPairs,
    BroadPhase::Grid,
    BroadPhase::Octree,
    BroadPhase::Kd,
    BroadPhase::SweepAndPrune };
}

BroadPhase parseBroadPhase(const std::string& name)
{
  for (BroadPhase method : allBroadPhases())
  {
    if (name == broadPhaseName(method))
    {
      return method;
    }
  }
  throw Error("--broadphase", "unknown broad phase '" + name + "' (all, grid, octree, bsp, sap)");
}

std::vector<std::pair<int, int>> findOverlappingPairs(const std::vector<Aabb>& boxes,
  BroadPhase method,
  BroadPhaseStats* stats)
{
  std::size_t tests = 0;
  std::vector<int> ids = nonEmpty(boxes);
  Pairs pairs;
  if (ids.size() >= 2)
  {
    switch (method)
    {
      case BroadPhase::AllPairs:
        pairs = allPairs(boxes, ids, tests);
        break;
      case BroadPhase::Grid:
        pairs = uniformGrid(boxes, ids, tests);
        break;
      case BroadPhase::Octree:
        pairs = subdivision(boxes, std::move(ids), true, tests);
        break;
      case BroadPhase::Kd:
        pairs = subdivision(boxes, std::move(ids), false, tests);
        break;
      case BroadPhase::SweepAndPrune:
        pairs = sweepAndPrune(boxes, std::move(ids), tests);
        break;
    }
  }
  std::sort(pairs.begin(), pairs.end());
  if (stats)
  {
    stats->BoxTests = tests;
  }
  return pairs;
}
} // namespace parallax
