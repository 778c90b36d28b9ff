// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSpaceTimeQueue.h"

#include <algorithm>
#include <cmath>
#include <functional>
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

double SpaceTimeBound::earliestContact(const SpaceTimeBound& a,
  const SpaceTimeBound& b,
  double now,
  double until)
{
  const auto ca = a.centerAt(now);
  const auto cb = b.centerAt(now);
  const double dx = cb[0] - ca[0];
  const double dy = cb[1] - ca[1];
  const double dz = cb[2] - ca[2];
  const double wx = b.Velocity[0] - a.Velocity[0];
  const double wy = b.Velocity[1] - a.Velocity[1];
  const double wz = b.Velocity[2] - a.Velocity[2];
  const double w = std::sqrt(wx * wx + wy * wy + wz * wz);
  // The radii's growth at now (sigma0) and its rate (2 alpha): R(now + u) = rho + sigma0 u +
  // alpha u^2.
  const double rho = a.radiusAt(now) + b.radiusAt(now);
  const double sigma0 = a.Speed + a.Acceleration * std::max(0.0, now - a.Time) + b.Speed +
                        b.Acceleration * std::max(0.0, now - b.Time);
  const double alpha = 0.5 * (a.Acceleration + b.Acceleration);
  double u = 0.0;
  for (int iteration = 0; iteration < 8; ++iteration)
  {
    const double ex = dx + wx * u;
    const double ey = dy + wy * u;
    const double ez = dz + wz * u;
    const double d = std::sqrt(ex * ex + ey * ey + ez * ez);
    const double r = rho + (sigma0 + alpha * u) * u;
    // The gap, shrunk a little for rounding in d and r.
    const double gap = d - r - 1e-12 * (d + r);
    if (gap <= 0.0)
    {
      break; // the bounds touch at u (at 0: now)
    }
    // Over [u, u + s] the gap shrinks by at most (w + sigma) s + alpha s^2 (sigma the radii's
    // growth at u): the positive root of alpha s^2 + (w + sigma) s = gap, without cancellation.
    const double sigma = w + sigma0 + 2.0 * alpha * u;
    if (sigma <= 0.0 && alpha <= 0.0)
    {
      return std::numeric_limits<double>::infinity();
    }
    const double s = 2.0 * gap / (sigma + std::sqrt(sigma * sigma + 4.0 * alpha * gap));
    if (!std::isfinite(s))
    {
      return std::numeric_limits<double>::infinity();
    }
    u += s;
    if (s <= 0.02 * u || now + u >= until)
    {
      break; // little left to gain
    }
  }
  if (u <= 0.0)
  {
    return now;
  }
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
  // The persistent sweep-and-prune list: the boxes sorted by their lower x.
  this->Sorted.clear();
  this->Sorted.reserve(bounds.size());
  this->MaxExtent = 0.0;
  for (std::size_t i = 0; i < bounds.size(); ++i)
  {
    const Aabb& box = this->HorizonBoxes[i];
    if (!box.empty())
    {
      this->Sorted.emplace_back(box.Min[0], static_cast<int>(i));
      this->MaxExtent = std::max(this->MaxExtent, box.Max[0] - box.Min[0]);
    }
  }
  std::sort(this->Sorted.begin(), this->Sorted.end());
  // The query width: four times the median x extent; wider boxes (and boxes that grow wider)
  // are also kept in the short list Wide, which every grown box tests directly.
  std::vector<double> widths;
  widths.reserve(this->Sorted.size());
  for (const auto& entry : this->Sorted)
  {
    const Aabb& box = this->HorizonBoxes[static_cast<std::size_t>(entry.second)];
    widths.push_back(box.Max[0] - box.Min[0]);
  }
  this->Width = this->MaxExtent;
  if (!widths.empty())
  {
    std::nth_element(widths.begin(),
      widths.begin() + static_cast<std::ptrdiff_t>(widths.size() / 2),
      widths.end());
    this->Width = std::min(this->MaxExtent, 4.0 * widths[widths.size() / 2]);
  }
  this->Wide.clear();
  this->IsWide.assign(bounds.size(), 0);
  for (const auto& entry : this->Sorted)
  {
    const Aabb& box = this->HorizonBoxes[static_cast<std::size_t>(entry.second)];
    if (box.Max[0] - box.Min[0] > this->Width)
    {
      this->Wide.push_back(entry.second);
      this->IsWide[static_cast<std::size_t>(entry.second)] = 1;
    }
  }
  this->Position.assign(bounds.size(), -1);
  for (std::size_t k = 0; k < this->Sorted.size(); ++k)
  {
    this->Position[static_cast<std::size_t>(this->Sorted[k].second)] = static_cast<int>(k);
  }
  // Cleared, not freed: the lists keep their capacity from horizon to horizon.
  this->Partners.resize(bounds.size());
  this->PartnerPairs.resize(bounds.size());
  for (std::size_t i = 0; i < bounds.size(); ++i)
  {
    this->Partners[i].clear();
    this->PartnerPairs[i].clear();
  }
  this->Pairs.clear();
  this->Index.clear();
  this->Index.reserve(pairs.size());
  this->Heap.clear();
  this->Grown.clear();
  for (const auto& [i, j] : pairs)
  {
    const int p = static_cast<int>(this->Pairs.size());
    this->Index.emplace(key(i, j), p);
    this->Pairs.push_back({ i, j, 0.0, 0, true });
    this->Partners[static_cast<std::size_t>(i)].push_back(j);
    this->Partners[static_cast<std::size_t>(j)].push_back(i);
    this->PartnerPairs[static_cast<std::size_t>(i)].push_back(p);
    this->PartnerPairs[static_cast<std::size_t>(j)].push_back(p);
  }
  this->Batch = true;
  for (std::size_t p = 0; p < this->Pairs.size(); ++p)
  {
    this->scheduleIndex(static_cast<int>(p), now);
  }
  this->Batch = false;
  std::make_heap(this->Heap.begin(), this->Heap.end(), std::greater<Entry>());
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
  this->scheduleIndex(p, now);
}

