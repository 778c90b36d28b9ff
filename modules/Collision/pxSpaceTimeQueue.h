// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSpaceTimeQueue_h
#define pxSpaceTimeQueue_h

#include "ParallaxCollisionModule.h"
#include "pxAabb.h"
#include "pxBroadPhase.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

namespace parallax
{
/**
 * Hubbard's space-time bound of a body: from time Time on, its centre is within
 * Speed (t - Time) + Acceleration (t - Time)^2 / 2 of the point Center + Velocity (t - Time)
 * (the motion at Velocity, |a| <= Acceleration, and Speed for an unknown direction of motion),
 * so every point of the body stays in the ball of radius
 * Radius + Speed (t - Time) + Acceleration (t - Time)^2 / 2 around that moving point: a
 * parabolic horn along the direction of motion (Hubbard 1995). Speed is 0 where the velocity
 * is known (the simulation); Velocity 0 and Speed |v| give the direction-free ball. The bound
 * holds until the body's velocity changes by anything but a bounded acceleration (an impulse,
 * a reflection at a wall, a drag): then the body needs a new bound. Rotation about the centre
 * does not move the ball.
 */
struct SpaceTimeBound
{
  std::array<double, 3> Center{ 0, 0, 0 };
  std::array<double, 3> Velocity{ 0, 0, 0 };
  double Radius = 0.0;
  double Speed = 0.0;
  double Acceleration = 0.0;
  double Time = 0.0;

  double radiusAt(double t) const
  {
    const double u = t > this->Time ? t - this->Time : 0.0;
    return this->Radius + this->Speed * u + 0.5 * this->Acceleration * u * u;
  }
  /** The centre of the ball at time t (>= Time). */
  std::array<double, 3> centerAt(double t) const
  {
    const double u = t > this->Time ? t - this->Time : 0.0;
    return { this->Center[0] + this->Velocity[0] * u,
      this->Center[1] + this->Velocity[1] * u,
      this->Center[2] + this->Velocity[2] * u };
  }
  /** The box of the balls over [Time, t] (it contains the body over that time). */
  Aabb boxAt(double t) const
  {
    Aabb box;
    box.add(this->Center);
    box.add(this->centerAt(t));
    box.inflate(this->radiusAt(t) * (1.0 + 1e-12) + 1e-300);
    return box;
  }
  /**
   * A time >= now before which the bounds of a and b cannot touch (now itself when they
   * already do; infinity when they never can), at most the smallest root of
   * |c_b(t) - c_a(t)| = R_a(t) + R_b(t). Without velocities that is the closed form of the
   * direction-free balls; with them, conservative advancement on the bound equation: at u
   * the gap g closes at most at |v_b - v_a| + R_a'(u) + R_b'(u) (growing linearly), so the
   * root of that quadratic is a safe advance; a few advances (each >= the direction-free
   * answer from that point) give a much later time for bodies that pass or move apart.
   * The advances stop once the time reaches until (where the caller needs no precision).
   */
  static double earliestContact(const SpaceTimeBound& a,
    const SpaceTimeBound& b,
    double now,
    double until = std::numeric_limits<double>::infinity());
};

/**
 * Time-critical detection after Hubbard (1995): a priority queue of the earliest possible
 * collision time of each pair, computed from the bodies' space-time bounds, so a pair is
 * examined only when its time has come, and only its two bodies' bounds are renewed then.
 *
 * Which pairs are in the queue: every body has a horizon box, the box of its bound over
 * [renewal, expiry(i)]; two bodies whose horizon boxes do not overlap cannot collide before the
 * earlier of their expiries, so only overlapping pairs are queued. rebuild() takes every body's
 * bound at once (one broad phase); with a stagger s > 0 the expiries are spread evenly over
 * [now + (1 - s) horizon, now + horizon], so that afterwards only a slice of the bodies expires
 * in any frame: the caller renews those with refresh() (popExpiring() hands them out in order),
 * which replaces the body's box by its new bound over [now, now + horizon], drops the pairs
 * whose boxes no longer overlap and adds the new ones; no frame pays a whole rebuild. A body
 * that does not move (no velocity, no acceleration bound) never expires.
 *
 * A body whose motion changes by an impulse gets a new bound by update(..., true): its pairs
 * are rescheduled from it, and if its new ball leaves its horizon box, the box grows to hold
 * it; settle() then adds the pairs of every grown or refreshed box with every box it now
 * overlaps, found in a persistent uniform grid of the horizon boxes (cells about the median box
 * size; a box over 64 cells is "wide" and tested directly), so after settle() the list of
 * possible partners is complete until the expiries.
 *
 * popDue(t) removes the pairs whose time is <= t; the caller examines them and schedules each
 * again (schedule()) once it has renewed their bounds. Stale heap entries (a pair rescheduled
 * or dropped since) are skipped, so every pair has one valid time. Pairs are found from the
 * partner lists (no hash map).
 */
class PARALLAXCOLLISION_EXPORT SpaceTimeQueue
{
public:
  struct Statistics
  {
    std::size_t Rebuilds = 0;      // horizon broad phases over all bodies
    std::size_t HorizonPairs = 0;  // pairs in the queue now
    std::size_t TimesComputed = 0; // earliestContact() evaluations
    std::size_t Popped = 0;        // pairs handed out by popDue()
    std::size_t BoundUpdates = 0;  // update() calls
    std::size_t Extensions = 0;    // horizon boxes grown after an impulse
    std::size_t Refreshes = 0;     // horizon boxes renewed one by one (refresh())
    std::size_t GridVisits = 0;    // grid entries looked at by settle()
    std::size_t Settled = 0;       // boxes settle() placed and queried
    std::size_t HeapSize = 0;      // queued times (with stale ones) after the last settle()
  };

