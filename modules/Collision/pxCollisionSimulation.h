// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxCollisionSimulation_h
#define pxCollisionSimulation_h

#include "ParallaxCollisionModule.h"
#include "pxAabb.h"
#include "pxBroadPhase.h"
#include "pxRigidBody.h"

#include <chrono>
#include <cstddef>
#include <random>
#include <vector>

namespace parallax
{
struct SimulationOptions
{
  /** Generated scene: bodies on a jittered lattice, moving with random velocities. */
  int Objects = 100;
  BroadPhase Method = BroadPhase::Grid;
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
  unsigned Seed = 1;
};

/** What one rendering step did. */
struct FrameStats
{
  double Milliseconds = 0.0;    // wall clock
  double CpuMilliseconds = 0.0; // CPU time of the calling thread (without preemption)
  int DetectionSteps = 0;
  std::size_t CandidatePairs = 0; // from the broad phase over space-time bounds
  std::size_t PairsTested = 0;    // narrow-phase pair queries
  std::size_t Collisions = 0;     // pairs answered "yes" or "maybe" (responded to)
  std::size_t Maybe = 0;          // of those, still "maybe" when the budget ran out
  std::size_t Swept = 0;          // pairs tested with the swept (anti-tunnelling) test
  std::size_t Conservative = 0;   // pairs sent back without a test (after the deadline)
};

struct SimulationSummary
{
  std::size_t Frames = 0;
  double MedianMs = 0.0;
  double MeanMs = 0.0;
  double P95Ms = 0.0;
  double MaxMs = 0.0;
  std::size_t PairsTested = 0;
  std::size_t CandidatePairs = 0;
  std::size_t Collisions = 0;
  std::size_t Maybe = 0;
  std::size_t Conservative = 0;
  double MeanDetectionSteps = 0.0;
  /** Frames longer than 1.1 x the budget (0 without a budget), by wall clock and CPU time. */
  std::size_t OverBudget = 0;
  std::size_t OverBudgetCpu = 0;
  double MedianCpuMs = 0.0;
  double MaxCpuMs = 0.0;
};

/**
 * The seed's loop (figure 2.1) with time-critical detection (Hubbard): each rendering step of
 * dt_r runs m detection steps of dt_d = dt_r / m. A detection step
 *  1. bounds every body over [t, t + dt_d] by its space-time bound (bounding sphere swept
 *     along v dt_d, grown by A dt_d^2 / 2, as an AABB) and runs the selected broad phase on
 *     those bounds, so a pair is examined only when it could have collided;
 *  2. advances the bodies (constant acceleration |a| <= A over the step, walls reflect);
 *  3. tests the candidate pairs: pairs that moved far relative to their size get the exact
 *     swept test (no tunnelling), the others interruptible refinement, level by level over
 *     all pairs while the frame budget lasts; a pair still "maybe" at the deadline counts as a
 *     collision;
 *  4. responds (colliding bodies return to their collision-free state at t and exchange
 *     their normal velocities) and detects again until no collision remains (after the
 *     deadline without tests: a body next to one sent back is sent back too).
 * Adaptive: dt_d halves after a step with collisions (m doubles, up to MaxDetectionSteps and,
 * under a budget, to what half the budget allows), doubles after a step without candidates
 * and also after a step whose budget ran out (fewer, longer steps get more of the budget each).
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

  const std::vector<RigidBody>& bodies() const { return this->Bodies; }
  const Aabb& world() const { return this->World; }
  const SimulationOptions& options() const { return this->Options; }
  void setMethod(BroadPhase method) { this->Options.Method = method; }
  void setBudgetMs(double budget) { this->Options.BudgetMs = budget; }
  /** Simulated time in seconds. */
  double time() const { return this->Time; }

  static SimulationSummary summarize(const std::vector<FrameStats>& frames, double budgetMs);

private:
  void detectionStep(double dt, double deadlineFraction, FrameStats& stats);

  SimulationOptions Options;
  std::vector<RigidBody> Bodies;
  Aabb World;
  std::mt19937 Random;
  double Time = 0.0;
  int Steps = 1;
  std::chrono::steady_clock::time_point FrameStart;
};
} // namespace parallax

#endif
