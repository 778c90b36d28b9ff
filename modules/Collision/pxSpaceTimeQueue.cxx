// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSpaceTimeQueue.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace parallax
{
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

namespace
{
bool movesOf(const SpaceTimeBound& b)
{
  return b.Speed > 0.0 || b.Acceleration > 0.0 || b.Velocity[0] != 0.0 || b.Velocity[1] != 0.0 ||
         b.Velocity[2] != 0.0;
}

bool finiteBox(const Aabb& box)
{
  for (int k = 0; k < 3; ++k)
  {
    if (!std::isfinite(box.Min[k]) || !std::isfinite(box.Max[k]))
    {
      return false;
    }
  }
  return true;
}

/** The largest float <= x (-infinity below the float range). */
float floatBelow(double x)
{
  float f = static_cast<float>(x);
  if (double(f) > x)
  {
    f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  }
  return f;
}

/** The smallest float >= x (+infinity above the float range). */
float floatAbove(double x)
{
  float f = static_cast<float>(x);
  if (double(f) < x)
  {
    f = std::nextafter(f, std::numeric_limits<float>::infinity());
  }
  return f;
}

template<typename T>
void swapErase(std::vector<T>& list, std::size_t k)
{
  list[k] = list.back();
  list.pop_back();
}
} // namespace

int SpaceTimeQueue::pairIndex(int i, int j) const
{
  // Search the shorter partner list (a few entries).
  const auto& pi = this->Partners[static_cast<std::size_t>(i)];
  const auto& pj = this->Partners[static_cast<std::size_t>(j)];
  const bool first = pi.size() <= pj.size();
  const auto& list = first ? pi : pj;
  const int other = first ? j : i;
  for (std::size_t k = 0; k < list.size(); ++k)
  {
    if (list[k] == other)
    {
      return this->PartnerPairs[static_cast<std::size_t>(first ? i : j)][k];
    }
  }
  return -1;
}

void SpaceTimeQueue::rebuild(const std::vector<SpaceTimeBound>& bounds,
  double now,
  double horizon,
  BroadPhase method,
  double stagger)
{
  const std::size_t n = bounds.size();
  this->Bounds = bounds;
  this->Horizon = horizon;
  stagger = std::clamp(stagger, 0.0, 0.999);
  this->End.assign(n, std::numeric_limits<double>::infinity());
  this->HorizonBoxes.resize(n);
  this->Expiries.clear();
  this->LateExpiries.clear();
  std::size_t moving = 0;
  for (const SpaceTimeBound& b : bounds)
  {
    moving += movesOf(b);
  }
  // The k-th moving body expires at now + horizon (1 - stagger (m - 1 - k) / m): in index
  // order, so that the bodies renewed one after the other tend to be neighbours (memory).
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (movesOf(bounds[i]))
    {
      const std::size_t slot = k;
      ++k;
      const double fraction =
        moving > 0 ? 1.0 - stagger * double(moving - 1 - slot) / double(moving) : 1.0;
      this->End[i] = now + horizon * fraction;
      this->HorizonBoxes[i] = bounds[i].boxAt(this->End[i]);
      this->Expiries.push_back({ this->End[i], static_cast<int>(i) });
    }
    else
    {
      this->HorizonBoxes[i] = bounds[i].boxAt(now);
    }
  }
  // Pushed in index order with increasing ends: already sorted.
  const auto pairs = findOverlappingPairs(this->HorizonBoxes, method);

  // The grid: cells of the median box size over the boxes' extent, at most about 2 n cells.
  Aabb all;
  std::vector<double> sizes;
  sizes.reserve(n);
  for (const Aabb& box : this->HorizonBoxes)
  {
    if (!box.empty() && finiteBox(box))
    {
      all.add(box);
      sizes.push_back(
        std::max({ box.Max[0] - box.Min[0], box.Max[1] - box.Min[1], box.Max[2] - box.Min[2] }));
    }
  }
  this->Origin = { 0, 0, 0 };
  this->Cell = 1.0;
  this->Dims = { 1, 1, 1 };
  if (!sizes.empty())
  {
    std::nth_element(
      sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
    this->Origin = all.Min;
    const std::array<double, 3> extent{
      all.Max[0] - all.Min[0], all.Max[1] - all.Min[1], all.Max[2] - all.Min[2]
    };
    const double largest = std::max({ extent[0], extent[1], extent[2] });
    this->Cell = std::max(sizes[sizes.size() / 2], largest * 1e-6);
    if (!(this->Cell > 0.0))
    {
      this->Cell = 1.0;
    }
    const double most = 2.0 * double(n) + 8.0;
    for (;;)
    {
      double cells = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        this->Dims[static_cast<std::size_t>(a)] = static_cast<int>(
          std::clamp(std::floor(extent[static_cast<std::size_t>(a)] / this->Cell) + 1.0, 1.0, 1e6));
        cells *= this->Dims[static_cast<std::size_t>(a)];
      }
      if (cells <= most)
      {
        break;
      }
      this->Cell *= 1.25;
    }
  }
  const std::size_t cells = static_cast<std::size_t>(this->Dims[0]) *
                            static_cast<std::size_t>(this->Dims[1]) *
                            static_cast<std::size_t>(this->Dims[2]);
  this->Cells.assign(cells, FlatCell{});
  this->Spill.resize(cells);
  for (auto& spill : this->Spill)
  {
    spill.clear();
  }
  this->Grid.assign(n, GridBody{});
  this->Wide.clear();
  this->IsWide.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    this->gridInsert(static_cast<int>(i));
  }
  this->Query = 0;

  // Cleared, not freed: the lists keep their capacity from horizon to horizon.
  this->Partners.resize(n);
  this->PartnerPairs.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    this->Partners[i].clear();
    this->PartnerPairs[i].clear();
  }
  this->Pairs.clear();
  this->FreePairs.clear();
  for (auto& bucket : this->Wheel)
  {
    bucket.clear(); // keeps the capacity
  }
  this->Wheel.resize(WheelSize);
  this->Overflow.clear();
  this->OverflowSlot = std::numeric_limits<double>::infinity();
  this->Queued = 0;
  this->Cursor = 0;
  this->WheelOrigin = now;
  // Buckets of 1/128 of the horizon: the wheel spans four horizons.
  this->SlotSeconds = std::isfinite(horizon) && horizon > 0.0 ? horizon / 128.0 : 1.0 / 240.0;
  this->Grown.clear();
  this->IsGrown.assign(n, 0);
  for (const auto& [i, j] : pairs)
  {
    const int p = static_cast<int>(this->Pairs.size());
    this->Pairs.push_back({ std::min(i, j), std::max(i, j), 0.0, 0, true, false });
    this->Partners[static_cast<std::size_t>(i)].push_back(j);
    this->Partners[static_cast<std::size_t>(j)].push_back(i);
    this->PartnerPairs[static_cast<std::size_t>(i)].push_back(p);
    this->PartnerPairs[static_cast<std::size_t>(j)].push_back(p);
  }
  for (std::size_t p = 0; p < this->Pairs.size(); ++p)
  {
    this->scheduleIndex(static_cast<int>(p), now);
  }
  ++this->Stats.Rebuilds;
  this->Stats.HorizonPairs = pairs.size();
}

