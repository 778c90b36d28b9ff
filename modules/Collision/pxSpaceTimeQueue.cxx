// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSpaceTimeQueue.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax
{
namespace
{
std::uint64_t key(int i, int j)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(i, j))) << 32) |
         static_cast<std::uint32_t>(std::max(i, j));
}
} // namespace

double SpaceTimeBound::earliestContact(const SpaceTimeBound& a, const SpaceTimeBound& b, double now)
{
  const double dx = a.Center[0] - b.Center[0];
  const double dy = a.Center[1] - b.Center[1];
  const double dz = a.Center[2] - b.Center[2];
  const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double rho = a.radiusAt(now) + b.radiusAt(now);
  // The gap, shrunk a little for rounding in d and rho.
  const double gap = d - rho - 1e-12 * (d + rho);
  if (gap <= 0.0)
  {
    return now;
  }
  const double sigma = a.Speed + a.Acceleration * std::max(0.0, now - a.Time) + b.Speed +
                       b.Acceleration * std::max(0.0, now - b.Time);
  const double alpha = 0.5 * (a.Acceleration + b.Acceleration);
  if (sigma <= 0.0 && alpha <= 0.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  // alpha u^2 + sigma u = gap, the positive root in the form without cancellation.
  const double u = 2.0 * gap / (sigma + std::sqrt(sigma * sigma + 4.0 * alpha * gap));
  return now + u * (1.0 - 1e-9);
}

int SpaceTimeQueue::pairIndex(int i, int j) const
{
  const auto it = this->Index.find(key(i, j));
  return it == this->Index.end() ? -1 : it->second;
}

void SpaceTimeQueue::rebuild(const std::vector<SpaceTimeBound>& bounds,
  double now,
  double horizon,
  BroadPhase method)
{
  this->Bounds = bounds;
  this->HorizonEnd = now + horizon;
  this->HorizonBoxes.resize(bounds.size());
  for (std::size_t i = 0; i < bounds.size(); ++i)
  {
    this->HorizonBoxes[i] = bounds[i].boxAt(this->HorizonEnd);
  }
  const auto pairs = findOverlappingPairs(this->HorizonBoxes, method);
  this->Partners.assign(bounds.size(), {});
  this->Pairs.clear();
  this->Index.clear();
  this->Index.reserve(pairs.size());
  this->Heap = {};
  this->Grown.clear();
  for (const auto& [i, j] : pairs)
  {
    this->Index.emplace(key(i, j), static_cast<int>(this->Pairs.size()));
    this->Pairs.push_back({ i, j, 0.0, 0, true });
    this->Partners[static_cast<std::size_t>(i)].push_back(j);
    this->Partners[static_cast<std::size_t>(j)].push_back(i);
  }
  for (const auto& [i, j] : pairs)
  {
    this->schedule(i, j, now);
  }
  ++this->Stats.Rebuilds;
  this->Stats.HorizonPairs = pairs.size();
}

void SpaceTimeQueue::schedule(int i, int j, double now)
{
  const int p = this->pairIndex(i, j);
  if (p < 0)
  {
    return; // not a possible pair before the horizon
  }
  PairState& pair = this->Pairs[static_cast<std::size_t>(p)];
  pair.Time = SpaceTimeBound::earliestContact(this->bound(pair.I), this->bound(pair.J), now);
  ++pair.Serial;
  pair.Out = false;
  ++this->Stats.TimesComputed;
  if (std::isfinite(pair.Time))
  {
    this->Heap.push({ pair.Time, p, pair.Serial });
  }
}

std::vector<std::pair<int, int>> SpaceTimeQueue::popDue(double t)
{
  std::vector<std::pair<int, int>> due;
  while (!this->Heap.empty() && this->Heap.top().Time <= t)
  {
    const Entry e = this->Heap.top();
    this->Heap.pop();
    PairState& pair = this->Pairs[static_cast<std::size_t>(e.Pair)];
    if (pair.Out || pair.Serial != e.Serial)
    {
      continue; // stale: rescheduled (or handed out) since
    }
    pair.Out = true;
    due.emplace_back(pair.I, pair.J);
  }
  std::sort(due.begin(), due.end());
  this->Stats.Popped += due.size();
  return due;
}

double SpaceTimeQueue::nextTime()
{
  while (!this->Heap.empty())
  {
    const Entry& e = this->Heap.top();
    const PairState& pair = this->Pairs[static_cast<std::size_t>(e.Pair)];
    if (!pair.Out && pair.Serial == e.Serial)
    {
      return e.Time;
    }
    this->Heap.pop();
  }
  return std::numeric_limits<double>::infinity();
}

bool SpaceTimeQueue::update(int i, const SpaceTimeBound& bound, double now, bool impulse)
{
  ++this->Stats.BoundUpdates;
  this->Bounds[static_cast<std::size_t>(i)] = bound;
  if (!impulse)
  {
    return false; // a bound renewed from the same motion lies inside the old one
  }
  Aabb& box = this->HorizonBoxes[static_cast<std::size_t>(i)];
  const Aabb reach = bound.boxAt(this->HorizonEnd);
  const bool grown = !box.contains(reach);
  if (grown)
  {
    // The new bound leaves the horizon box: grow the box; settle() adds the pairs it now
    // overlaps (for all grown boxes at once).
    box.add(reach);
    ++this->Stats.Extensions;
    if (std::find(this->Grown.begin(), this->Grown.end(), i) == this->Grown.end())
    {
      this->Grown.push_back(i);
    }
  }
  for (int j : this->Partners[static_cast<std::size_t>(i)])
  {
    const int p = this->pairIndex(i, j);
    if (!this->Pairs[static_cast<std::size_t>(p)].Out)
    {
      this->schedule(i, j, now);
    }
  }
  return grown;
}

void SpaceTimeQueue::addPair(int i, int j, double now)
{
  if (i == j || this->pairIndex(i, j) >= 0)
  {
    return;
  }
  this->Index.emplace(key(i, j), static_cast<int>(this->Pairs.size()));
  this->Pairs.push_back({ std::min(i, j), std::max(i, j), 0.0, 0, true });
  this->Partners[static_cast<std::size_t>(i)].push_back(j);
  this->Partners[static_cast<std::size_t>(j)].push_back(i);
  ++this->Stats.HorizonPairs;
  this->schedule(i, j, now);
}

void SpaceTimeQueue::settle(double now, BroadPhase method)
{
  if (this->Grown.empty())
  {
    return;
  }
  if (this->Grown.size() <= 32)
  {
    // Few: one pass over the boxes for each.
    for (int i : this->Grown)
    {
      const Aabb& box = this->HorizonBoxes[static_cast<std::size_t>(i)];
      for (std::size_t j = 0; j < this->HorizonBoxes.size(); ++j)
      {
        if (box.overlaps(this->HorizonBoxes[j]))
        {
          this->addPair(i, static_cast<int>(j), now);
        }
      }
    }
  }
  else
  {
    // Many: one broad phase over all boxes, keeping the new pairs with a grown box.
    std::vector<char> grown(this->HorizonBoxes.size(), 0);
    for (int i : this->Grown)
    {
      grown[static_cast<std::size_t>(i)] = 1;
    }
    for (const auto& [i, j] : findOverlappingPairs(this->HorizonBoxes, method))
    {
      if (grown[static_cast<std::size_t>(i)] || grown[static_cast<std::size_t>(j)])
      {
        this->addPair(i, j, now);
      }
    }
  }
  this->Grown.clear();
}
} // namespace parallax
