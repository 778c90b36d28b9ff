// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCollisionSimulation.h"

#include "pxError.h"
#include "pxNarrowPhase.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <numeric>

namespace parallax
{
namespace
{
using Clock = std::chrono::steady_clock;

double threadCpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

std::vector<std::shared_ptr<const CollisionMesh>> prototypes()
{
  std::vector<std::shared_ptr<const CollisionMesh>> shapes;
  for (double r : { 0.5, 0.75, 1.0 })
  {
    shapes.push_back(
      std::make_shared<const CollisionMesh>(TriangleMesh::icosphere({ 0, 0, 0 }, r, 1), "sphere"));
  }
  for (double h : { 0.35, 0.5, 0.6 })
  {
    shapes.push_back(
      std::make_shared<const CollisionMesh>(TriangleMesh::box({ -h, -h, -h }, { h, h, h }), "box"));
  }
  for (const auto& shape : shapes)
  {
    shape->prepareContainment();
  }
  return shapes;
}

std::array<double, 3> randomUnit(std::mt19937& random)
{
  std::normal_distribution<double> normal;
  for (;;)
  {
    std::array<double, 3> v{ normal(random), normal(random), normal(random) };
    const double l = std::sqrt(dot(v, v));
    if (l > 1e-9)
    {
      return { v[0] / l, v[1] / l, v[2] / l };
    }
  }
}
} // namespace

CollisionSimulation::CollisionSimulation(const SimulationOptions& options)
  : Options(options)
  , Random(options.Seed)
  , Steps(std::max(1, options.DetectionSteps))
{
  if (options.Objects < 0)
  {
    throw Error("--objects", "must not be negative");
  }
  const auto shapes = prototypes();
  const double spacing = 3.0; // > twice the largest bounding radius (1.04): no initial contact
  const int side =
    std::max(1, static_cast<int>(std::ceil(std::cbrt(double(options.Objects)) - 1e-9)));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int n = 0; n < options.Objects; ++n)
  {
    const int i = n % side;
    const int j = (n / side) % side;
    const int k = n / (side * side);
    RigidBody body;
    body.Mesh = shapes[static_cast<std::size_t>(n) % shapes.size()];
    const auto axis = randomUnit(this->Random);
    body.Where = Pose::axisAngle(axis[0],
      axis[1],
      axis[2],
      6.283185307179586 * unit(this->Random),
      { (i + 0.5) * spacing + jitter(this->Random),
        (j + 0.5) * spacing + jitter(this->Random),
        (k + 0.5) * spacing + jitter(this->Random) });
    const auto direction = randomUnit(this->Random);
    const double speed = options.Speed * unit(this->Random);
    body.Velocity = { speed * direction[0], speed * direction[1], speed * direction[2] };
    body.MaxAcceleration = options.MaxAcceleration;
    this->Bodies.push_back(body);
  }
  this->World.Min = { 0, 0, 0 };
  this->World.Max = { side * spacing, side * spacing, side * spacing };
}

CollisionSimulation::CollisionSimulation(std::vector<RigidBody> bodies,
  const Aabb& world,
  const SimulationOptions& options)
  : Options(options)
  , Bodies(std::move(bodies))
  , World(world)
  , Random(options.Seed)
  , Steps(std::max(1, options.DetectionSteps))
{
  for (const RigidBody& body : this->Bodies)
  {
    if (!body.Mesh)
    {
      throw Error("simulation", "a body has no mesh");
    }
    body.Mesh->prepareContainment();
  }
}

