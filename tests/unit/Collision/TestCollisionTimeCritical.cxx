// SPDX-License-Identifier: GPL-3.0-or-later
// Hubbard's time-critical detection: the earliest possible collision times of the space-time
// bounds (analytic), the priority queue, and the scheduled simulation against exhaustive
// checking of every pair on random scenes.
#include "pxCollisionSimulation.h"
#include "pxNarrowPhase.h"
#include "pxSpaceTimeQueue.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <random>

using namespace parallax;

namespace
{
SpaceTimeBound bound(double x, double r, double speed, double acc, double time = 0.0)
{
  SpaceTimeBound b;
  b.Center = { x, 0, 0 };
  b.Radius = r;
  b.Speed = speed;
  b.Acceleration = acc;
  b.Time = time;
  return b;
}

std::size_t collidingPairs(const std::vector<RigidBody>& bodies)
{
  std::size_t count = 0;
  for (std::size_t i = 0; i < bodies.size(); ++i)
  {
    for (std::size_t j = i + 1; j < bodies.size(); ++j)
    {
      count += collide(*bodies[i].Mesh, bodies[i].Where, *bodies[j].Mesh, bodies[j].Where).Collide;
    }
  }
  return count;
}
} // namespace

TEST(SpaceTimeQueue, EarliestContactSolvesTheBoundEquation)
{
  // Constant speeds: the gap 10 - 2 closes at 2 + 1 per second.
  EXPECT_NEAR(
    SpaceTimeBound::earliestContact(bound(0, 1, 2, 0), bound(10, 1, 1, 0), 0.0), 8.0 / 3.0, 1e-8);
  // With accelerations 2 + 2: 2 u^2 + 3 u = 8, u = (-3 + sqrt(73)) / 4.
  const double u = (-3.0 + std::sqrt(73.0)) / 4.0;
  const double t = SpaceTimeBound::earliestContact(bound(0, 1, 2, 2), bound(10, 1, 1, 2), 0.0);
  EXPECT_NEAR(t, u, 1e-8);
  EXPECT_LE(t, u); // rounded down: never later than the true root
  // Bounds anchored earlier have grown: at now = 1 the first ball has radius 1 + 2 + 1 = 4
  // and speed 2 + 2 = 4; the second (anchored at 1) radius 1 and speed 1.
  const double t2 =
    SpaceTimeBound::earliestContact(bound(0, 1, 2, 2, 0.0), bound(10, 1, 1, 2, 1.0), 1.0);
  const double u2 = (-5.0 + std::sqrt(25.0 + 4.0 * 2.0 * 5.0)) / 4.0; // 2u^2 + 5u = 5
  EXPECT_NEAR(t2, 1.0 + u2, 1e-8);
  // Touching now, and never (both at rest).
  EXPECT_EQ(SpaceTimeBound::earliestContact(bound(0, 1, 0, 0), bound(2, 1, 0, 0), 3.0), 3.0);
  EXPECT_EQ(SpaceTimeBound::earliestContact(bound(0, 1, 0, 0), bound(5, 1, 0, 0), 0.0),
    std::numeric_limits<double>::infinity());
}

TEST(SpaceTimeQueue, DirectionOfMotionDelaysPassingPairs)
{
  auto moving = [](std::array<double, 3> c, std::array<double, 3> v, double acc)
  {
    SpaceTimeBound b;
    b.Center = c;
    b.Velocity = v;
    b.Radius = 1.0;
    b.Acceleration = acc;
    return b;
  };
  // Head on at 1 + 1: the gap 8 closes in 4 s (rounded down).
  const double head = SpaceTimeBound::earliestContact(
    moving({ 0, 0, 0 }, { 1, 0, 0 }, 0), moving({ 10, 0, 0 }, { -1, 0, 0 }, 0), 0.0);
  EXPECT_NEAR(head, 4.0, 1e-8);
  EXPECT_LE(head, 4.0);
  // Side by side at the same velocity: never (a direction-free ball of speed 1 says 1.5 s).
  EXPECT_EQ(SpaceTimeBound::earliestContact(
              moving({ 0, 0, 0 }, { 1, 0, 0 }, 0), moving({ 0, 5, 0 }, { 1, 0, 0 }, 0), 0.0),
    std::numeric_limits<double>::infinity());
  // Passing 3 apart (radii 1 + 1): they never touch; the direction-free balls would meet at
  // (sqrt(109) - 2) / 2 = 4.22 s. The horns' time is past the closest approach (5 s).
  const double pass = SpaceTimeBound::earliestContact(
    moving({ 0, 0, 0 }, { 1, 0, 0 }, 0), moving({ 10, 3, 0 }, { -1, 0, 0 }, 0), 0.0);
  EXPECT_GT(pass, 5.0);
  // Never later than the first touch of the bound equation, on random pairs with
  // accelerations (a dense scan of |c_b(t) - c_a(t)| - R_a(t) - R_b(t) finds the first root).
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  int touching = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const SpaceTimeBound a = moving({ u(random), u(random), u(random) },
      { u(random), u(random), u(random) },
      0.4 * std::abs(u(random)));
    const SpaceTimeBound b = moving({ u(random) + 12, u(random), u(random) },
      { u(random), u(random), u(random) },
      0.4 * std::abs(u(random)));
    const double t = SpaceTimeBound::earliestContact(a, b, 0.0);
    double first = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 20000; ++k)
    {
      const double tk = k * 5e-4;
      const auto ca = a.centerAt(tk);
      const auto cb = b.centerAt(tk);
      const double d =
        std::sqrt((cb[0] - ca[0]) * (cb[0] - ca[0]) + (cb[1] - ca[1]) * (cb[1] - ca[1]) +
                  (cb[2] - ca[2]) * (cb[2] - ca[2]));
      if (d <= a.radiusAt(tk) + b.radiusAt(tk))
      {
        first = tk;
        break;
      }
    }
    if (std::isfinite(first))
    {
      ++touching;
      ASSERT_LE(t, first) << "trial " << trial;
    }
  }
  EXPECT_GT(touching, 50); // the check saw enough pairs that do touch
}