bool SpaceTimeQueue::cellRange(const Aabb& box, std::array<int, 6>& range) const
{
  for (std::size_t a = 0; a < 3; ++a)
  {
    const double top = double(this->Dims[a] - 1);
    const double lo = std::clamp(std::floor((box.Min[a] - this->Origin[a]) / this->Cell), 0.0, top);
    const double hi = std::clamp(std::floor((box.Max[a] - this->Origin[a]) / this->Cell), 0.0, top);
    range[2 * a] = static_cast<int>(lo);
    range[2 * a + 1] = static_cast<int>(hi);
  }
  return true;
}

std::size_t SpaceTimeQueue::cellIndex(int x, int y, int z) const
{
  return (static_cast<std::size_t>(z) * static_cast<std::size_t>(this->Dims[1]) +
           static_cast<std::size_t>(y)) *
           static_cast<std::size_t>(this->Dims[0]) +
         static_cast<std::size_t>(x);
}

void SpaceTimeQueue::gridInsert(int i)
{
  // The cells keep stale entries (a body that left a cell): a query drops an entry whose
  // body's range no longer holds the cell, so moving a box costs no search in its old cells.
  const std::size_t u = static_cast<std::size_t>(i);
  const std::array<int, 6> old = this->Grid[u].Range;
  const Aabb& box = this->HorizonBoxes[u];
  this->Grid[u].Range[0] = -1;
  if (box.empty())
  {
    this->dropWide(i);
    return; // no partners
  }
  std::array<int, 6> r{};
  const bool finite = finiteBox(box);
  if (finite)
  {
    this->cellRange(box, r);
  }
  const double count =
    finite ? double(r[1] - r[0] + 1) * double(r[3] - r[2] + 1) * double(r[5] - r[4] + 1) : 1e300;
  if (count > 64.0)
  {
    if (!this->IsWide[u])
    {
      this->IsWide[u] = 1;
      this->Wide.push_back(i);
    }
    return;
  }
  this->dropWide(i);
  for (int z = r[4]; z <= r[5]; ++z)
  {
    for (int y = r[2]; y <= r[3]; ++y)
    {
      for (int x = r[0]; x <= r[1]; ++x)
      {
        const bool before = old[0] >= 0 && old[0] <= x && x <= old[1] && old[2] <= y &&
                            y <= old[3] && old[4] <= z && z <= old[5];
        if (!before)
        {
          this->cellPush(this->cellIndex(x, y, z), i);
        }
      }
    }
  }
  GridBody& g = this->Grid[u];
  g.Range = r;
  for (std::size_t a = 0; a < 3; ++a)
  {
    g.Lo[a] = floatBelow(box.Min[a]);
    g.Hi[a] = floatAbove(box.Max[a]);
  }
}