void CollisionSimulation::detectionStep(double dt, double deadlineFraction, FrameStats& stats)
{
  const Clock::time_point stepStart = Clock::now();
  const std::size_t n = this->Bodies.size();
  std::vector<Pose> before(n);
  std::vector<std::array<double, 3>> displacement(n);
  std::vector<Aabb> bounds(n);
  // 1. Space-time bounds over [t, t + dt] and the broad phase over them.
  for (std::size_t i = 0; i < n; ++i)
  {
    const RigidBody& b = this->Bodies[i];
    before[i] = b.Where;
    const auto c = b.center();
    const double grow = b.radius() + 0.5 * b.MaxAcceleration * dt * dt;
    Aabb box;
    box.add(c);
    box.add(std::array<double, 3>{
      c[0] + b.Velocity[0] * dt, c[1] + b.Velocity[1] * dt, c[2] + b.Velocity[2] * dt });
    box.inflate(grow * (1.0 + 1e-12));
    bounds[i] = box;
  }
  const auto candidates = findOverlappingPairs(bounds, this->Options.Method);
  stats.CandidatePairs += candidates.size();

  // 2. Motion: constant acceleration |a| <= A over the step, reflecting walls.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    RigidBody& b = this->Bodies[i];
    if (b.InverseMass <= 0.0)
    {
      displacement[i] = { 0, 0, 0 };
      continue;
    }
    const auto dir = randomUnit(this->Random);
    const double a = b.MaxAcceleration * unit(this->Random);
    const std::array<double, 3> acc{ a * dir[0], a * dir[1], a * dir[2] };
    for (int k = 0; k < 3; ++k)
    {
      b.Where.T[k] += b.Velocity[k] * dt + 0.5 * acc[k] * dt * dt;
      b.Velocity[k] += acc[k] * dt;
    }
    // Walls reflect the velocity (the position stays on its bounded path).
    const auto c = b.center();
    const double r = b.radius();
    for (int k = 0; k < 3; ++k)
    {
      if ((c[k] - r < this->World.Min[k] && b.Velocity[k] < 0) ||
          (c[k] + r > this->World.Max[k] && b.Velocity[k] > 0))
      {
        b.Velocity[k] = -b.Velocity[k];
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      displacement[i][k] = b.Where.T[k] - before[i].T[k];
    }
  }

  const double fixedMs =
    std::chrono::duration<double, std::milli>(Clock::now() - stepStart).count();

  // 3. Narrow phase: swept for fast pairs, interruptible (level by level) for the others. The
  // refinement deadline leaves 15 % of the budget to the response.
  const bool budgeted = this->Options.BudgetMs > 0.0;
  const Clock::time_point deadline =
    budgeted ? this->FrameStart + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double, std::milli>(
                                      0.85 * this->Options.BudgetMs * deadlineFraction))
             : Clock::time_point::max();
  std::vector<std::pair<int, int>> hits;
  std::vector<std::pair<int, int>> pending;
  for (const auto& [i, j] : candidates)
  {
    const RigidBody& a = this->Bodies[static_cast<std::size_t>(i)];
    const RigidBody& b = this->Bodies[static_cast<std::size_t>(j)];
    const auto& di = displacement[static_cast<std::size_t>(i)];
    const auto& dj = displacement[static_cast<std::size_t>(j)];
    const std::array<double, 3> rel{ di[0] - dj[0], di[1] - dj[1], di[2] - dj[2] };
    if (std::sqrt(dot(rel, rel)) > 0.5 * std::min(a.radius(), b.radius()))
    {
      ++stats.Swept;
      ++stats.PairsTested;
      if (collideSwept(*a.Mesh,
            before[static_cast<std::size_t>(i)],
            rel,
            *b.Mesh,
            before[static_cast<std::size_t>(j)],
            true)
            .Collide)
      {
        hits.emplace_back(i, j);
      }
      continue;
    }
    pending.emplace_back(i, j);
  }
  const int passes[] = { 2, 5, 9, -1 };
  std::size_t maybe = 0;
  for (int level : passes)
  {
    if (!budgeted && level >= 0)
    {
      continue; // no budget: one exact pass
    }
    std::vector<std::pair<int, int>> still;
    bool late = false;
    for (const auto& pair : pending)
    {
      if (late || (budgeted && Clock::now() >= deadline))
      {
        late = true;
        still.push_back(pair);
        continue;
      }
      const RigidBody& a = this->Bodies[static_cast<std::size_t>(pair.first)];
      const RigidBody& b = this->Bodies[static_cast<std::size_t>(pair.second)];
      RefinementBudget budget;
      budget.Deadline = deadline;
      budget.MaxLevel = level;
      ++stats.PairsTested;
      const InterruptibleResult r =
        collideInterruptible(*a.Mesh, a.Where, *b.Mesh, b.Where, budget);
      if (r.Result == Answer::Yes)
      {
        hits.push_back(pair);
      }
      else if (r.Result == Answer::Maybe)
      {
        still.push_back(pair);
      }
    }
    pending.swap(still);
    if (late || pending.empty())
    {
      break;
    }
  }
  // A "maybe" left when time is up counts as a collision.
  maybe = pending.size();
  hits.insert(hits.end(), pending.begin(), pending.end());
  const std::size_t stepCollisions = hits.size();
  stats.Collisions += stepCollisions;
  stats.Maybe += maybe;

  // 4. Response: back to the collision-free state at t, exchange normal velocities; then
  // detect again among the candidates until no collision remains.
  std::vector<char> reverted(n, 0);
  auto respond = [&](int i, int j)
  {
    RigidBody& a = this->Bodies[static_cast<std::size_t>(i)];
    RigidBody& b = this->Bodies[static_cast<std::size_t>(j)];
    a.Where = before[static_cast<std::size_t>(i)];
    b.Where = before[static_cast<std::size_t>(j)];
    reverted[static_cast<std::size_t>(i)] = reverted[static_cast<std::size_t>(j)] = 1;
    a.Colliding = b.Colliding = true;
    const auto ca = a.center();
    const auto cb = b.center();
    std::array<double, 3> normal{ cb[0] - ca[0], cb[1] - ca[1], cb[2] - ca[2] };
    const double l = std::sqrt(dot(normal, normal));
    if (l <= 0.0)
    {
      return;
    }
    for (double& x : normal)
    {
      x /= l;
    }
    // Elastic impulse along the line of centres (equal masses exchange normal velocities).
    const double approach = dot(a.Velocity, normal) - dot(b.Velocity, normal);
    const double inverse = a.InverseMass + b.InverseMass;
    if (approach > 0.0 && inverse > 0.0)
    {
      const double impulse = 2.0 * approach / inverse;
      for (int k = 0; k < 3; ++k)
      {
        a.Velocity[k] -= impulse * a.InverseMass * normal[k];
        b.Velocity[k] += impulse * b.InverseMass * normal[k];
      }
    }
  };
  for (const auto& [i, j] : hits)
  {
    respond(i, j);
  }
  // Detect again until no collision remains: only pairs with one body sent back can collide
  // now. After eight exact rounds, or once the deadline has passed, the other body is sent
  // back without a test (conservative; each round sends back at least one more body).
  for (int round = 0; !hits.empty(); ++round)
  {
    hits.clear();
    bool test = round < 8;
    std::vector<std::pair<int, int>> untested;
    for (const auto& [i, j] : candidates)
    {
      if (reverted[static_cast<std::size_t>(i)] == reverted[static_cast<std::size_t>(j)])
      {
        continue; // both moved (tested above) or both back at their collision-free state
      }
      test = test && !(budgeted && Clock::now() >= deadline);
      if (!test)
      {
        untested.emplace_back(i, j);
        continue;
      }
      const RigidBody& a = this->Bodies[static_cast<std::size_t>(i)];
      const RigidBody& b = this->Bodies[static_cast<std::size_t>(j)];
      NarrowPhaseOptions first;
      first.StopAtFirst = true;
      ++stats.PairsTested;
      if (collide(*a.Mesh, a.Where, *b.Mesh, b.Where, first).Collide)
      {
        hits.emplace_back(i, j);
      }
    }
    for (const auto& [i, j] : hits)
    {
      respond(i, j);
    }
    for (const auto& [i, j] : untested)
    {
      for (int k : { i, j })
      {
        if (!reverted[static_cast<std::size_t>(k)])
        {
          this->Bodies[static_cast<std::size_t>(k)].Where = before[static_cast<std::size_t>(k)];
          reverted[static_cast<std::size_t>(k)] = 1;
        }
      }
      ++stats.Conservative;
      hits.emplace_back(i, j);
    }
  }
  if (this->Options.Adaptive)
  {
    int most = this->Options.MaxDetectionSteps;
    if (budgeted && fixedMs > 0.0)
    {
      // Keep the per-step work (bounds, broad phase, motion) under half the frame budget.
      most = std::max(1, std::min(most, static_cast<int>(0.5 * this->Options.BudgetMs / fixedMs)));
    }
    if (maybe > 0)
    {
      // Time ran out: fewer, longer steps leave each more of the budget.
      this->Steps = std::max(1, std::min(most, this->Steps / 2));
    }
    else if (stepCollisions > 0)
    {
      this->Steps = std::min(most, this->Steps * 2);
    }
    else if (this->Steps > most)
    {
      this->Steps = most;
    }
    else if (candidates.empty())
    {
      this->Steps = std::max(1, this->Steps / 2);
    }
  }
}