TEST(SpaceTimeQueue, BoundContainsEveryMotionWithBoundedAcceleration)
{
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial)
  {
    std::array<double, 3> c{ 0, 0, 0 };
    std::array<double, 3> v{ normal(random), normal(random), normal(random) };
    const double A = 3.0;
    SpaceTimeBound b;
    b.Radius = 0.5;
    b.Speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    b.Acceleration = A;
    const double dt = 0.01;
    for (int k = 1; k <= 200; ++k)
    {
      std::array<double, 3> a{ normal(random), normal(random), normal(random) };
      const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      for (int i = 0; i < 3; ++i)
      {
        a[i] *= A / l; // |a| = A, the worst case
        c[i] += v[i] * dt + 0.5 * a[i] * dt * dt;
        v[i] += a[i] * dt;
      }
      const double r = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) + 0.5;
      ASSERT_LE(r, b.radiusAt(k * dt) * (1 + 1e-12)) << "trial " << trial << " step " << k;
    }
  }
}

TEST(SpaceTimeQueue, PairsComeDueInTimeOrder)
{
  // Three bodies on the x axis, moving at 1: gaps 3 (0-1) and 8 (1-2); 0-2 never within the
  // horizon of 3 s (their horizon boxes do not overlap).
  std::vector<SpaceTimeBound> bounds{ bound(0, 1, 1, 0), bound(5, 1, 1, 0), bound(15, 1, 1, 0) };
  SpaceTimeQueue queue;
  queue.rebuild(bounds, 0.0, 3.0, BroadPhase::SweepAndPrune);
  EXPECT_EQ(queue.statistics().HorizonPairs, 1U); // 0-1 only: 1-2 needs 4 s
  EXPECT_NEAR(queue.nextTime(), 1.5, 1e-8);
  EXPECT_TRUE(queue.popDue(1.4).empty());
  const auto due = queue.popDue(1.6);
  ASSERT_EQ(due.size(), 1U);
  EXPECT_EQ(due[0], std::make_pair(0, 1));
  EXPECT_EQ(queue.nextTime(), std::numeric_limits<double>::infinity()); // handed out
  // Renewed bounds at 1.6 (body 0 moved 1.6 towards 1, which stood still): gap 1.4 at speed 1.
  queue.update(0, bound(1.6, 1, 1, 0, 1.6), 1.6, false);
  queue.update(1, bound(5, 1, 0, 0, 1.6), 1.6, false);
  queue.schedule(0, 1, 1.6);
  EXPECT_NEAR(queue.nextTime(), 3.0, 1e-8);
  // An impulse that stays inside the horizon box reschedules at once ...
  EXPECT_FALSE(queue.update(0, bound(1.6, 1, 0.1, 0, 1.6), 1.6, true));
  EXPECT_NEAR(queue.nextTime(), 1.6 + 1.4 / 0.1, 1e-6); // the entry at 3.0 is stale now
  // ... one that leaves it grows the box, and the pair with body 2 joins the queue.
  EXPECT_TRUE(queue.update(0, bound(1.6, 1, 50.0, 0, 1.6), 1.6, true));
  queue.settle(1.6, BroadPhase::SweepAndPrune);
  EXPECT_EQ(queue.statistics().HorizonPairs, 2U);
  EXPECT_EQ(queue.partners(0).size(), 2U);
  EXPECT_NEAR(queue.nextTime(), 1.6 + 1.4 / 50.0, 1e-6); // 0-1 first; 0-2 at 1.6 + 9.8 / 51
}