void SpaceTimeQueue::cellPush(std::size_t c, int body)
{
  FlatCell& cell = this->Cells[c];
  if (cell.Count < 7)
  {
    cell.Items[static_cast<std::size_t>(cell.Count)] = body;
  }
  else
  {
    this->Spill[c].push_back(body);
  }
  ++cell.Count;
}

void SpaceTimeQueue::cellErase(std::size_t c, int k)
{
  FlatCell& cell = this->Cells[c];
  const int last = cell.Count - 1;
  this->cellItem(c, k) = this->cellItem(c, last);
  if (last >= 7)
  {
    this->Spill[c].pop_back();
  }
  --cell.Count;
}

void SpaceTimeQueue::dropWide(int i)
{
  const std::size_t u = static_cast<std::size_t>(i);
  if (this->IsWide[u])
  {
    this->IsWide[u] = 0;
    const auto it = std::find(this->Wide.begin(), this->Wide.end(), i);
    if (it != this->Wide.end())
    {
      swapErase(this->Wide, static_cast<std::size_t>(it - this->Wide.begin()));
    }
  }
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
  // Precision beyond the horizon is not needed: the boxes are renewed before then.
  const double until = std::min(
    this->End[static_cast<std::size_t>(pair.I)], this->End[static_cast<std::size_t>(pair.J)]);
  pair.Time = SpaceTimeBound::earliestContact(this->bound(pair.I), this->bound(pair.J), now, until);
  ++pair.Serial;
  pair.Out = false;
  ++this->Stats.TimesComputed;
  if (std::isfinite(pair.Time))
  {
    this->push({ pair.Time, p, pair.Serial });
    if (this->Queued > 4 * this->Pairs.size() + 1024)
    {
      this->compactHeap();
    }
  }
}