  /** All bodies' bounds and horizon boxes at once; stagger in [0, 1) spreads the expiries. */
  void rebuild(const std::vector<SpaceTimeBound>& bounds,
    double now,
    double horizon,
    BroadPhase method,
    double stagger = 0.0);
  std::vector<std::pair<int, int>> popDue(double t);
  /** Computes and queues the pair's earliest possible contact from the current bounds. */
  void schedule(int i, int j, double now);
  /**
   * A new bound for body i; impulse: reschedule its queued pairs, growing its horizon box
   * (and adding pairs) when the new bound leaves it. Returns whether the box grew.
   */
  bool update(int i, const SpaceTimeBound& bound, double now, bool impulse);
  /**
   * A new bound and horizon box for body i over [now, now + horizon] (the rebuild's horizon;
   * at least until atLeastUntil, so rounding in now + horizon cannot end it early; shorten in
   * [0, 1) ends it after (1 - shorten) horizon instead, so bodies renewed together need not
   * expire together again): drops the pairs whose boxes no longer overlap, reschedules the
   * others; settle() adds the new ones.
   */
  void refresh(int i,
    const SpaceTimeBound& bound,
    double now,
    double atLeastUntil = 0.0,
    double shorten = 0.0);
  /** The next body whose horizon ends before t (removed from the expiry order), or -1. */
  int popExpiring(double t);
  /** Adds (and schedules) the pairs of the boxes grown or refreshed since the last call. */
  void settle(double now, BroadPhase method);

  const SpaceTimeBound& bound(int i) const { return this->Bounds[static_cast<std::size_t>(i)]; }
  std::size_t size() const { return this->Bounds.size(); }
  /** The earliest expiry of any body's horizon (infinity when none moves). */
  double horizonEnd();
  double expiry(int i) const { return this->End[static_cast<std::size_t>(i)]; }
  double horizon() const { return this->Horizon; }
  const Aabb& horizonBox(int i) const { return this->HorizonBoxes[static_cast<std::size_t>(i)]; }
  /** The earliest queued time (infinity when nothing is queued). */
  double nextTime();
  /** The bodies that share a queued or handed-out pair with i. */
  const std::vector<int>& partners(int i) const
  {
    return this->Partners[static_cast<std::size_t>(i)];
  }
  const Statistics& statistics() const { return this->Stats; }

private:
  struct Entry
  {
    double Time;
    int Pair;
    std::uint32_t Serial;
  };
  struct PairState
  {
    int I;
    int J;
    double Time;
    std::uint32_t Serial;
    bool Out;  // handed out by popDue, not scheduled again yet
    bool Dead; // dropped (its slot is free for a new pair)
  };
  struct Expiry
  {
    double End;
    int Body;
  };
  /** The order of the min-heap of late expiries (std::push_heap keeps the largest first). */
  struct EndsLater
  {
    bool operator()(const Expiry& a, const Expiry& b) const { return a.End > b.End; }
  };
  int pairIndex(int i, int j) const;
  void scheduleIndex(int p, double now);
  void addPair(int i, int j, double now);
  void removePair(int p);
  void setExpiry(int i, double end);
  void markGrown(int i);
  /** The cell range of a box (clamped to the grid); false for an empty box. */
  bool cellRange(const Aabb& box, std::array<int, 6>& range) const;
  std::size_t cellIndex(int x, int y, int z) const;
  void gridInsert(int i);
  void dropWide(int i);
  void compactHeap();