TEST(SpaceTimeQueue, TimingWheelHandsOutExactlyTheDueTimes)
{
  // The queue's timing wheel against a reference list: every queued pair's time computed
  // independently (earliestContact on the same bounds), the due pairs of each step chosen by
  // brute force. Steps of about 0.1 s (several slots) for 40 s with one jump of 30 s (beyond
  // the wheel's span of four horizons), and a third of the due pairs rescheduled with slow
  // bounds, whose times lie up to minutes ahead (the overflow, moved into the wheel as the
  // cursor comes near).
  std::mt19937 random(11);
  std::uniform_real_distribution<double> where(0.0, 20.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = 200;
  std::vector<SpaceTimeBound> bounds(n);
  for (int i = 0; i < n; ++i)
  {
    SpaceTimeBound& b = bounds[i];
    b.Center = { where(random), where(random), where(random) };
    b.Velocity = { 2.0 * unit(random), 2.0 * unit(random), 2.0 * unit(random) };
    b.Radius = 0.5 + 0.25 * (i % 3);
    b.Acceleration = 0.5;
  }
  SpaceTimeQueue queue;
  queue.rebuild(bounds, 0.0, 2.0, BroadPhase::Grid, 0.0);
  auto reference = [&](int i, int j, double now)
  {
    return SpaceTimeBound::earliestContact(
      queue.bound(i), queue.bound(j), now, std::min(queue.expiry(i), queue.expiry(j)));
  };
  std::map<std::pair<int, int>, double> queued;
  for (int i = 0; i < n; ++i)
  {
    for (int j : queue.partners(i))
    {
      const double t = reference(std::min(i, j), std::max(i, j), 0.0);
      if (i < j && std::isfinite(t))
      {
        queued[{ i, j }] = t;
      }
    }
  }
  ASSERT_GT(queued.size(), 50U);
  double now = 0.0;
  std::size_t handedOut = 0;
  std::size_t far = 0;
  for (int step = 0; step < 400; ++step)
  {
    const double t = now + (step == 200 ? 30.0 : 0.1 * (1.0 + 0.5 * unit(random)));
    double earliest = std::numeric_limits<double>::infinity();
    for (const auto& [pair, time] : queued)
    {
      earliest = std::min(earliest, time);
    }
    ASSERT_EQ(queue.nextTime(), earliest) << "step " << step;
    std::vector<std::pair<int, int>> expected;
    for (auto it = queued.begin(); it != queued.end();)
    {
      if (it->second <= t)
      {
        expected.push_back(it->first);
        it = queued.erase(it);
      }
      else
      {
        ++it;
      }
    }
    const auto due = queue.popDue(t);
    ASSERT_EQ(due, expected) << "step " << step;
    handedOut += due.size();
    for (std::size_t k = 0; k < due.size(); k += 3)
    {
      const auto [i, j] = due[k];
      SpaceTimeBound b = queue.bound(i);
      b.Center = b.centerAt(t);
      b.Time = t;
      const double slow = k % 2 ? 1.0 : 0.01;
      b.Velocity = { slow * unit(random), slow * unit(random), slow * unit(random) };
      b.Acceleration = k % 2 ? 0.5 : 0.0;
      queue.update(i, b, t, false);
      queue.schedule(i, j, t);
      const double time = reference(i, j, t);
      if (std::isfinite(time))
      {
        queued[{ i, j }] = time;
        far += time > t + 8.0;
      }
    }
    now = t;
  }
  EXPECT_GT(handedOut, 100U);
  EXPECT_GT(far, 5U); // the overflow was used
}

TEST(SpaceTimeQueue, ExpiriesComeOutInTimeOrder)
{
  // The expiry order is a FIFO (ends are now + horizon with now non-decreasing); an end that
  // is earlier than the last one queued goes to its sorted place. Staggered ends 2/3, 5/6 and
  // 1 of a horizon of 1; body 0 renewed from -0.5 ends at 0.5, before the others.
  std::vector<SpaceTimeBound> bounds{ bound(0, 1, 1, 0), bound(50, 1, 1, 0), bound(100, 1, 1, 0) };
  SpaceTimeQueue queue;
  queue.rebuild(bounds, 0.0, 1.0, BroadPhase::Grid, 0.5);
  EXPECT_NEAR(queue.horizonEnd(), 2.0 / 3.0, 1e-12);
  EXPECT_EQ(queue.popExpiring(0.5), -1);
  EXPECT_EQ(queue.popExpiring(0.7), 0);
  queue.refresh(0, bound(0, 1, 1, 0, -0.5), -0.5);
  EXPECT_NEAR(queue.expiry(0), 0.5, 1e-12);
  EXPECT_NEAR(queue.horizonEnd(), 0.5, 1e-12);
  std::vector<int> order;
  for (int i = queue.popExpiring(0.95); i >= 0; i = queue.popExpiring(0.95))
  {
    order.push_back(i);
  }
  EXPECT_EQ(order, (std::vector<int>{ 0, 1 }));
  EXPECT_NEAR(queue.horizonEnd(), 1.0, 1e-12);
}

TEST(SpaceTimeQueue, ShortenedHorizonsComeOutInTimeOrder)
{
  // Renewals with shortened horizons (ends earlier than the FIFO's last go to the heap beside
  // it) and, as under KeepBudget, steps that renew at most a few bodies and then end before the
  // first horizon not renewed. Every popped end must be the earliest of all bodies' ends at
  // that moment (brute force over expiry()), the pops come in time order, and no horizon has
  // ended before the step's end.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> where(0.0, 20.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 200;
  std::vector<SpaceTimeBound> bounds(n);
  for (int i = 0; i < n; ++i)
  {
    bounds[i] = bound(where(random), 1.0, 0.5, 1.0);
    bounds[i].Center[1] = where(random);
  }
  SpaceTimeQueue queue;
  const double horizon = 0.3;
  queue.rebuild(bounds, 0.0, horizon, BroadPhase::Grid, 0.9);
  double t = 0.0;
  double last = -1.0;
  double latest = horizon; // the latest end queued (the rebuild's last)
  std::size_t late = 0;
  for (int step = 0; step < 400; ++step)
  {
    double t1 = t + 1.0 / 60.0;
    const std::size_t most = step % 3 == 0 ? 5 : 1000;
    std::size_t renewed = 0;
    for (;;)
    {
      if (renewed >= most)
      {
        t1 = std::min(t1, queue.horizonEnd()); // the step ends before the next end
        break;
      }
      double earliest = std::numeric_limits<double>::infinity();
      for (int k = 0; k < n; ++k)
      {
        earliest = std::min(earliest, queue.expiry(k));
      }
      ASSERT_EQ(queue.horizonEnd(), earliest) << "step " << step;
      const int i = queue.popExpiring(t1);
      if (i < 0)
      {
        break;
      }
      ASSERT_EQ(queue.expiry(i), earliest) << "step " << step;
      ASSERT_GE(earliest, last);
      last = earliest;
      const double shorten = 0.25 * unit(random);
      SpaceTimeBound b = queue.bound(i);
      b.Center = b.centerAt(t);
      b.Time = t;
      queue.refresh(i, b, t, t1, shorten);
      EXPECT_NEAR(queue.expiry(i), std::max(t + horizon * (1.0 - shorten), t1), 1e-12);
      late += queue.expiry(i) < latest; // out of the FIFO's order: into the heap
      latest = std::max(latest, queue.expiry(i));
      ++renewed;
    }
    queue.settle(t, BroadPhase::Grid);
    ASSERT_GE(queue.horizonEnd(), t1) << "step " << step;
    t = t1;
  }
  EXPECT_GT(late, 100U); // the heap of late ends was used
  EXPECT_GT(t, 2.0);     // the capped steps still moved on
}

TEST(SpaceTimeQueue, StaggeredRenewalsKeepEveryOverlappingPair)
{
  // Random moving bounds; a staggered rebuild, then over many steps every body whose horizon
  // ends is renewed alone (new bound from its motion at that time, a few with impulses). After
  // each settle() the queued pairs must be exactly the pairs whose horizon boxes overlap
  // (brute force over all pairs), and no body's horizon may have ended.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> where(0.0, 30.0);
  std::uniform_real_distribution<double> velocity(-3.0, 3.0);
  const int n = 300;
  std::vector<std::array<double, 3>> centre(n);
  std::vector<std::array<double, 3>> speed(n);
  std::vector<SpaceTimeBound> bounds(n);
  for (int i = 0; i < n; ++i)
  {
    centre[i] = { where(random), where(random), where(random) };
    speed[i] = { velocity(random), velocity(random), velocity(random) };
    if (i % 50 == 0)
    {
      speed[i] = { 0, 0, 0 }; // a few resting bodies (never expire)
    }
    SpaceTimeBound& b = bounds[i];
    b.Center = centre[i];
    b.Velocity = speed[i];
    b.Radius = 0.5 + 0.01 * (i % 7);
    b.Acceleration = i % 50 == 0 ? 0.0 : 2.0;
  }
  SpaceTimeQueue queue;
  const double horizon = 0.5;
  queue.rebuild(bounds, 0.0, horizon, BroadPhase::Grid, 0.9);
  double t = 0.0;
  const double dt = 1.0 / 60.0;
  std::size_t renewed = 0;
  for (int step = 0; step < 120; ++step)
  {
    const double t1 = t + dt;
    for (int i = queue.popExpiring(t1); i >= 0; i = queue.popExpiring(t1))
    {
      SpaceTimeBound b = queue.bound(i);
      b.Center = b.centerAt(t); // the body moves on the bound's centre line
      b.Time = t;
      queue.refresh(i, b, t);
      ++renewed;
    }
    if (step % 10 == 3)
    {
      // An impulse: a new velocity for one body.
      const int i = (step * 37) % n;
      SpaceTimeBound b = queue.bound(i);
      b.Center = b.centerAt(t);
      b.Time = t;
      b.Velocity = { velocity(random), velocity(random), velocity(random) };
      b.Acceleration = 2.0;
      queue.update(i, b, t, true);
    }
    queue.settle(t, BroadPhase::Grid);
    ASSERT_GE(queue.horizonEnd(), t1) << "step " << step;
    std::size_t overlapping = 0;
    for (int i = 0; i < n; ++i)
    {
      for (int j = i + 1; j < n; ++j)
      {
        if (!queue.horizonBox(i).overlaps(queue.horizonBox(j)))
        {
          continue;
        }
        ++overlapping;
        const auto& p = queue.partners(i);
        ASSERT_NE(std::find(p.begin(), p.end(), j), p.end())
          << "step " << step << ": pair " << i << "-" << j << " overlaps but is not queued";
      }
    }
    // Pairs are dropped when a renewed box no longer overlaps, so the list stays close to the
    // overlapping pairs (only boxes grown by impulses keep stale partners until renewed).
    EXPECT_LE(queue.statistics().HorizonPairs, overlapping + 40) << "step " << step;
    t = t1;
  }
  EXPECT_EQ(queue.statistics().Rebuilds, 1U);
  // About n (1 - 1/50) bodies x (120 steps / (0.5 s / dt) renewals) and more: each body renewed
  // at least once, and no step renewed them all.
  EXPECT_GT(renewed, std::size_t(n));
  EXPECT_EQ(queue.statistics().Refreshes, renewed);
}

TEST(CollisionSimulation, StaggeredHorizonsRenewASliceEachFrame)
{
  // With staggered horizons the queue is built once, by the constructor (so not even the
  // first frame pays it), and afterwards no frame renews more than a slice of the bodies;
  // with Stagger 0 every horizon end rebuilds all of them at once.
  for (double stagger : { 0.0, 0.9 })
  {
    SimulationOptions options;
    options.Objects = 216;
    options.Stagger = stagger;
    CollisionSimulation simulation(options);
    EXPECT_EQ(simulation.queueStatistics().Rebuilds, 1U);
    std::size_t most = 0;
    for (int f = 0; f < 60; ++f)
    {
      const FrameStats stats = simulation.frame();
      most = std::max(most, stats.Refreshes + stats.Rebuilds * simulation.bodies().size());
    }
    const std::size_t rebuilds = simulation.queueStatistics().Rebuilds;
    if (stagger > 0.0)
    {
      EXPECT_EQ(rebuilds, 1U);
      EXPECT_LT(most, simulation.bodies().size() / 3);
    }
    else
    {
      EXPECT_GT(rebuilds, 1U);
      EXPECT_EQ(most, simulation.bodies().size());
    }
  }
}

TEST(CollisionSimulation, KeepBudgetWithAmpleTimeChangesNothing)
{
  // KeepBudget only acts when a frame cannot afford dt_r: under a budget far above the work the
  // motion equals the same simulation without it, body by body, and every frame advances dt_r.
  SimulationOptions plain;
  plain.Objects = 125;
  plain.Speed = 15.0;
  plain.BudgetMs = 1000.0;
  SimulationOptions kept = plain;
  kept.KeepBudget = true;
  CollisionSimulation a(plain);
  CollisionSimulation b(kept);
  std::vector<FrameStats> frames;
  for (int f = 0; f < 20; ++f)
  {
    const FrameStats fa = a.frame();
    frames.push_back(b.frame());
    EXPECT_NEAR(frames.back().SimulatedSeconds, frames.back().FrameSeconds, 1e-15) << "frame " << f;
    EXPECT_NEAR(fa.SimulatedSeconds, fa.FrameSeconds, 1e-15);
    EXPECT_EQ(frames.back().Collisions, fa.Collisions) << "frame " << f;
  }
  for (std::size_t i = 0; i < a.bodies().size(); ++i)
  {
    EXPECT_EQ(a.bodies()[i].Where.T, b.bodies()[i].Where.T) << "body " << i;
  }
  EXPECT_EQ(a.time(), b.time());
  EXPECT_NEAR(CollisionSimulation::summarize(frames, kept.BudgetMs).SimulatedRatio, 1.0, 1e-12);
}

TEST(CollisionSimulation, KeepBudgetSlowsTheSimulationAndStaysConservative)
{
  // A budget no step can meet (1 ns): after the first frame (which learns the detection rate)
  // every frame advances at most its shortest step dt_r / (4 MaxDetectionSteps), and more than
  // nothing; the simulated time is the sum of the frames' advances; and the slowed loop misses
  // no collision (Verify) and never ends a frame in contact.
  SimulationOptions options;
  options.Objects = 216;
  options.Speed = 20.0;
  options.BudgetMs = 1e-6;
  options.KeepBudget = true;
  options.Verify = true;
  CollisionSimulation simulation(options);
  const double least = options.FrameSeconds / (4.0 * options.MaxDetectionSteps);
  std::vector<FrameStats> frames;
  double simulated = 0.0;
  for (int f = 0; f < 40; ++f)
  {
    frames.push_back(simulation.frame());
    const FrameStats& stats = frames.back();
    simulated += stats.SimulatedSeconds;
    EXPECT_EQ(stats.Missed, 0U) << "frame " << f;
    ASSERT_EQ(collidingPairs(simulation.bodies()), 0U) << "frame " << f;
    if (f > 0)
    {
      EXPECT_GT(stats.SimulatedSeconds, 0.0) << "frame " << f;
      EXPECT_LE(stats.SimulatedSeconds, least * (1.0 + 1e-9)) << "frame " << f;
    }
  }
  EXPECT_NEAR(simulation.time(), simulated, 1e-12);
  const auto summary = CollisionSimulation::summarize(frames, options.BudgetMs);
  EXPECT_NEAR(summary.SimulatedRatio, simulated / (40 * options.FrameSeconds), 1e-12);
  EXPECT_LT(summary.SimulatedRatio, 0.1);
  EXPECT_LE(summary.MinSimulatedRatio, 1.0 / (4.0 * options.MaxDetectionSteps) + 1e-9);
}

TEST(CollisionSimulation, LazyPosesEqualTheClosedForm)
{
  // Two bodies far apart (never examined), spinning without acceleration: their poses come
  // only from bodies() and must equal the closed form R(t) = rot(w, |w| t) R0,
  // centre(t) = c0 + v t.
  SimulationOptions options;
  auto box = std::make_shared<const CollisionMesh>(
    TriangleMesh::box({ -0.5, -0.2, -0.1 }, { 0.5, 0.4, 0.3 }), "b");
  RigidBody a;
  a.Mesh = box;
  a.Where = Pose::axisAngle(0, 0.6, 0.8, 0.3, { 1, 2, 3 });
  a.Velocity = { 0.5, 0, 0 };
  a.AngularVelocity = { 0.3, -1.2, 2.0 };
  a.MaxAcceleration = 0.0;
  RigidBody b = a;
  b.Where = Pose::translation(80, 80, 80);
  b.Velocity = { 0, 0, 0 };
  Aabb world;
  world.Min = { -200, -200, -200 };
  world.Max = { 200, 200, 200 };
  const auto c0 = a.center();
  CollisionSimulation simulation({ a, b }, world, options);
  for (int f = 0; f < 45; ++f)
  {
    EXPECT_EQ(simulation.frame().CandidatePairs, 0U);
  }
  const double t = simulation.time();
  const double w = std::sqrt(0.09 + 1.44 + 4.0);
  const Pose turn = Pose::axisAngle(0.3 / w, -1.2 / w, 2.0 / w, w * t, {});
  const Pose expected = turn * Pose{ a.Where.R, { 0, 0, 0 } };
  const RigidBody& got = simulation.bodies()[0];
  for (int k = 0; k < 9; ++k)
  {
    EXPECT_NEAR(got.Where.R[k], expected.R[k], 1e-12) << k;
  }
  const auto c = got.center();
  EXPECT_NEAR(c[0], c0[0] + 0.5 * t, 1e-12);
  EXPECT_NEAR(c[1], c0[1], 1e-12);
  EXPECT_NEAR(c[2], c0[2], 1e-12);
}

TEST(CollisionSimulation, QueueFindsTheSameCollisionsAsExhaustiveChecking)
{
  for (unsigned seed : { 1U, 2U, 3U })
  {
    std::vector<std::vector<std::size_t>> collisions;
    std::vector<std::vector<RigidBody>> finals;
    std::vector<std::size_t> examined;
    for (Scheduling schedule : { Scheduling::Exhaustive, Scheduling::Recompute, Scheduling::Queue })
    {
      SimulationOptions options;
      options.Objects = 27;
      options.Speed = 25.0;
      options.Spin = 8.0;
      options.Seed = seed;
      options.Schedule = schedule;
      options.Adaptive = false; // the same steps for all three
      options.Verify = schedule == Scheduling::Queue;
      CollisionSimulation simulation(options);
      std::vector<std::size_t> perFrame;
      std::size_t pairs = 0;
      for (int f = 0; f < 25; ++f)
      {
        const FrameStats stats = simulation.frame();
        perFrame.push_back(stats.Collisions);
        pairs += stats.CandidatePairs;
        EXPECT_EQ(stats.Missed, 0U) << schedulingName(schedule) << " frame " << f;
      }
      collisions.push_back(perFrame);
      finals.push_back(simulation.bodies());
      examined.push_back(pairs);
    }
    std::size_t total = 0;
    for (std::size_t c : collisions[0])
    {
      total += c;
    }
    EXPECT_GT(total, 0U) << "seed " << seed << ": the scene must collide to test anything";
    for (std::size_t m = 1; m < 3; ++m)
    {
      EXPECT_EQ(collisions[m], collisions[0]) << "seed " << seed << " mode " << m;
      for (std::size_t i = 0; i < finals[0].size(); ++i)
      {
        EXPECT_EQ(finals[m][i].Where.T, finals[0][i].Where.T) << "seed " << seed << " body " << i;
        EXPECT_EQ(finals[m][i].Velocity, finals[0][i].Velocity) << "seed " << seed << " body " << i;
      }
    }
    // Exhaustive examines every pair every step; the others far fewer.
    EXPECT_LT(examined[2], examined[0] / 4) << "seed " << seed;
  }
}

TEST(CollisionSimulation, AdaptiveQueueMissesNothing)
{
  for (unsigned seed : { 4U, 5U })
  {
    SimulationOptions options;
    options.Objects = 64;
    options.Speed = 20.0;
    options.Spin = 6.0;
    options.Seed = seed;
    options.Verify = true; // every pair not examined is tested too
    CollisionSimulation simulation(options);
    std::size_t collisions = 0;
    int steps = 0;
    for (int f = 0; f < 30; ++f)
    {
      const FrameStats stats = simulation.frame();
      collisions += stats.Collisions;
      steps += stats.DetectionSteps;
      ASSERT_EQ(stats.Missed, 0U) << "seed " << seed << " frame " << f;
      ASSERT_EQ(collidingPairs(simulation.bodies()), 0U) << "seed " << seed << " frame " << f;
    }
    EXPECT_GT(collisions, 0U);
    // dt_d adapts: between 1 and MaxDetectionSteps steps per frame.
    EXPECT_GE(steps, 30);
    EXPECT_LE(steps, 30 * options.MaxDetectionSteps);
  }
}

TEST(CollisionSimulation, QueueStepsAreLongWhileNothingCanCollide)
{
  // Two bodies far apart, slow: no pair can become due within a frame, so one step per frame.
  SimulationOptions options;
  auto sphere =
    std::make_shared<const CollisionMesh>(TriangleMesh::icosphere({ 0, 0, 0 }, 0.5, 1), "s");
  RigidBody a;
  a.Mesh = sphere;
  a.Velocity = { 0.1, 0, 0 };
  a.MaxAcceleration = 0.0;
  RigidBody b = a;
  b.Where = Pose::translation(50, 0, 0);
  Aabb world;
  world.Min = { -100, -100, -100 };
  world.Max = { 100, 100, 100 };
  CollisionSimulation far({ a, b }, world, options);
  EXPECT_EQ(far.frame().DetectionSteps, 1);
  // Close and fast towards each other: shorter steps while the pair stays close.
  a.Velocity = { 30, 0, 0 };
  b.Velocity = { -30, 0, 0 };
  b.Where = Pose::translation(1.2, 0, 0);
  CollisionSimulation near({ a, b }, world, options);
  const FrameStats stats = near.frame();
  EXPECT_GT(stats.DetectionSteps, 2);
  EXPECT_LE(stats.DetectionSteps, options.MaxDetectionSteps);
  EXPECT_EQ(stats.Collisions, 1U);
  EXPECT_LT(near.bodies()[0].Velocity[0], 0.0); // bounced
}

TEST(CollisionSimulation, SchedulingNames)
{
  for (Scheduling s : { Scheduling::Queue, Scheduling::Recompute, Scheduling::Exhaustive })
  {
    EXPECT_EQ(parseScheduling(schedulingName(s)), s);
  }
  EXPECT_THROW(parseScheduling("fifo"), std::exception);
}

namespace
{
/**
 * Two unit cubes (bounding radius sqrt(3) / 2) 0.2 apart along axis 0 or 1, so their
 * bounding spheres overlap by 0.53 while the meshes do not touch, with the given velocities
 * along x, no spin, no random acceleration; the budget is far too small for any level test.
 */
CollisionSimulation overlappingBounds(double gapAxis, double va, double vb, double budgetMs)
{
  auto cube = std::make_shared<const CollisionMesh>(
    TriangleMesh::box({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }), "cube");
  Aabb world;
  world.Min = { -100, -100, -100 };
  world.Max = { 100, 100, 100 };
  RigidBody a;
  a.Mesh = cube;
  a.Where = gapAxis == 0 ? Pose::translation(-0.6, 0, 0) : Pose::translation(0, -0.6, 0);
  a.Velocity = { va, 0, 0 };
  RigidBody b = a;
  b.Where = gapAxis == 0 ? Pose::translation(0.6, 0, 0) : Pose::translation(0, 0.6, 0);
  b.Velocity = { vb, 0, 0 };
  SimulationOptions options;
  options.BudgetMs = budgetMs;
  options.Verify = true; // the pairs not examined are checked too (Missed)
  return CollisionSimulation({ a, b }, world, options);
}
} // namespace

TEST(CollisionSimulation, PairSentBackFromOverlappingBoundsMovesOn)
{
  // The "maybe storm": a pair answered "maybe" goes back to t0; when its bounds overlapped
  // there already, it is due again at once, and while the budget affords no test it went back
  // every step, forever (both bodies frozen). Now a pair sent back twice in a row is answered
  // exactly (at once after one "maybe" while the frame's budget lasts), so even with no time
  // for any test the bodies move on at least every third frame,
  // exactly as their velocities say (no acceleration), and a separating pair's spheres part
  // within a few frames, after which nothing is "maybe".
  const double budget = 1e-6; // every deadline has passed before the first test
  {
    // Separating at 6 units/s (one step per frame under the budget): a frame that moves on
    // widens the gap by exactly 0.1.
    CollisionSimulation simulation = overlappingBounds(0, -3.0, 3.0, budget);
    double last = 1.2;
    int parted = -1;
    int still = 0; // frames in a row without progress
    std::size_t unstuck = 0;
    for (int f = 0; f < 20; ++f)
    {
      const FrameStats stats = simulation.frame();
      unstuck += stats.Unstuck;
      EXPECT_EQ(stats.Missed, 0U) << "frame " << f;
      const auto& x = simulation.bodies();
      ASSERT_EQ(collidingPairs(x), 0U) << "frame " << f;
      const double d = x[1].center()[0] - x[0].center()[0];
      if (f > 0)
      {
        const double step = d - last;
        EXPECT_TRUE(std::fabs(step) < 1e-9 || std::fabs(step - 0.1) < 1e-9) << step;
        still = std::fabs(step) < 1e-9 ? still + 1 : 0;
        EXPECT_LE(still, 2) << "frame " << f; // before the fix: frozen, every frame
      }
      if (parted < 0 && d > std::sqrt(3.0) * (1.0 + 1e-3))
      {
        parted = f;
      }
      if (parted >= 0 && f > parted)
      {
        EXPECT_EQ(stats.Maybe, 0U) << "frame " << f; // the spheres are apart: a plain "no"
        EXPECT_NEAR(d - last, 0.1, 1e-9) << "frame " << f;
      }
      last = d;
    }
    EXPECT_GE(parted, 0);
    EXPECT_LE(parted, 17); // 0.53 to close at 0.1 per frame, at least every third frame
    EXPECT_GT(unstuck, 0U);
  }
  {
    // Side by side (0.2 apart along y), moving together along x at 2 units/s: the bounds
    // overlap for good; the pair is answered exactly at least every third step and moves on.
    CollisionSimulation simulation = overlappingBounds(1, 2.0, 2.0, budget);
    double last = 0.0;
    int still = 0;
    for (int f = 0; f < 20; ++f)
    {
      const FrameStats stats = simulation.frame();
      const auto& x = simulation.bodies();
      ASSERT_EQ(collidingPairs(x), 0U) << "frame " << f;
      EXPECT_EQ(stats.Missed, 0U) << "frame " << f;
      EXPECT_EQ(x[0].center()[0], x[1].center()[0]);
      EXPECT_NEAR(x[0].center()[1], -0.6, 1e-12);
      EXPECT_NEAR(x[1].center()[1], 0.6, 1e-12);
      const double moved = x[0].center()[0] - last;
      if (f > 0)
      {
        EXPECT_TRUE(std::fabs(moved) < 1e-9 || std::fabs(moved - 2.0 / 60.0) < 1e-9) << moved;
        still = std::fabs(moved) < 1e-9 ? still + 1 : 0;
        EXPECT_LE(still, 2) << "frame " << f;
      }
      last = x[0].center()[0];
    }
    EXPECT_GE(last, 2.0 * 6.0 / 60.0 - 1e-9); // at least every third frame of 20
  }
}

TEST(CollisionSimulation, StuckPairThatApproachesStaysConservative)
{
  // Approaching at 6 units/s under the same budget (contact in two frames): the "maybe"
  // response (back to t0, the impulse along the centres with restitution 0.9) turns the
  // approach into separation at 0.9 x 6; afterwards the pair is answered exactly and moves
  // apart (before the fix it went back to t0 every step: the spheres never parted). No frame
  // ends in contact.
  CollisionSimulation simulation = overlappingBounds(0, 3.0, -3.0, 1e-6);
  for (int f = 0; f < 30; ++f)
  {
    const FrameStats stats = simulation.frame();
    EXPECT_EQ(stats.Missed, 0U) << "frame " << f;
    ASSERT_EQ(collidingPairs(simulation.bodies()), 0U) << "frame " << f;
  }
  const auto& x = simulation.bodies();
  EXPECT_NEAR(x[0].Velocity[0], -2.7, 1e-9); // central impact of equal masses, e = 0.9
  EXPECT_NEAR(x[1].Velocity[0], 2.7, 1e-9);
  // Parted: at 5.4 units/s at least every third frame of the 0.5 s, beyond the spheres' 1.73.
  EXPECT_GT(x[1].center()[0] - x[0].center()[0], 1.2 + 5.4 * 0.15);
}