bool SpaceTimeQueue::stale(const Entry& e) const
{
  const PairState& pair = this->Pairs[static_cast<std::size_t>(e.Pair)];
  return pair.Out || pair.Dead || pair.Serial != e.Serial;
}

double SpaceTimeQueue::slotOf(double t) const
{
  // Monotone in t (a difference, a quotient and floor, each monotone in rounding): a later
  // slot holds only later times, so the wheel's order is exact.
  return std::floor((t - this->WheelOrigin) / this->SlotSeconds);
}

void SpaceTimeQueue::push(const Entry& e)
{
  if (this->Wheel.empty())
  {
    this->Wheel.resize(WheelSize);
  }
  ++this->Queued;
  const double slot = std::max(this->slotOf(e.Time), double(this->Cursor));
  if (!(slot < double(this->Cursor + WheelSize)))
  {
    this->Overflow.push_back(e);
    this->OverflowSlot = std::min(this->OverflowSlot, slot);
    return;
  }
  this->Wheel[static_cast<std::size_t>(static_cast<std::int64_t>(slot) & (WheelSize - 1))]
    .push_back(e);
}

void SpaceTimeQueue::advance()
{
  ++this->Cursor;
  if (double(this->Cursor + WheelSize / 2) > this->OverflowSlot)
  {
    // Entries far in the future come near: move those in the wheel's range into their
    // buckets (half a turn early, so the overflow is scanned at most every half turn).
    std::vector<Entry> later;
    later.swap(this->Overflow);
    this->OverflowSlot = std::numeric_limits<double>::infinity();
    for (const Entry& e : later)
    {
      --this->Queued;
      if (!this->stale(e))
      {
        this->push(e);
      }
    }
  }
}

void SpaceTimeQueue::compactHeap()
{
  // Drop the stale entries (pairs rescheduled, dropped or handed out since) in one pass.
  auto compact = [this](std::vector<Entry>& list)
  {
    std::size_t kept = 0;
    for (const Entry& e : list)
    {
      if (!this->stale(e))
      {
        list[kept++] = e;
      }
    }
    this->Queued -= list.size() - kept;
    list.resize(kept);
  };
  for (auto& bucket : this->Wheel)
  {
    compact(bucket);
  }
  compact(this->Overflow);
}

std::vector<std::pair<int, int>> SpaceTimeQueue::popDue(double t)
{
  std::vector<std::pair<int, int>> due;
  if (this->Wheel.empty())
  {
    return due; // nothing was ever queued
  }
  auto take = [&](std::vector<Entry>& bucket, bool all)
  {
    // all: every valid entry of the bucket is due (its slot is before t's); else test each.
    std::size_t kept = 0;
    for (const Entry& e : bucket)
    {
      if (this->stale(e))
      {
        continue; // stale: rescheduled, dropped or handed out since
      }
      if (all || e.Time <= t)
      {
        PairState& pair = this->Pairs[static_cast<std::size_t>(e.Pair)];
        pair.Out = true;
        due.emplace_back(pair.I, pair.J);
        continue;
      }
      bucket[kept++] = e;
    }
    this->Queued -= bucket.size() - kept;
    bucket.resize(kept);
  };
  const double target = this->slotOf(t);
  if (target >= double(this->Cursor + WheelSize))
  {
    // Beyond the wheel: test everything, then restart the wheel at t's slot.
    std::vector<Entry> rest;
    for (auto& bucket : this->Wheel)
    {
      take(bucket, false);
      rest.insert(rest.end(), bucket.begin(), bucket.end());
      this->Queued -= bucket.size();
      bucket.clear();
    }
    take(this->Overflow, false);
    rest.insert(rest.end(), this->Overflow.begin(), this->Overflow.end());
    this->Queued -= this->Overflow.size();
    this->Overflow.clear();
    this->OverflowSlot = std::numeric_limits<double>::infinity();
    this->Cursor = static_cast<std::int64_t>(std::min(target, 4e18));
    for (const Entry& e : rest)
    {
      this->push(e);
    }
  }
  else
  {
    while (double(this->Cursor) < target)
    {
      take(this->Wheel[static_cast<std::size_t>(this->Cursor & (WheelSize - 1))], true);
      this->advance();
    }
    take(this->Wheel[static_cast<std::size_t>(this->Cursor & (WheelSize - 1))], false);
  }
  std::sort(due.begin(), due.end());
  this->Stats.Popped += due.size();
  return due;
}