FrameStats CollisionSimulation::frame()
{
  FrameStats stats;
  const double cpuStart = threadCpuMs();
  this->FrameStart = Clock::now();
  for (auto& b : this->Bodies)
  {
    b.Colliding = false;
  }
  const double total = this->Options.FrameSeconds;
  double done = 0.0;
  while (done < total * (1.0 - 1e-12))
  {
    const double dt = std::min(total / this->Steps, total - done);
    done += dt;
    this->detectionStep(dt, done / total, stats);
    ++stats.DetectionSteps;
    this->Time += dt;
  }
  stats.Milliseconds =
    std::chrono::duration<double, std::milli>(Clock::now() - this->FrameStart).count();
  stats.CpuMilliseconds = threadCpuMs() - cpuStart;
  return stats;
}

std::vector<FrameStats> CollisionSimulation::run(int frames)
{
  std::vector<FrameStats> all;
  for (int f = 0; f < frames; ++f)
  {
    all.push_back(this->frame());
  }
  return all;
}

SimulationSummary CollisionSimulation::summarize(const std::vector<FrameStats>& frames,
  double budgetMs)
{
  SimulationSummary s;
  s.Frames = frames.size();
  if (frames.empty())
  {
    return s;
  }
  std::vector<double> ms;
  std::vector<double> cpu;
  double steps = 0.0;
  for (const FrameStats& f : frames)
  {
    ms.push_back(f.Milliseconds);
    cpu.push_back(f.CpuMilliseconds);
    if (budgetMs > 0.0 && f.CpuMilliseconds > 1.1 * budgetMs)
    {
      ++s.OverBudgetCpu;
    }
    s.PairsTested += f.PairsTested;
    s.CandidatePairs += f.CandidatePairs;
    s.Collisions += f.Collisions;
    s.Maybe += f.Maybe;
    s.Conservative += f.Conservative;
    steps += f.DetectionSteps;
    if (budgetMs > 0.0 && f.Milliseconds > 1.1 * budgetMs)
    {
      ++s.OverBudget;
    }
  }
  std::sort(ms.begin(), ms.end());
  s.MedianMs =
    ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
  s.MeanMs = std::accumulate(ms.begin(), ms.end(), 0.0) / double(ms.size());
  s.P95Ms =
    ms[std::min(ms.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * double(ms.size()))) - 1)];
  s.MaxMs = ms.back();
  std::sort(cpu.begin(), cpu.end());
  s.MedianCpuMs =
    cpu.size() % 2 ? cpu[cpu.size() / 2] : 0.5 * (cpu[cpu.size() / 2 - 1] + cpu[cpu.size() / 2]);
  s.MaxCpuMs = cpu.back();
  s.MeanDetectionSteps = steps / double(frames.size());
  return s;
}
} // namespace parallax
