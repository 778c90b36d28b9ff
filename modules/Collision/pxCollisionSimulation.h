// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCollisionSimulation_h
#define pxCollisionSimulation_h

#include "ParallaxCollisionModule.h"
#include "pxAabb.h"
#include "pxBroadPhase.h"
#include "pxRigidBody.h"
#include "pxRigidMotion.h"
#include "pxSpaceTimeQueue.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace parallax
{
/** Which pairs a detection step examines. */
enum class Scheduling
{
  Queue,     // "queue": Hubbard's priority queue of earliest possible collision times
  Recompute, // "recompute": every body's space-time bound and the broad phase every step
  Exhaustive // "exhaustive": every pair every step (the reference)
};

/** "queue", "recompute", "exhaustive". */
PARALLAXCOLLISION_EXPORT const char* schedulingName(Scheduling scheduling);
/** The inverse of schedulingName; throws parallax::Error naming the choices. */
PARALLAXCOLLISION_EXPORT Scheduling parseScheduling(const std::string& name);

struct SimulationOptions
{
  /** Generated scene: bodies on a jittered lattice, moving with random velocities. */
  int Objects = 100;
  BroadPhase Method = BroadPhase::Grid;
  Scheduling Schedule = Scheduling::Queue;
  /** Frame budget of the time-critical mode in ms; <= 0: no budget (every pair exact). */
  double BudgetMs = 0.0;
  /** Length of a rendering step dt_r in seconds. */
  double FrameSeconds = 1.0 / 60.0;
  /** m in dt_r = m dt_d: the number of detection steps per frame (the start when adaptive). */
  int DetectionSteps = 2;
  /** Adapt dt_d to the collision likelihood (between dt_r and dt_r / MaxDetectionSteps). */
  bool Adaptive = true;
  int MaxDetectionSteps = 16;
  /** Bound on each body's acceleration (scene units / s^2), and the random speeds' scale. */
  double MaxAcceleration = 4.0;
  double Speed = 6.0;
  /** The generated scene's bodies spin at up to this many rad/s. */
  double Spin = 2.0;
  /** Coefficient of restitution of the impulse response (1: elastic, 0: plastic). */
  double Restitution = 0.9;
  /** The queue's horizon in seconds; <= 0: the median time a body takes to move its radius. */
  double Horizon = 0.0;
  /**
   * Staggered horizons (queue): the first horizons end spread over [(1 - Stagger) H, H] and
   * each body's horizon box is renewed alone when it ends, so no frame rebuilds them all;
   * 0: the whole queue is rebuilt at once when the horizon ends (the earlier scheme).
   */
  double Stagger = 0.9;
  /**
   * Keep the budget under overload (with BudgetMs > 0): when the detection work of the whole
   * rendering step would not fit the budget (learned: detection wall ms per simulated second),
   * the frame advances only the simulated time it affords (at least dt_r / (4
   * MaxDetectionSteps)), so the simulation runs slower than real time instead of the frame
   * overrunning (FrameStats::SimulatedSeconds); false: every frame advances dt_r.
   */
  bool KeepBudget = false;
  /**
   * Self-check: every step also tests every pair that was not examined, with the same test;
   * FrameStats::Missed counts those that collide (0 when the scheduling is correct).
   */
  bool Verify = false;
  unsigned Seed = 1;
};

/** What one rendering step did. */
struct FrameStats
{
  double Milliseconds = 0.0;    // wall clock
  double CpuMilliseconds = 0.0; // CPU time of the calling thread (without preemption)
  /**
   * Of those, the motion integration (step 2: every body's centre, velocity and spin angle
   * advanced, walls); the rest is the detection time, which the budget governs.
   */
  double MotionMilliseconds = 0.0;
  double MotionCpuMilliseconds = 0.0;
  // Thread CPU ms of the other phases: the pairs to examine (queue renewals, popping, the
  // poses they need), the narrow phase, the response with its re-checks, the bound renewals.
  double ScheduleCpuMilliseconds = 0.0;
  double NarrowCpuMilliseconds = 0.0;
  double ResponseCpuMilliseconds = 0.0;
  double RenewCpuMilliseconds = 0.0;
  // The horizon boxes renewed (or the queue rebuilt) before the steps of an adaptive frame,
  // and the next due time (outside the steps' phases above).
  double HorizonCpuMilliseconds = 0.0;
  double detectionMilliseconds() const { return this->Milliseconds - this->MotionMilliseconds; }
  double detectionCpuMilliseconds() const
  {
    return this->CpuMilliseconds - this->MotionCpuMilliseconds;
  }
  int DetectionSteps = 0;
  std::size_t CandidatePairs = 0; // pairs examined: due in the queue, or broad-phase candidates
  std::size_t PairsTested = 0;    // narrow-phase pair queries (with the re-checks)
  std::size_t Culled = 0;         // examined pairs answered "no" by their bounding spheres
  std::size_t Collisions = 0;     // pairs answered "yes" or "maybe" (responded to)
  std::size_t Maybe = 0;          // of those, still "maybe" when the budget ran out
  std::size_t Swept = 0;          // pairs tested by conservative advancement (fast motion)
  std::size_t Conservative = 0;   // pairs sent back without a test (after the deadline)
  std::size_t Interrupted = 0;    // swept tests the deadline stopped (then "maybe")
  std::size_t Unstuck = 0;        // last step's "maybe"s tested exactly (no second "maybe")
  std::size_t BoundUpdates = 0;   // space-time bounds computed
  std::size_t Rebuilds = 0;       // horizon broad phases of the queue
  std::size_t Refreshes = 0;      // horizon boxes renewed one by one (staggered horizons)
  std::size_t Missed = 0;         // Verify: collisions among the pairs not examined
  double FrameSeconds = 0.0;      // dt_r, the real time the frame stands for
  double SimulatedSeconds = 0.0;  // simulated time advanced (dt_r unless KeepBudget slowed it)
};

struct SimulationSummary
{
  std::size_t Frames = 0;
  double MedianMs = 0.0;
  double MeanMs = 0.0;
  double P95Ms = 0.0;
  double MaxMs = 0.0;
  std::size_t PairsTested = 0;
  std::size_t Culled = 0;
  std::size_t Interrupted = 0;
  std::size_t CandidatePairs = 0;
  std::size_t Collisions = 0;
  std::size_t Maybe = 0;
  std::size_t Conservative = 0;
  std::size_t Unstuck = 0;
  std::size_t BoundUpdates = 0;
  std::size_t Rebuilds = 0;
  std::size_t Refreshes = 0;
  std::size_t Missed = 0;
  double MeanDetectionSteps = 0.0;
  /** Frames longer than 1.1 x the budget (0 without a budget), by wall clock and CPU time. */
  std::size_t OverBudget = 0;
  std::size_t OverBudgetCpu = 0;
  double MedianCpuMs = 0.0;
  double MaxCpuMs = 0.0;
  /** The detection time (frame minus motion integration), which the budget governs. */
  std::size_t OverBudgetDetection = 0;
  std::size_t OverBudgetDetectionCpu = 0;
  double MedianDetectionMs = 0.0;
  double MedianDetectionCpuMs = 0.0;
  double MaxDetectionCpuMs = 0.0;
  double MedianMotionMs = 0.0;
  double MedianMotionCpuMs = 0.0;
  /**
   * Simulated over real time: all frames' SimulatedSeconds over their FrameSeconds (1 unless
   * KeepBudget slowed the simulation), and the slowest frame's ratio.
   */
  double SimulatedRatio = 1.0;
  double MinSimulatedRatio = 1.0;
};

/**
 * The seed's loop (figure 2.1) with time-critical detection (Hubbard): each rendering step of
 * dt_r runs detection steps of dt_d. A detection step from t to t + dt_d
 *  1. chooses the pairs to examine: with Scheduling::Queue those whose earliest possible
 *     collision time (SpaceTimeQueue, from the bodies' space-time bounds) is <= t + dt_d;
 *     with Recompute every body's bound over the step and the broad phase over them; with
 *     Exhaustive every pair;
 *  2. moves the bodies (constant acceleration |a| <= A, constant spin about the centre,
 *     walls reflect);
 *  3. tests the examined pairs: a pair whose points can move far relative to their size
 *     (translation and rotation) gets conservative advancement over the step (timeOfImpact:
 *     no tunnelling, the first contact time), the others the exact test at the end of the
 *     step (interruptible, level by level over all pairs while a frame budget lasts; a pair
 *     still "maybe" at the deadline counts as a collision);
 *  4. responds to each collision: a swept contact puts both bodies at the time of impact, an
 *     overlap separates them along the contact normal by the depth (penetration()), a "maybe"
 *     sends both back to t; then an impulse along the normal at the contact point with the
 *     restitution (linear and angular), and detection again among the pairs of bodies that
 *     moved, until no collision remains (after eight rounds, or after the deadline without
 *     tests, conservatively: bodies go back to their collision-free state at t); a pair sent
 *     back to t in one step (its bounds may overlap there already) gets the exact test first in
 *     the next, whatever the deadline (past the frame's budget only after two steps in a row),
 *     so no pair keeps going back ("maybe storm");
 *  5. (Queue) renews the bounds of the examined pairs' bodies and schedules the pairs again;
 *     a body with an impulse or a reflection at a wall gets a new bound and all its pairs new
 *     times.
 * Adaptive dt_d: with the queue, a step ends at the earliest possible collision time of any
 * pair, but not before dt_r / m, and m follows the collision likelihood of the examined pairs
 * (doubles when more than a tenth of them collided or needed the swept test, halves below
 * 2 %); so steps are a whole frame while nothing can collide. Otherwise m doubles after a step with
 * collisions (up to MaxDetectionSteps and, under a budget, what half the budget allows), halves
 * after a step without candidates and after a step whose budget ran out.
 */
class PARALLAXCOLLISION_EXPORT CollisionSimulation
{
public:
  /** The generated demo scene (Objects bodies in a box). */
  explicit CollisionSimulation(const SimulationOptions& options);
  /** Given bodies inside world (walls reflect). */
  CollisionSimulation(std::vector<RigidBody> bodies,
    const Aabb& world,
    const SimulationOptions& options);

  FrameStats frame();
  std::vector<FrameStats> run(int frames);

  /**
   * The bodies at the current time. Bodies that no detection step needed keep their
   * orientation lazily (spin angle since the last event, closed form); this call computes
   * their poses (what rendering needs), so it costs a rotation per such body.
   */
  const std::vector<RigidBody>& bodies() const;
  const Aabb& world() const { return this->World; }
  const SimulationOptions& options() const { return this->Options; }
  void setMethod(BroadPhase method) { this->Options.Method = method; }
  void setBudgetMs(double budget) { this->Options.BudgetMs = budget; }
  /** The queue's counters (Scheduling::Queue). */
  const SpaceTimeQueue::Statistics& queueStatistics() const { return this->Queue.statistics(); }
  /** Simulated time in seconds. */
  double time() const { return this->Time; }
  /**
   * Wall ms the constructor spent building the queue (Scheduling::Queue: every body's bound
   * and horizon box, one broad phase), so that the first frame does not pay it.
   */
  double setupMilliseconds() const { return this->SetupMs; }

  static SimulationSummary summarize(const std::vector<FrameStats>& frames, double budgetMs);

private:
  void detectionStep(double dt, double deadlineFraction, FrameStats& stats);
  SpaceTimeBound boundOf(std::size_t i, double now) const;
  void rebuildQueue(double now, double horizon, FrameStats& stats);
  /**
   * Renews the horizon boxes that end before until (builds the queue the first time), at most
   * most of them: then it returns the first end not renewed (else until), the simulated time
   * the queue covers now.
   */
  double refreshQueue(double now,
    double until,
    FrameStats& stats,
    std::size_t most = std::numeric_limits<std::size_t>::max());
  /** Lazy poses: the pose of body i now, from its anchor and spin angle. */
  void materialize(std::size_t i) const;
  /** Body i's pose at spin angle angle (since its anchor) with its sphere centre at centre. */
  Pose poseAt(std::size_t i, double angle, const std::array<double, 3>& centre) const;
  /** Body i's pose was set (an event): it becomes the anchor, angle 0. */
  void anchor(std::size_t i);
  void initializeMotion();
  /** Scheduling::Queue: builds the queue for the first step (its horizon), timed. */
  void prepareQueue();

  SimulationOptions Options;
  mutable std::vector<RigidBody> Bodies; // poses materialised lazily (bodies())
  Aabb World;
  std::mt19937 Random;
  double Time = 0.0;
  int Steps = 1;
  std::chrono::steady_clock::time_point FrameStart;
  SpaceTimeQueue Queue;
  bool QueueBuilt = false;
  double HorizonSeconds = 0.0;
  /** The random accelerations' generator (xorshift64*: a few ns a draw). */
  struct FastRandom
  {
    std::uint64_t State = 0x9E3779B97F4A7C15ULL;
    /** Uniform in [-1, 1). */
    double symmetric()
    {
      this->State ^= this->State >> 12;
      this->State ^= this->State << 25;
      this->State ^= this->State >> 27;
      const std::uint64_t x = this->State * 0x2545F4914F6CDD1DULL;
      return double(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
    }
    /** Three uniforms in [-1, 1) (21 bits each) from one draw. */
    void triple(double& a, double& b, double& c)
    {
      this->State ^= this->State >> 12;
      this->State ^= this->State << 25;
      this->State ^= this->State >> 27;
      const std::uint64_t x = this->State * 0x2545F4914F6CDD1DULL;
      constexpr double scale = 2.0 / 2097152.0;
      a = double((x >> 43) & 0x1FFFFF) * scale - 1.0;
      b = double((x >> 22) & 0x1FFFFF) * scale - 1.0;
      c = double((x >> 1) & 0x1FFFFF) * scale - 1.0;
    }
  };
  FastRandom Fast;
  /** KeepBudget: the shortened horizons' generator (apart, so the motion's draws stay). */
  FastRandom Jitter;
  /** KeepBudget: a frame has covered less than dt_r (from then on horizons are shortened). */
  bool Slowed = false;
  /**
   * The deadline model's per-item costs (wall ms, running means over the last steps): the
   * response to a "yes" (penetration depth and impulse) and to a "maybe" (back to t0, push),
   * the re-checks per responded pair (after the narrow phase's deadline: settling the new
   * bounds, the conservative answers), the renewal of one examined pair's bound.
   */
  struct TailCosts
  {
    double YesMs = 0.02;
    double MaybeMs = 0.004;
    double RecheckMs = 0.002;
    double RenewMs = 0.0005;
  };
  TailCosts Costs;
  /**
   * KeepBudget: the detection wall ms per simulated second of the last steps (running mean;
   * 0 until the first step), from which a frame predicts the simulated time it affords.
   */
  double DetectionRateMs = 0.0;
  double SetupMs = 0.0;
  /** KeepBudget: wall ms of one horizon renewal with its share of settle() (running mean). */
  double HorizonRenewMs = 0.0;
  /**
   * The pairs answered "maybe" or sent back untested to t0 in the last step (sorted, i < j),
   * with the number of steps in a row they were: going back again could repeat forever when
   * their bounds overlap at t0 already (the "maybe storm"), so the next step answers them
   * exactly, first (past the frame's budget only those sent back twice in a row).
   */
  std::vector<std::pair<std::pair<int, int>, int>> LastMaybe;
  /** The pairs answered so: the next step tests them first (under the deadline). */
  std::vector<std::pair<int, int>> Watched;
  // Per-step buffers, kept between steps.
  std::vector<RigidMotion> Motion;
  std::vector<int> Reflected;
  std::vector<char> Involved; // per step: the body is in an examined pair (and how far prepared)
  // The motion state (structure of arrays). A body's pose is a function of these alone:
  // R = rotation(Omega / |Omega|, Angle) AnchorR, T = Centre - R c (c the sphere centre in the
  // body): so Where is a cache that materialize() fills only where it is needed, and equals
  // what an eager update would give, whenever it is computed.
  std::vector<std::array<double, 3>> Centre;
  std::vector<std::array<double, 3>> CentreStart; // at the step's start (conservative revert)
  std::vector<std::array<double, 9>> AnchorR;
  std::vector<double> Angle;
  std::vector<double> AngleStart;
  std::vector<double> Spin;                 // |AngularVelocity|
  mutable std::vector<std::uint64_t> Stamp; // the motion version Where was computed at
  std::uint64_t Version = 1;
  double FrameMotionMs = 0.0; // motion integration so far in this frame (wall)
};
} // namespace parallax

#endif