double SpaceTimeQueue::nextTime()
{
  // The first bucket with a valid entry holds the earliest time (slots are monotone).
  auto earliest = [this](std::vector<Entry>& bucket)
  {
    double best = std::numeric_limits<double>::infinity();
    std::size_t kept = 0;
    for (const Entry& e : bucket)
    {
      if (!this->stale(e))
      {
        best = std::min(best, e.Time);
        bucket[kept++] = e;
      }
    }
    this->Queued -= bucket.size() - kept;
    bucket.resize(kept);
    return best;
  };
  for (std::int64_t k = 0; k < WheelSize && !this->Wheel.empty(); ++k)
  {
    const double best =
      earliest(this->Wheel[static_cast<std::size_t>((this->Cursor + k) & (WheelSize - 1))]);
    if (best < std::numeric_limits<double>::infinity())
    {
      return best;
    }
  }
  return earliest(this->Overflow);
}

double SpaceTimeQueue::horizonEnd()
{
  auto valid = [this](const Expiry& e)
  { return this->End[static_cast<std::size_t>(e.Body)] == e.End; };
  // Stale entries (the body's horizon was renewed since) are dropped from both fronts.
  while (!this->Expiries.empty() && !valid(this->Expiries.front()))
  {
    this->Expiries.pop_front();
  }
  while (!this->LateExpiries.empty() && !valid(this->LateExpiries.front()))
  {
    std::pop_heap(this->LateExpiries.begin(), this->LateExpiries.end(), EndsLater());
    this->LateExpiries.pop_back();
  }
  double end = std::numeric_limits<double>::infinity();
  if (!this->Expiries.empty())
  {
    end = this->Expiries.front().End;
  }
  if (!this->LateExpiries.empty())
  {
    end = std::min(end, this->LateExpiries.front().End);
  }
  return end;
}

int SpaceTimeQueue::popExpiring(double t)
{
  const double end = this->horizonEnd();
  if (!(end < t))
  {
    return -1;
  }
  if (!this->Expiries.empty() && this->Expiries.front().End == end)
  {
    const int body = this->Expiries.front().Body;
    this->Expiries.pop_front();
    return body;
  }
  const int body = this->LateExpiries.front().Body;
  std::pop_heap(this->LateExpiries.begin(), this->LateExpiries.end(), EndsLater());
  this->LateExpiries.pop_back();
  return body;
}

void SpaceTimeQueue::setExpiry(int i, double end)
{
  this->End[static_cast<std::size_t>(i)] = end;
  if (std::isfinite(end))
  {
    // New ends are now + horizon with now non-decreasing: nearly always the latest, an
    // append; otherwise (a shortened horizon) into the heap of late ends.
    if (this->Expiries.empty() || !(end < this->Expiries.back().End))
    {
      this->Expiries.push_back({ end, i });
    }
    else
    {
      this->LateExpiries.push_back({ end, i });
      std::push_heap(this->LateExpiries.begin(), this->LateExpiries.end(), EndsLater());
    }
  }
}

void SpaceTimeQueue::markGrown(int i)
{
  if (!this->IsGrown[static_cast<std::size_t>(i)])
  {
    this->IsGrown[static_cast<std::size_t>(i)] = 1;
    this->Grown.push_back(i);
  }
}