void SpaceTimeQueue::scheduleIndex(int p, double now)
{
  PairState& pair = this->Pairs[static_cast<std::size_t>(p)];
  // Precision beyond the horizon is not needed: the queue is rebuilt before then.
  pair.Time = SpaceTimeBound::earliestContact(
    this->bound(pair.I), this->bound(pair.J), now, this->HorizonEnd);
  ++pair.Serial;
  pair.Out = false;
  ++this->Stats.TimesComputed;
  if (std::isfinite(pair.Time))
  {
    this->Heap.push_back({ pair.Time, p, pair.Serial });
    if (!this->Batch)
    {
      std::push_heap(this->Heap.begin(), this->Heap.end(), std::greater<Entry>());
    }
  }
}

std::vector<std::pair<int, int>> SpaceTimeQueue::popDue(double t)
{
  std::vector<std::pair<int, int>> due;
  while (!this->Heap.empty() && this->Heap.front().Time <= t)
  {
    const Entry e = this->Heap.front();
    std::pop_heap(this->Heap.begin(), this->Heap.end(), std::greater<Entry>());
    this->Heap.pop_back();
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
    const Entry& e = this->Heap.front();
    const PairState& pair = this->Pairs[static_cast<std::size_t>(e.Pair)];
    if (!pair.Out && pair.Serial == e.Serial)
    {
      return e.Time;
    }
    std::pop_heap(this->Heap.begin(), this->Heap.end(), std::greater<Entry>());
    this->Heap.pop_back();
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
  for (int p : this->PartnerPairs[static_cast<std::size_t>(i)])
  {
    if (!this->Pairs[static_cast<std::size_t>(p)].Out)
    {
      this->scheduleIndex(p, now);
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
  const int p = static_cast<int>(this->Pairs.size());
  this->Index.emplace(key(i, j), p);
  this->Pairs.push_back({ std::min(i, j), std::max(i, j), 0.0, 0, true });
  this->Partners[static_cast<std::size_t>(i)].push_back(j);
  this->Partners[static_cast<std::size_t>(j)].push_back(i);
  this->PartnerPairs[static_cast<std::size_t>(i)].push_back(p);
  this->PartnerPairs[static_cast<std::size_t>(j)].push_back(p);
  ++this->Stats.HorizonPairs;
  this->scheduleIndex(p, now);
}

void SpaceTimeQueue::settle(double now, BroadPhase)
{
  // Incremental sweep and prune: a grown box moves left in the list sorted by lower x
  // (insertion sort: it only moves past the boxes it now starts before), and its partners
  // are the boxes whose lower x lies in [min x - Width, max x] that overlap it, and the wide
  // boxes (x extent over Width) that overlap it.
  for (int i : this->Grown)
  {
    const Aabb& box = this->HorizonBoxes[static_cast<std::size_t>(i)];
    this->MaxExtent = std::max(this->MaxExtent, box.Max[0] - box.Min[0]);
    if (box.Max[0] - box.Min[0] > this->Width && !this->IsWide[static_cast<std::size_t>(i)])
    {
      this->IsWide[static_cast<std::size_t>(i)] = 1;
      this->Wide.push_back(i);
    }
    int k = this->Position[static_cast<std::size_t>(i)];
    if (k < 0)
    {
      continue; // an empty box has no partners
    }
    this->Sorted[static_cast<std::size_t>(k)].first = box.Min[0];
    while (k > 0 && this->Sorted[static_cast<std::size_t>(k - 1)] >
                      this->Sorted[static_cast<std::size_t>(k)])
    {
      std::swap(
        this->Sorted[static_cast<std::size_t>(k - 1)], this->Sorted[static_cast<std::size_t>(k)]);
      this->Position[static_cast<std::size_t>(this->Sorted[static_cast<std::size_t>(k)].second)] =
        k;
      --k;
    }
    this->Position[static_cast<std::size_t>(i)] = k;
    const double from = box.Min[0] - this->Width;
    auto it = std::lower_bound(this->Sorted.begin(),
      this->Sorted.end(),
      std::make_pair(from, std::numeric_limits<int>::min()));
    for (; it != this->Sorted.end() && it->first <= box.Max[0]; ++it)
    {
      const int j = it->second;
      if (j != i && box.overlaps(this->HorizonBoxes[static_cast<std::size_t>(j)]))
      {
        this->addPair(i, j, now);
      }
    }
    for (int j : this->Wide)
    {
      if (j != i && box.overlaps(this->HorizonBoxes[static_cast<std::size_t>(j)]))
      {
        this->addPair(i, j, now);
      }
    }
  }
  this->Grown.clear();
}
} // namespace parallax