  std::vector<SpaceTimeBound> Bounds;
  std::vector<Aabb> HorizonBoxes;
  std::vector<double> End;     // per body: the end of its horizon box
  std::deque<Expiry> Expiries; // sorted on End, a FIFO (stale entries skipped)
  // Ends earlier than the FIFO's last (shortened horizons): a min-heap on End beside it, so an
  // out-of-order end costs O(log n), not a shift of the FIFO.
  std::vector<Expiry> LateExpiries;
  double Horizon = 0.0;
  std::vector<std::vector<int>> Partners;
  std::vector<std::vector<int>> PartnerPairs; // the pair index of each entry of Partners
  // The persistent uniform grid of the horizon boxes.
  std::array<double, 3> Origin{ 0, 0, 0 };
  double Cell = 1.0;
  std::array<int, 3> Dims{ 1, 1, 1 };
  /**
   * The cells in one flat array: a cell's count and first seven bodies in 32 bytes (a query
   * reads a cell with one load, no list to follow), more bodies in Spill (rare).
   */
  struct alignas(32) FlatCell
  {
    int Count = 0;
    std::array<int, 7> Items{};
  };
  std::vector<FlatCell> Cells;
  std::vector<std::vector<int>> Spill; // per cell: its bodies from the eighth on
  int& cellItem(std::size_t c, int k)
  {
    return k < 7 ? this->Cells[c].Items[static_cast<std::size_t>(k)]
                 : this->Spill[c][static_cast<std::size_t>(k - 7)];
  }
  void cellPush(std::size_t c, int body);
  /** Removes the k-th body of cell c (the last one takes its place). */
  void cellErase(std::size_t c, int k);
  /**
   * What a grid query reads of a body, in one cache line: its cells (Range[0] < 0: none), the
   * last query that saw it (duplicates across cells), and its horizon box rounded outwards to
   * floats (a conservative first test; the exact test on the doubles follows on a hit).
   */
  struct alignas(64) GridBody
  {
    std::array<int, 6> Range{ -1, -1, -1, -1, -1, -1 };
    int Seen = -1;
    std::array<float, 3> Lo{ 0, 0, 0 };
    std::array<float, 3> Hi{ 0, 0, 0 };
  };
  std::vector<GridBody> Grid;
  std::vector<int> Wide;    // boxes over 64 cells (not in the cells)
  std::vector<char> IsWide; // per body: in Wide
  std::vector<int> Grown;   // bodies whose horizon box changed since settle()
  std::vector<char> IsGrown;
  int Query = 0;
  std::vector<PairState> Pairs;
  std::vector<int> FreePairs;
  /** Whether a queued entry is out of date (its pair rescheduled, dropped or handed out). */
  bool stale(const Entry& e) const;
  /** The wheel slot of time t (floor((t - WheelOrigin) / SlotSeconds), monotone in t). */
  double slotOf(double t) const;
  void push(const Entry& e);
  /** The cursor to the next slot; entries of the overflow that come into range move in. */
  void advance();
  // A timing wheel of the pairs' times (a calendar queue): WheelSize buckets of SlotSeconds,
  // bucket (slot mod WheelSize) for the slots [Cursor, Cursor + WheelSize), later times in
  // Overflow; O(1) to queue a time, popDue() empties the buckets up to t's slot in order.
  // Stale entries stay until a pass meets them (or compactHeap()).
  static constexpr std::int64_t WheelSize = 512;
  std::vector<std::vector<Entry>> Wheel;
  std::vector<Entry> Overflow;
  double OverflowSlot = std::numeric_limits<double>::infinity(); // the earliest slot in it
  double WheelOrigin = 0.0;
  double SlotSeconds = 1.0 / 240.0;
  std::int64_t Cursor = 0;
  std::size_t Queued = 0; // entries in the wheel and the overflow (with stale ones)
  Statistics Stats;
};
} // namespace parallax

#endif