bool SpaceTimeQueue::update(int i, const SpaceTimeBound& bound, double now, bool impulse)
{
  ++this->Stats.BoundUpdates;
  const std::size_t u = static_cast<std::size_t>(i);
  this->Bounds[u] = bound;
  if (!impulse)
  {
    return false; // a bound renewed from the same motion lies inside the old one
  }
  const bool moves = movesOf(bound);
  if (moves && !std::isfinite(this->End[u]))
  {
    this->setExpiry(i, now + this->Horizon); // a body at rest starts to move
  }
  Aabb& box = this->HorizonBoxes[u];
  const Aabb reach = moves ? bound.boxAt(this->End[u]) : bound.boxAt(now);
  const bool grown = !box.contains(reach);
  if (grown)
  {
    // The new bound leaves the horizon box: grow the box; settle() adds the pairs it now
    // overlaps (for all grown boxes at once).
    box.add(reach);
    ++this->Stats.Extensions;
    this->markGrown(i);
  }
  for (int p : this->PartnerPairs[u])
  {
    if (!this->Pairs[static_cast<std::size_t>(p)].Out)
    {
      this->scheduleIndex(p, now);
    }
  }
  return grown;
}

void SpaceTimeQueue::refresh(int i,
  const SpaceTimeBound& bound,
  double now,
  double atLeastUntil,
  double shorten)
{
  const std::size_t u = static_cast<std::size_t>(i);
  ++this->Stats.Refreshes;
  this->Bounds[u] = bound;
  if (movesOf(bound))
  {
    this->setExpiry(i, std::max(now + this->Horizon * (1.0 - shorten), atLeastUntil));
    this->HorizonBoxes[u] = bound.boxAt(this->End[u]);
  }
  else
  {
    this->setExpiry(i, std::numeric_limits<double>::infinity());
    this->HorizonBoxes[u] = bound.boxAt(now);
  }
  const Aabb& box = this->HorizonBoxes[u];
  // Backwards: removePair swaps the list's last entry (already visited) into place k.
  for (std::size_t k = this->Partners[u].size(); k-- > 0;)
  {
    const int p = this->PartnerPairs[u][k];
    const int j = this->Partners[u][k];
    if (this->Pairs[static_cast<std::size_t>(p)].Out)
    {
      continue; // being examined: the caller schedules it again
    }
    if (!box.overlaps(this->HorizonBoxes[static_cast<std::size_t>(j)]))
    {
      this->removePair(p);
    }
    // A kept pair keeps its time: the old bound still holds (a bound renewed from the same
    // motion lies inside it), so that time is still a lower bound.
  }
  this->markGrown(i);
}

void SpaceTimeQueue::addPair(int i, int j, double now)
{
  if (i == j || this->pairIndex(i, j) >= 0)
  {
    return;
  }
  int p;
  if (!this->FreePairs.empty())
  {
    p = this->FreePairs.back();
    this->FreePairs.pop_back();
    PairState& pair = this->Pairs[static_cast<std::size_t>(p)];
    pair.I = std::min(i, j);
    pair.J = std::max(i, j);
    pair.Out = true;
    pair.Dead = false;
  }
  else
  {
    p = static_cast<int>(this->Pairs.size());
    this->Pairs.push_back({ std::min(i, j), std::max(i, j), 0.0, 0, true, false });
  }
  this->Partners[static_cast<std::size_t>(i)].push_back(j);
  this->Partners[static_cast<std::size_t>(j)].push_back(i);
  this->PartnerPairs[static_cast<std::size_t>(i)].push_back(p);
  this->PartnerPairs[static_cast<std::size_t>(j)].push_back(p);
  ++this->Stats.HorizonPairs;
  this->scheduleIndex(p, now);
}

void SpaceTimeQueue::removePair(int p)
{
  PairState& pair = this->Pairs[static_cast<std::size_t>(p)];
  for (const auto& [a, b] : { std::make_pair(pair.I, pair.J), std::make_pair(pair.J, pair.I) })
  {
    auto& list = this->Partners[static_cast<std::size_t>(a)];
    auto& indices = this->PartnerPairs[static_cast<std::size_t>(a)];
    for (std::size_t k = 0; k < list.size(); ++k)
    {
      if (list[k] == b)
      {
        swapErase(list, k);
        swapErase(indices, k);
        break;
      }
    }
  }
  pair.Dead = true;
  pair.Out = false;
  ++pair.Serial;
  this->FreePairs.push_back(p);
  --this->Stats.HorizonPairs;
}

