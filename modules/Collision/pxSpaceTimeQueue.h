// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSpaceTimeQueue_h
#define pxSpaceTimeQueue_h

#include "ParallaxCollisionModule.h"
#include "pxAabb.h"
#include "pxBroadPhase.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace parallax
{
/**
 * Hubbard's space-time bound of a body: from time Time on, with its centre at Center moving
 * at most at Speed + Acceleration (t - Time) (|a| <= Acceleration), every point of the body
 * stays in the ball of radius Radius + Speed (t - Time) + Acceleration (t - Time)^2 / 2 around
 * Center. The bound holds until the body's speed changes by anything but a bounded
 * acceleration (an impulse, a drag): then the body needs a new bound. Rotation about the centre
 * does not move the ball; reflection at a wall does not change the speed.
 */
struct SpaceTimeBound
{
  std::array<double, 3> Center{ 0, 0, 0 };
  double Radius = 0.0;
  double Speed = 0.0;
  double Acceleration = 0.0;
  double Time = 0.0;

  double radiusAt(double t) const
  {
    const double u = t > this->Time ? t - this->Time : 0.0;
    return this->Radius + this->Speed * u + 0.5 * this->Acceleration * u * u;
  }
  /** The box of the ball at time t (it contains the body over [Time, t]). */
  Aabb boxAt(double t) const
  {
    Aabb box;
    box.add(this->Center);
    box.inflate(this->radiusAt(t) * (1.0 + 1e-12));
    return box;
  }
  /**
   * The earliest time >= now at which the balls of a and b can touch (now itself when they
   * already do; infinity when they never can): the smallest root of
   * |ca - cb| = Ra(t) + Rb(t), rounded down.
   */
  static double earliestContact(const SpaceTimeBound& a, const SpaceTimeBound& b, double now);
};

/**
 * Time-critical detection after Hubbard (1995): a priority queue of the earliest possible
 * collision time of each pair, computed from the bodies' space-time bounds, so a pair is
 * examined only when its time has come, and only its two bodies' bounds are renewed then.
 *
 * Which pairs are in the queue: rebuild() takes every body's bound over a horizon
 * [now, now + horizon] as a box and runs a broad phase on those boxes once; pairs whose boxes
 * do not overlap cannot collide before horizonEnd() (when the caller rebuilds again). A body
 * whose motion changes by an impulse gets a new bound by update(..., true): its pairs are
 * rescheduled from it, and if its new ball leaves its horizon box, the box grows to hold it;
 * settle() then adds the pairs of every grown box with every box it now overlaps (one pass
 * over the boxes per grown box, or one broad phase when many grew), so after settle() the
 * list of possible partners is complete until horizonEnd().
 *
 * popDue(t) removes the pairs whose time is <= t; the caller examines them and schedules each
 * again (schedule()) once it has renewed their bounds. Stale heap entries (a pair rescheduled
 * since) are skipped, so every pair has one valid time.
 */
class PARALLAXCOLLISION_EXPORT SpaceTimeQueue
{
public:
  struct Statistics
  {
    std::size_t Rebuilds = 0;      // horizon broad phases
    std::size_t HorizonPairs = 0;  // pairs in the queue after the last rebuild
    std::size_t TimesComputed = 0; // earliestContact() evaluations
    std::size_t Popped = 0;        // pairs handed out by popDue()
    std::size_t BoundUpdates = 0;  // update() calls
    std::size_t Extensions = 0;    // horizon boxes grown after an impulse
  };

  void rebuild(const std::vector<SpaceTimeBound>& bounds,
    double now,
    double horizon,
    BroadPhase method);
  std::vector<std::pair<int, int>> popDue(double t);
  /** Computes and queues the pair's earliest possible contact from the current bounds. */
  void schedule(int i, int j, double now);
  /**
   * A new bound for body i; impulse: reschedule its queued pairs, growing its horizon box
   * (and adding pairs) when the new bound leaves it. Returns whether the box grew.
   */
  bool update(int i, const SpaceTimeBound& bound, double now, bool impulse);
  /** Adds (and schedules) the pairs of the boxes grown since the last call. */
  void settle(double now, BroadPhase method);

  const SpaceTimeBound& bound(int i) const { return this->Bounds[static_cast<std::size_t>(i)]; }
  std::size_t size() const { return this->Bounds.size(); }
  double horizonEnd() const { return this->HorizonEnd; }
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
    bool operator>(const Entry& other) const { return this->Time > other.Time; }
  };
  struct PairState
  {
    int I;
    int J;
    double Time;
    std::uint32_t Serial;
    bool Out; // handed out by popDue, not scheduled again yet
  };
  int pairIndex(int i, int j) const;
  void addPair(int i, int j, double now);

  std::vector<SpaceTimeBound> Bounds;
  std::vector<Aabb> HorizonBoxes;
  std::vector<std::vector<int>> Partners;
  std::vector<int> Grown; // bodies whose horizon box grew since the last settle()
  std::vector<PairState> Pairs;
  std::unordered_map<std::uint64_t, int> Index;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> Heap;
  double HorizonEnd = 0.0;
  Statistics Stats;
};
} // namespace parallax

#endif