void SpaceTimeQueue::settle(double now, BroadPhase)
{
  // The grown or renewed boxes move to their new cells; their partners are the bodies in
  // those cells (each tested once: Seen) and the wide boxes that overlap them.
  std::vector<int> grown;
  grown.swap(this->Grown);
  // In body order: neighbouring bodies (the generated scene's lattice order) share cells, so
  // consecutive queries find their cells and entries in the cache.
  std::sort(grown.begin(), grown.end());
  for (int i : grown)
  {
    const std::size_t u = static_cast<std::size_t>(i);
    this->IsGrown[u] = 0;
    ++this->Stats.Settled;
    this->gridInsert(i);
    const Aabb& box = this->HorizonBoxes[u];
    if (box.empty())
    {
      continue;
    }
    if (this->IsWide[u])
    {
      for (std::size_t j = 0; j < this->HorizonBoxes.size(); ++j)
      {
        if (j != u && box.overlaps(this->HorizonBoxes[j]))
        {
          this->addPair(i, static_cast<int>(j), now);
        }
      }
      continue;
    }
    const int query = ++this->Query;
    // Its present partners are pairs already: marked seen, the query skips them (no box test,
    // no search of the partner lists).
    for (int j : this->Partners[u])
    {
      this->Grid[static_cast<std::size_t>(j)].Seen = query;
    }
    this->Grid[u].Seen = query; // and itself
    const std::array<int, 6> r = this->Grid[u].Range;
    const GridBody& gi = this->Grid[u];
    for (int z = r[4]; z <= r[5]; ++z)
    {
      for (int y = r[2]; y <= r[3]; ++y)
      {
        for (int x = r[0]; x <= r[1]; ++x)
        {
          const std::size_t cell = this->cellIndex(x, y, z);
          for (int k = 0; k < this->Cells[cell].Count;)
          {
            const int j = this->cellItem(cell, k);
            GridBody& gj = this->Grid[static_cast<std::size_t>(j)];
            const std::array<int, 6>& rj = gj.Range;
            // lo <= c <= hi as one unsigned comparison (a range of -1 holds no cell); the
            // conditions are combined without branches.
            auto within = [](int c, int lo, int hi)
            { return unsigned(c - lo) <= unsigned(hi - lo); };
            if (!(within(x, rj[0], rj[1]) & within(y, rj[2], rj[3]) & within(z, rj[4], rj[5])))
            {
              this->cellErase(cell, k); // stale: j left this cell
              continue;
            }
            ++k;
            ++this->Stats.GridVisits;
            if (gj.Seen == query)
            {
              continue; // itself, a partner, or seen in another cell
            }
            gj.Seen = query;
            // The float boxes first (from this line alone), then the exact test. A body still
            // waiting in this settle may have an older float box: test it exactly.
            const bool maybe =
              this->IsGrown[static_cast<std::size_t>(j)] |
              ((gi.Lo[0] <= gj.Hi[0]) & (gj.Lo[0] <= gi.Hi[0]) & (gi.Lo[1] <= gj.Hi[1]) &
                (gj.Lo[1] <= gi.Hi[1]) & (gi.Lo[2] <= gj.Hi[2]) & (gj.Lo[2] <= gi.Hi[2]));
            if (maybe && box.overlaps(this->HorizonBoxes[static_cast<std::size_t>(j)]))
            {
              this->addPair(i, j, now);
            }
          }
        }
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
  grown.clear();
  this->Grown.swap(grown); // keeps the capacity
  this->Stats.HeapSize = this->Queued;
}
} // namespace parallax
