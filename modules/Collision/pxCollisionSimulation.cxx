// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCollisionSimulation.h"

#include "pxError.h"
#include "pxNarrowPhase.h"
#include "pxPenetration.h"
#include "pxTimeOfImpact.h"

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
/**
 * The queue's horizon: the median over the moving bodies of the time they need to move their
 * own radius at the bound (so a pair's bounds grow by about one body size), at least a frame.
 */
double horizonFor(const std::vector<RigidBody>& bodies, const SimulationOptions& options)
{
  if (options.Horizon > 0.0)
  {
    return options.Horizon;
  }
  std::vector<double> times;
  for (const RigidBody& b : bodies)
  {
    if (b.InverseMass <= 0.0)
    {
      continue;
    }
    const double s = std::sqrt(dot(b.Velocity, b.Velocity));
    const double r = b.radius();
    const double a = b.MaxAcceleration;
    if (s > 0.0 || a > 0.0)
    {
      times.push_back(2.0 * r / (s + std::sqrt(s * s + 2.0 * a * r)));
    }
  }
  if (times.empty())
  {
    return 1.0;
  }
  std::nth_element(
    times.begin(), times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2), times.end());
  return std::clamp(times[times.size() / 2], options.FrameSeconds, 1.0);
}
} // namespace

const char* schedulingName(Scheduling scheduling)
{
  switch (scheduling)
  {
    case Scheduling::Recompute:
      return "recompute";
    case Scheduling::Exhaustive:
      return "exhaustive";
    case Scheduling::Queue:
      break;
  }
  return "queue";
}

Scheduling parseScheduling(const std::string& name)
{
  for (Scheduling s : { Scheduling::Queue, Scheduling::Recompute, Scheduling::Exhaustive })
  {
    if (name == schedulingName(s))
    {
      return s;
    }
  }
  throw Error("--scheduling", "unknown scheduling '" + name + "' (queue, recompute or exhaustive)");
}

CollisionSimulation::CollisionSimulation(const SimulationOptions& options)
  : Options(options)
  , Random(options.Seed)
  , Steps(std::max(1, options.DetectionSteps))
{
  this->Fast.State = (0x9E3779B97F4A7C15ULL * (std::uint64_t(options.Seed) + 1ULL)) | 1ULL;
  this->Jitter.State = (0xD1B54A32D192ED03ULL * (std::uint64_t(options.Seed) + 7ULL)) | 1ULL;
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
    const auto spinAxis = randomUnit(this->Random);
    const double spin = options.Spin * unit(this->Random);
    body.AngularVelocity = { spin * spinAxis[0], spin * spinAxis[1], spin * spinAxis[2] };
    body.MaxAcceleration = options.MaxAcceleration;
    this->Bodies.push_back(body);
  }
  this->World.Min = { 0, 0, 0 };
  this->World.Max = { side * spacing, side * spacing, side * spacing };
  this->HorizonSeconds = horizonFor(this->Bodies, this->Options);
  this->initializeMotion();
  this->prepareQueue();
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
  this->Fast.State = (0x9E3779B97F4A7C15ULL * (std::uint64_t(options.Seed) + 1ULL)) | 1ULL;
  this->Jitter.State = (0xD1B54A32D192ED03ULL * (std::uint64_t(options.Seed) + 7ULL)) | 1ULL;
  for (const RigidBody& body : this->Bodies)
  {
    if (!body.Mesh)
    {
      throw Error("simulation", "a body has no mesh");
    }
    body.Mesh->prepareContainment();
  }
  this->HorizonSeconds = horizonFor(this->Bodies, this->Options);
  this->initializeMotion();
  this->prepareQueue();
}

void CollisionSimulation::prepareQueue()
{
  if (this->Options.Schedule != Scheduling::Queue)
  {
    return;
  }
  // The horizon the first step's refreshQueue() asks for (the whole frame when adaptive).
  const double total = this->Options.FrameSeconds;
  const double first = this->Options.Adaptive ? total : total / this->Steps;
  const Clock::time_point start = Clock::now();
  FrameStats setup;
  this->rebuildQueue(this->Time, std::max(this->HorizonSeconds, first), setup);
  this->SetupMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

SpaceTimeBound CollisionSimulation::boundOf(std::size_t i, double now) const
{
  const RigidBody& b = this->Bodies[i];
  SpaceTimeBound bound;
  bound.Center = this->Centre[i];
  bound.Radius = b.radius();
  const bool moves = b.InverseMass > 0.0;
  // The direction of motion is known: the ball's centre moves with the velocity, and only
  // the acceleration bound widens it (Hubbard's horn), no speed term.
  if (moves)
  {
    bound.Velocity = b.Velocity;
  }
  bound.Acceleration = moves ? b.MaxAcceleration : 0.0;
  bound.Time = now;
  return bound;
}

void CollisionSimulation::initializeMotion()
{
  const std::size_t n = this->Bodies.size();
  this->Centre.resize(n);
  this->CentreStart.resize(n);
  this->AnchorR.resize(n);
  this->Angle.assign(n, 0.0);
  this->AngleStart.assign(n, 0.0);
  this->Spin.assign(n, 0.0);
  this->Stamp.assign(n, 0);
  // The per-step buffers at their size now, so the first frame does not allocate them.
  this->Motion.resize(n);
  this->Involved.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    this->anchor(i);
  }
}

void CollisionSimulation::anchor(std::size_t i)
{
  const RigidBody& b = this->Bodies[i];
  this->AnchorR[i] = b.Where.R;
  this->Angle[i] = 0.0;
  this->Centre[i] = b.center();
  this->Spin[i] = std::sqrt(dot(b.AngularVelocity, b.AngularVelocity));
  this->Stamp[i] = this->Version;
}

Pose CollisionSimulation::poseAt(std::size_t i,
  double angle,
  const std::array<double, 3>& centre) const
{
  const RigidBody& b = this->Bodies[i];
  Pose pose;
  if (angle == 0.0 || !(this->Spin[i] > 0.0))
  {
    pose.R = this->AnchorR[i];
  }
  else
  {
    const double w = this->Spin[i];
    const Pose turn = Pose::axisAngle(
      b.AngularVelocity[0] / w, b.AngularVelocity[1] / w, b.AngularVelocity[2] / w, angle, {});
    pose.R = (turn * Pose{ this->AnchorR[i], { 0, 0, 0 } }).R;
  }
  const auto rc = pose.rotate(b.Mesh->sphere().Center);
  for (std::size_t k = 0; k < 3; ++k)
  {
    pose.T[k] = centre[k] - rc[k];
  }
  return pose;
}

void CollisionSimulation::materialize(std::size_t i) const
{
  if (this->Stamp[i] == this->Version)
  {
    return;
  }
  this->Stamp[i] = this->Version;
  this->Bodies[i].Where = this->poseAt(i, this->Angle[i], this->Centre[i]);
}

const std::vector<RigidBody>& CollisionSimulation::bodies() const
{
  for (std::size_t i = 0; i < this->Bodies.size(); ++i)
  {
    this->materialize(i);
  }
  return this->Bodies;
}

void CollisionSimulation::rebuildQueue(double now, double horizon, FrameStats& stats)
{
  std::vector<SpaceTimeBound> bounds(this->Bodies.size());
  for (std::size_t i = 0; i < bounds.size(); ++i)
  {
    bounds[i] = this->boundOf(i, now);
  }
  this->Queue.rebuild(bounds, now, horizon, this->Options.Method, this->Options.Stagger);
  this->QueueBuilt = true;
  stats.BoundUpdates += bounds.size();
  ++stats.Rebuilds;
}

double CollisionSimulation::refreshQueue(double now,
  double until,
  FrameStats& stats,
  std::size_t most)
{
  const double horizon = std::max(this->HorizonSeconds, until - now);
  if (!this->QueueBuilt || (this->Options.Stagger <= 0.0 && this->Queue.horizonEnd() < until) ||
      horizon > this->Queue.horizon() * (1.0 + 1e-9))
  {
    this->rebuildQueue(now, horizon, stats);
    return until;
  }
  // Staggered horizons: only the bodies whose boxes end within this step get new ones, at
  // most most of them: the step must then end before the first horizon not renewed.
  const Clock::time_point start = Clock::now();
  double covered = until;
  std::size_t renewed = 0;
  for (;;)
  {
    if (renewed >= most)
    {
      covered = std::min(until, this->Queue.horizonEnd());
      break;
    }
    const int i = this->Queue.popExpiring(until);
    if (i < 0)
    {
      break;
    }
    // Its new horizon ends at now + h, and never before until (rounding), so each body is
    // renewed at most once here.
    // KeepBudget, once a frame covered less than dt_r: the bodies renewed in one step are a
    // burst for one frame then; ends spread over [0.75 h, h] dissolve such cohorts.
    const double shorten = this->Slowed ? 0.25 * 0.5 * (this->Jitter.symmetric() + 1.0) : 0.0;
    this->Queue.refresh(i, this->boundOf(static_cast<std::size_t>(i), now), now, until, shorten);
    ++stats.BoundUpdates;
    ++stats.Refreshes;
    ++renewed;
  }
  if (renewed > 0)
  {
    this->Queue.settle(now, this->Options.Method);
  }
  if (renewed >= 16)
  {
    // The cost of one renewal with its share of settle() (wall ms, running mean).
    const double ms =
      std::chrono::duration<double, std::milli>(Clock::now() - start).count() / double(renewed);
    this->HorizonRenewMs =
      this->HorizonRenewMs > 0.0 ? 0.75 * this->HorizonRenewMs + 0.25 * ms : ms;
  }
  return covered;
}

void CollisionSimulation::detectionStep(double dt, double deadlineFraction, FrameStats& stats)
{
  const Clock::time_point stepStart = Clock::now();
  double phaseCpu = threadCpuMs();
  auto phase = [&phaseCpu](double& into)
  {
    const double now = threadCpuMs();
    into += now - phaseCpu;
    phaseCpu = now;
  };
  const std::size_t n = this->Bodies.size();
  const double t0 = this->Time;
  const double t1 = t0 + dt;
  const bool queued = this->Options.Schedule == Scheduling::Queue;
  // Per-step state in buffers kept between steps (no allocation per step).
  std::vector<RigidMotion>& motion = this->Motion;
  motion.resize(n);

  // 1. The pairs to examine, from the state at t0.
  std::vector<std::pair<int, int>> candidates;
  if (queued)
  {
    this->refreshQueue(t0, t1, stats);
    candidates = this->Queue.popDue(t1);
  }
  else if (this->Options.Schedule == Scheduling::Recompute)
  {
    std::vector<Aabb> bounds(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      const RigidBody& b = this->Bodies[i];
      const auto& c = this->Centre[i];
      const double grow = b.radius() + 0.5 * b.MaxAcceleration * dt * dt;
      Aabb box;
      box.add(c);
      box.add(std::array<double, 3>{
        c[0] + b.Velocity[0] * dt, c[1] + b.Velocity[1] * dt, c[2] + b.Velocity[2] * dt });
      box.inflate(grow * (1.0 + 1e-12));
      bounds[i] = box;
    }
    stats.BoundUpdates += n;
    candidates = findOverlappingPairs(bounds, this->Options.Method);
  }
  else
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t j = i + 1; j < n; ++j)
      {
        candidates.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  stats.CandidatePairs += candidates.size();

  // The bodies of the examined pairs: their motion over the step is prepared only when a
  // pair of theirs passes the bounding-sphere level (most are culled there), so the others'
  // orientations stay lazy. Involved: 0 not examined, 1 start pose to compute, 2 start pose
  // known (the cached pose of t0), 3 motion prepared.
  std::vector<char>& involved = this->Involved;
  involved.assign(n, 0);
  auto involve = [&](std::size_t u)
  {
    if (involved[u])
    {
      return;
    }
    if (this->Stamp[u] == this->Version)
    {
      involved[u] = 2; // the cached pose is the pose at t0: keep it (a copy, no rotation)
      motion[u] = RigidMotion::still(this->Bodies[u].Where, this->Bodies[u].Mesh->sphere().Center);
    }
    else
    {
      involved[u] = 1;
    }
  };
  if (this->Options.Verify)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      involve(i);
    }
  }
  for (const auto& [i, j] : candidates)
  {
    involve(static_cast<std::size_t>(i));
    involve(static_cast<std::size_t>(j));
  }

  // 2. Motion: constant acceleration |a| <= A over the step, constant spin about the centre,
  // reflecting walls. Only the centres, velocities and spin angles (a few multiply-adds per
  // body); orientations follow lazily from the spin angle.
  phase(stats.ScheduleCpuMilliseconds);
  const Clock::time_point motionStart = Clock::now();
  const double motionCpuStart = threadCpuMs();
  std::vector<int>& reflected = this->Reflected;
  reflected.clear();
  const double half = 0.5 * dt * dt;
  for (std::size_t i = 0; i < n; ++i)
  {
    RigidBody& b = this->Bodies[i];
    std::array<double, 3>& c = this->Centre[i];
    this->CentreStart[i] = c;
    this->AngleStart[i] = this->Angle[i];
    if (b.InverseMass <= 0.0)
    {
      continue;
    }
    // A random acceleration, uniform in the ball of radius A (rejection from the cube).
    double ax;
    double ay;
    double az;
    do
    {
      this->Fast.triple(ax, ay, az); // one generator step for the three
    } while (ax * ax + ay * ay + az * az > 1.0);
    const double A = b.MaxAcceleration;
    ax *= A;
    ay *= A;
    az *= A;
    c[0] += b.Velocity[0] * dt + ax * half;
    c[1] += b.Velocity[1] * dt + ay * half;
    c[2] += b.Velocity[2] * dt + az * half;
    b.Velocity[0] += ax * dt;
    b.Velocity[1] += ay * dt;
    b.Velocity[2] += az * dt;
    this->Angle[i] += this->Spin[i] * dt;
    // Walls reflect the velocity (the position stays on its bounded path).
    const double r = b.radius();
    bool reflects = false;
    for (std::size_t k = 0; k < 3; ++k)
    {
      if ((c[k] - r < this->World.Min[k] && b.Velocity[k] < 0) ||
          (c[k] + r > this->World.Max[k] && b.Velocity[k] > 0))
      {
        b.Velocity[k] = -b.Velocity[k];
        reflects = true;
      }
    }
    if (reflects)
    {
      reflected.push_back(static_cast<int>(i));
    }
  }
  ++this->Version;
  {
    const double motionMs =
      std::chrono::duration<double, std::milli>(Clock::now() - motionStart).count();
    this->FrameMotionMs += motionMs;
    stats.MotionMilliseconds += motionMs;
    phaseCpu = threadCpuMs();
    stats.MotionCpuMilliseconds += phaseCpu - motionCpuStart;
  }
  // The motion of an involved body over the step (its pose at t0 from the spin angle and
  // centre at t0, exactly what materialize() gave there), and its pose at t1.
  auto prepare = [&](std::size_t i)
  {
    if (involved[i] == 3 || involved[i] == 0)
    {
      return;
    }
    const RigidBody& b = this->Bodies[i];
    if (involved[i] == 1)
    {
      motion[i] = RigidMotion::still(
        this->poseAt(i, this->AngleStart[i], this->CentreStart[i]), b.Mesh->sphere().Center);
    }
    involved[i] = 3;
    RigidMotion& m = motion[i];
    for (std::size_t k = 0; k < 3; ++k)
    {
      m.Displacement[k] = this->Centre[i][k] - this->CentreStart[i][k];
    }
    if (b.InverseMass > 0.0 && this->Spin[i] > 0.0)
    {
      const double w = this->Spin[i];
      m.Axis = { b.AngularVelocity[0] / w, b.AngularVelocity[1] / w, b.AngularVelocity[2] / w };
      m.Angle = w * dt;
    }
    this->materialize(i);
  };
  if (this->Options.Verify)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      prepare(i);
    }
  }
  if (queued)
  {
    // A reflection turns the velocity: the body's bound (along its old direction) ends at t1.
    for (int i : reflected)
    {
      this->Queue.update(i, this->boundOf(static_cast<std::size_t>(i), t1), t1, true);
      ++stats.BoundUpdates;
    }
  }

  const double fixedMs =
    std::chrono::duration<double, std::milli>(Clock::now() - stepStart).count();

  phase(stats.ScheduleCpuMilliseconds);
  // 3. Narrow phase: conservative advancement for fast pairs, the exact test at t1 (or
  // interruptible, level by level) for the others.
  // The deadline model: the frame's detection budget ends at frameEnd (5 % kept back), this
  // step's share of it (the fraction of the frame's time it completes) at stepEnd. The narrow
  // phase stops as soon as what must follow it would not fit: the response to every "yes"
  // found so far and the renewal of every examined pair's bound before stepEnd, and with
  // them the response to every pair still open (each becomes a "maybe" if the tests stop
  // now) before frameEnd (a step that runs over its share leaves less to the next ones, but
  // a pair given up costs its response in any case). Each item at its cost measured online
  // (TailCosts: running means over the last steps that rise fast and fall slowly).
  const bool budgeted = this->Options.BudgetMs > 0.0;
  auto budgetPoint = [&](double fraction)
  {
    return this->FrameStart +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(
             this->FrameMotionMs + this->Options.BudgetMs * (fraction - 0.05)));
  };
  const Clock::time_point stepEnd =
    budgeted ? budgetPoint(deadlineFraction) : Clock::time_point::max();
  const Clock::time_point frameEnd = budgeted ? budgetPoint(1.0) : Clock::time_point::max();
  std::size_t yesSoFar = 0; // "yes" answers of this step so far
  std::size_t open = 0;     // pairs past the sphere level not answered yet (future "maybe"s)
  const TailCosts& cost = this->Costs;
  auto before = [](Clock::time_point end, double ms)
  {
    return end - std::chrono::duration_cast<Clock::duration>(
                   std::chrono::duration<double, std::milli>(1.25 * ms));
  };
  // The latest time the narrow phase may still work (the reserve shrinks as pairs resolve).
  auto deadlineNow = [&]()
  {
    if (!budgeted)
    {
      return Clock::time_point::max();
    }
    const double committed =
      cost.RenewMs * double(candidates.size()) + (cost.YesMs + cost.RecheckMs) * double(yesSoFar);
    // The open pairs at half weight: measured, the full weight gave 40 % more "maybe"s at
    // N = 10,000 / 16 ms than the previous policy (a reserve that large stops tests that
    // would have fitted), none gave only 63-85 % of the frames within 1 ms at N = 1000.
    return std::min(before(stepEnd, committed),
      before(frameEnd, committed + 0.5 * (cost.MaybeMs + cost.RecheckMs) * double(open)));
  };
  auto late = [&]() { return budgeted && Clock::now() >= deadlineNow(); };
  // The largest reach of an examined pair relative to the swept-test threshold (adaptive dt_d).
  double mostReach = 0.0;
  auto reachOf = [&](int i, int j)
  {
    const std::size_t u = static_cast<std::size_t>(i);
    const std::size_t v = static_cast<std::size_t>(j);
    const RigidBody& a = this->Bodies[u];
    const RigidBody& b = this->Bodies[v];
    // The motion's displacements and turn angles (as prepare() sets them), from the centres.
    std::array<double, 3> rel;
    for (std::size_t k = 0; k < 3; ++k)
    {
      rel[k] = (this->Centre[u][k] - this->CentreStart[u][k]) -
               (this->Centre[v][k] - this->CentreStart[v][k]);
    }
    const double angleA = a.InverseMass > 0.0 && this->Spin[u] > 0.0 ? this->Spin[u] * dt : 0.0;
    const double angleB = b.InverseMass > 0.0 && this->Spin[v] > 0.0 ? this->Spin[v] * dt : 0.0;
    const double reach = std::sqrt(dot(rel, rel)) + angleA * a.radius() + angleB * b.radius();
    return reach / (0.5 * std::min(a.radius(), b.radius()));
  };
  auto fast = [&](int i, int j) { return reachOf(i, j) > 1.0; };
  auto sweep = [&](int i, int j, Clock::time_point until = Clock::time_point::max())
  {
    TimeOfImpactOptions options;
    options.Deadline = until;
    return timeOfImpact(*this->Bodies[static_cast<std::size_t>(i)].Mesh,
      motion[static_cast<std::size_t>(i)],
      *this->Bodies[static_cast<std::size_t>(j)].Mesh,
      motion[static_cast<std::size_t>(j)],
      options);
  };
  auto atEnd = [&](int i, int j)
  {
    const RigidBody& a = this->Bodies[static_cast<std::size_t>(i)];
    const RigidBody& b = this->Bodies[static_cast<std::size_t>(j)];
    NarrowPhaseOptions first;
    first.StopAtFirst = true;
    return collide(*a.Mesh, a.Where, *b.Mesh, b.Where, first).Collide;
  };
  struct Hit
  {
    int I;
    int J;
    bool Swept;
    bool Maybe;
    TimeOfImpact Impact;
  };
  std::vector<Hit> hits;
  std::vector<std::pair<int, int>> pending;
  std::size_t swept = 0;
  std::vector<std::pair<int, int>> unswept; // fast pairs left untested at the deadline
  // The coarsest refinement level, for every examined pair even after the deadline (a few
  // multiply-adds): the bounding spheres. Their centres move on straight lines over the step
  // (the motion the swept test uses; the spin does not move them), so a fast pair whose
  // spheres stay apart over the whole step, or another pair whose spheres are apart at t1, is
  // a "no" of the exact test too (with a margin of 1e-3 of the radii, far above the swept
  // test's contact tolerance).
  auto spheresApart = [&](int i, int j, bool overStep)
  {
    const std::size_t a = static_cast<std::size_t>(i);
    const std::size_t b = static_cast<std::size_t>(j);
    double d1[3];
    double e[3];
    for (std::size_t k = 0; k < 3; ++k)
    {
      d1[k] = this->Centre[b][k] - this->Centre[a][k];
      e[k] = d1[k] - (this->CentreStart[b][k] - this->CentreStart[a][k]);
    }
    double s = 1.0; // the closest approach on d(s) = d1 - (1 - s) e, s in [0, 1]
    if (overStep)
    {
      const double ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
      if (ee > 0.0)
      {
        s = std::clamp(1.0 - (d1[0] * e[0] + d1[1] * e[1] + d1[2] * e[2]) / ee, 0.0, 1.0);
      }
    }
    double m2 = 0.0;
    for (std::size_t k = 0; k < 3; ++k)
    {
      const double d = d1[k] - (1.0 - s) * e[k];
      m2 += d * d;
    }
    const double r = (this->Bodies[a].radius() + this->Bodies[b].radius()) * (1.0 + 1e-3) + 1e-9;
    return m2 > r * r;
  };
  // The sphere level first for all pairs, so the reserve counts every open pair from the
  // first test on (a long sweep early must not eat the time of the pairs behind it).
  std::vector<std::pair<std::pair<int, int>, bool>> survivors; // the pair, fast
  for (const auto& [i, j] : candidates)
  {
    const double reach = reachOf(i, j);
    mostReach = std::max(mostReach, reach);
    if (spheresApart(i, j, reach > 1.0))
    {
      ++stats.Culled;
      if (this->Options.Verify)
      {
        // Self-check of the cull: the exact test must say "no" too.
        stats.Missed += reach > 1.0 ? sweep(i, j).Hit : atEnd(i, j);
      }
      continue; // "no"
    }
    survivors.push_back({ { i, j }, reach > 1.0 });
  }
  open = survivors.size();
  // The "maybe storm": a pair answered "maybe" goes back to t0; if its bounds overlapped
  // there already, it is due again at once, and when the next step cannot afford its test
  // either, it goes back again, forever (both bodies frozen; each such pair costs a response
  // per step, which leaves less time for the tests of the others). So a pair that was "maybe"
  // (or sent back untested by the re-checks) in the last step gets the exact test now, before
  // the others and whatever the deadline says (mandatory work, a few us, like the response it
  // replaces; past the frame's budget only a pair sent back twice in a row); a pair answered
  // so gets the first test of the next step (under the deadline: if time is short it becomes
  // a "maybe" again, and is answered exactly again after at most two steps).
  using Streak = std::pair<std::pair<int, int>, int>;
  const std::vector<Streak> lastMaybe = std::move(this->LastMaybe);
  const std::vector<std::pair<int, int>> lastWatched = std::move(this->Watched);
  this->LastMaybe.clear();
  this->Watched.clear();
  auto key = [](int i, int j) { return std::make_pair(std::min(i, j), std::max(i, j)); };
  auto listed = [&](const std::vector<std::pair<int, int>>& list, int i, int j)
  { return std::binary_search(list.begin(), list.end(), key(i, j)); };
  // The steps in a row the pair was "maybe" or sent back (0: not in the last step).
  auto streak = [&](int i, int j)
  {
    const auto k = key(i, j);
    const auto it = std::lower_bound(lastMaybe.begin(),
      lastMaybe.end(),
      k,
      [](const Streak& x, const std::pair<int, int>& y) { return x.first < y; });
    return it != lastMaybe.end() && it->first == k ? it->second : 0;
  };
  // Past the frame's budget only a pair sent back twice in a row is forced (so the frames
  // that are over anyway, e.g. a whole-queue rebuild, do not grow): it goes back at most
  // twice in a row.
  auto stuck = [&](int i, int j)
  {
    const int steps = streak(i, j);
    return steps >= 2 || (steps == 1 && (!budgeted || Clock::now() < frameEnd));
  };
  auto sendBack = [&](int i, int j) { this->LastMaybe.push_back({ key(i, j), streak(i, j) + 1 }); };
  auto watch = [&](int i, int j) { this->Watched.emplace_back(std::min(i, j), std::max(i, j)); };
  if (!lastMaybe.empty() || !lastWatched.empty())
  {
    std::size_t kept = 0;
    for (std::size_t q = 0; q < survivors.size(); ++q)
    {
      const auto [i, j] = survivors[q].first;
      const bool isFast = survivors[q].second;
      const bool forced = stuck(i, j);
      if (!forced && (isFast || !listed(lastWatched, i, j)))
      {
        survivors[kept++] = survivors[q];
        continue;
      }
      prepare(static_cast<std::size_t>(i));
      prepare(static_cast<std::size_t>(j));
      if (!forced)
      {
        // Watched: the first test of the step, to the full depth, under the deadline.
        if (late())
        {
          pending.emplace_back(i, j);
          continue;
        }
        ++stats.PairsTested;
        const RigidBody& a = this->Bodies[static_cast<std::size_t>(i)];
        const RigidBody& b = this->Bodies[static_cast<std::size_t>(j)];
        RefinementBudget budget;
        budget.Deadline = deadlineNow();
        const InterruptibleResult r =
          collideInterruptible(*a.Mesh, a.Where, *b.Mesh, b.Where, budget);
        if (r.Result == Answer::Maybe)
        {
          pending.emplace_back(i, j); // still open
          continue;
        }
        --open;
        if (r.Result == Answer::Yes)
        {
          ++yesSoFar;
          hits.push_back({ i, j, false, false, {} });
        }
        else
        {
          watch(i, j);
        }
        continue;
      }
      ++stats.PairsTested;
      ++stats.Unstuck;
      --open;
      if (isFast)
      {
        ++swept;
        ++stats.Swept;
        // Up to the frame's end at most: an interrupted sweep keeps its progress (a "maybe"
        // contact-free up to its safe time), so it moves on too.
        const TimeOfImpact impact = sweep(i, j, frameEnd);
        if (impact.Interrupted)
        {
          ++stats.Interrupted;
          ++open;
          hits.push_back({ i, j, true, true, impact });
        }
        else if (impact.Hit)
        {
          ++yesSoFar;
          hits.push_back({ i, j, true, false, impact });
        }
        else
        {
          watch(i, j);
        }
      }
      else if (atEnd(i, j))
      {
        ++yesSoFar;
        hits.push_back({ i, j, false, false, {} });
      }
      else
      {
        watch(i, j);
      }
    }
    survivors.resize(kept);
    std::sort(this->Watched.begin(), this->Watched.end());
  }
  for (const auto& [ij, isFast] : survivors)
  {
    const auto [i, j] = ij;
    prepare(static_cast<std::size_t>(i));
    prepare(static_cast<std::size_t>(j));
    if (isFast)
    {
      if (late())
      {
        unswept.emplace_back(i, j); // a "maybe": counts as a collision
        continue;
      }
      ++swept;
      ++stats.Swept;
      ++stats.PairsTested;
      // Interruptible: a sweep still running at the deadline stops there, contact-free up to
      // its safe time S; the pair is then a "maybe" whose response keeps that progress.
      TimeOfImpact impact = sweep(i, j, deadlineNow());
      if (impact.Interrupted)
      {
        ++stats.Interrupted;
        hits.push_back({ i, j, true, true, impact }); // stays open: a "maybe"
        continue;
      }
      --open;
      if (impact.Hit)
      {
        ++yesSoFar;
        hits.push_back({ i, j, true, false, impact });
      }
      continue;
    }
    pending.emplace_back(i, j);
  }
  const int passes[] = { 2, 5, 9, -1 };
  for (int level : passes)
  {
    if (!budgeted && level >= 0)
    {
      continue; // no budget: one exact pass
    }
    std::vector<std::pair<int, int>> still;
    bool stopped = false;
    for (const auto& pair : pending)
    {
      if (stopped || late())
      {
        stopped = true;
        still.push_back(pair);
        continue;
      }
      ++stats.PairsTested;
      if (!budgeted)
      {
        --open;
        if (atEnd(pair.first, pair.second))
        {
          ++yesSoFar;
          hits.push_back({ pair.first, pair.second, false, false, {} });
        }
        continue;
      }
      const RigidBody& a = this->Bodies[static_cast<std::size_t>(pair.first)];
      const RigidBody& b = this->Bodies[static_cast<std::size_t>(pair.second)];
      RefinementBudget budget;
      budget.Deadline = deadlineNow();
      budget.MaxLevel = level;
      const InterruptibleResult r =
        collideInterruptible(*a.Mesh, a.Where, *b.Mesh, b.Where, budget);
      if (r.Result == Answer::Maybe)
      {
        still.push_back(pair); // still open
        continue;
      }
      --open;
      if (r.Result == Answer::Yes)
      {
        ++yesSoFar;
        hits.push_back({ pair.first, pair.second, false, false, {} });
      }
    }
    pending.swap(still);
    if (stopped || pending.empty())
    {
      break;
    }
  }
  // A "maybe" left when time is up counts as a collision.
  pending.insert(pending.end(), unswept.begin(), unswept.end());
  std::size_t maybe = pending.size();
  for (const Hit& hit : hits)
  {
    maybe += hit.Maybe; // interrupted swept tests
  }
  for (const auto& [i, j] : pending)
  {
    hits.push_back({ i, j, false, true, {} });
  }
  std::sort(hits.begin(),
    hits.end(),
    [](const Hit& x, const Hit& y) { return std::make_pair(x.I, x.J) < std::make_pair(y.I, y.J); });
  for (const Hit& hit : hits)
  {
    if (hit.Maybe)
    {
      sendBack(hit.I, hit.J);
    }
  }
  const std::size_t stepCollisions = hits.size();
  stats.Collisions += stepCollisions;
  stats.Maybe += maybe;

  // Self-check: the pairs not examined must not collide under the same test.
  if (this->Options.Verify)
  {
    std::vector<std::pair<int, int>> examined = candidates;
    std::sort(examined.begin(), examined.end());
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t j = i + 1; j < n; ++j)
      {
        const std::pair<int, int> pair(static_cast<int>(i), static_cast<int>(j));
        if (std::binary_search(examined.begin(), examined.end(), pair))
        {
          continue;
        }
        const bool hit = fast(pair.first, pair.second) ? sweep(pair.first, pair.second).Hit
                                                       : atEnd(pair.first, pair.second);
        stats.Missed += hit;
      }
    }
  }

  phase(stats.NarrowCpuMilliseconds);
  // 4. Response.
  // The response and its re-checks keep the time of the renewals (and of one more "yes").
  const Clock::time_point responseDeadline =
    budgeted ? before(stepEnd, cost.RenewMs * double(candidates.size()) + cost.YesMs)
             : Clock::time_point::max();
  std::vector<char> moved(n, 0);    // responded in this step (a new bound is due)
  std::vector<char> reverted(n, 0); // back at the state of t0
  auto separateAndPush = [&](int i,
                           int j,
                           const std::array<double, 3>& normal,
                           const std::array<double, 3>& point,
                           double depth)
  {
    RigidBody& a = this->Bodies[static_cast<std::size_t>(i)];
    RigidBody& b = this->Bodies[static_cast<std::size_t>(j)];
    const double inverse = a.InverseMass + b.InverseMass;
    if (inverse <= 0.0)
    {
      return;
    }
    if (depth > 0.0)
    {
      // Apart by a little more than the depth: the projections on the normal no longer overlap.
      const double apart = depth * (1.0 + 1e-6) + 1e-9 * (a.radius() + b.radius());
      for (int k = 0; k < 3; ++k)
      {
        a.Where.T[static_cast<std::size_t>(k)] -=
          apart * a.InverseMass / inverse * normal[static_cast<std::size_t>(k)];
        b.Where.T[static_cast<std::size_t>(k)] +=
          apart * b.InverseMass / inverse * normal[static_cast<std::size_t>(k)];
      }
    }
    // Impulse with restitution at the contact point (solid-ball inertia of the bounding radius).
    const auto ca = a.center();
    const auto cb = b.center();
    const std::array<double, 3> ra{ point[0] - ca[0], point[1] - ca[1], point[2] - ca[2] };
    const std::array<double, 3> rb{ point[0] - cb[0], point[1] - cb[1], point[2] - cb[2] };
    auto cross = [](const std::array<double, 3>& x, const std::array<double, 3>& y)
    {
      return std::array<double, 3>{
        x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]
      };
    };
    const auto wa = cross(a.AngularVelocity, ra);
    const auto wb = cross(b.AngularVelocity, rb);
    const std::array<double, 3> rel{ a.Velocity[0] + wa[0] - b.Velocity[0] - wb[0],
      a.Velocity[1] + wa[1] - b.Velocity[1] - wb[1],
      a.Velocity[2] + wa[2] - b.Velocity[2] - wb[2] };
    const double approach = dot(rel, normal);
    if (approach <= 0.0)
    {
      return; // already separating
    }
    const double ia = a.InverseMass * 2.5 / (a.radius() * a.radius());
    const double ib = b.InverseMass * 2.5 / (b.radius() * b.radius());
    const auto na = cross(ra, normal);
    const auto nb = cross(rb, normal);
    const double k = inverse + ia * dot(na, na) + ib * dot(nb, nb);
    const double impulse = (1.0 + this->Options.Restitution) * approach / k;
    for (std::size_t c = 0; c < 3; ++c)
    {
      a.Velocity[c] -= impulse * a.InverseMass * normal[c];
      b.Velocity[c] += impulse * b.InverseMass * normal[c];
      a.AngularVelocity[c] -= impulse * ia * na[c];
      b.AngularVelocity[c] += impulse * ib * nb[c];
    }
  };
  auto centreLine = [&](int i, int j)
  {
    const auto ca = this->Bodies[static_cast<std::size_t>(i)].center();
    const auto cb = this->Bodies[static_cast<std::size_t>(j)].center();
    std::array<double, 3> nrm{ cb[0] - ca[0], cb[1] - ca[1], cb[2] - ca[2] };
    const double l = std::sqrt(dot(nrm, nrm));
    if (l > 0.0)
    {
      nrm = { nrm[0] / l, nrm[1] / l, nrm[2] / l };
    }
    return std::make_pair(nrm,
      std::array<double, 3>{ 0.5 * (ca[0] + cb[0]), 0.5 * (ca[1] + cb[1]), 0.5 * (ca[2] + cb[2]) });
  };
  auto markMoved = [&](int k)
  {
    this->Bodies[static_cast<std::size_t>(k)].Colliding = true;
    this->anchor(static_cast<std::size_t>(k)); // its pose was set: a new anchor
    if (!moved[static_cast<std::size_t>(k)])
    {
      moved[static_cast<std::size_t>(k)] = 1;
    }
    if (queued)
    {
      this->Queue.update(k, this->boundOf(static_cast<std::size_t>(k), t1), t1, true);
    }
  };
  auto overlapResponse = [&](int i, int j)
  {
    RigidBody& a = this->Bodies[static_cast<std::size_t>(i)];
    RigidBody& b = this->Bodies[static_cast<std::size_t>(j)];
    const Penetration p = penetration(*a.Mesh, a.Where, *b.Mesh, b.Where);
    if (!p.Collide)
    {
      return false;
    }
    separateAndPush(i, j, p.Normal, p.Point, p.Depth);
    return true;
  };
  auto respond = [&](const Hit& hit)
  {
    const int i = hit.I;
    const int j = hit.J;
    RigidBody& a = this->Bodies[static_cast<std::size_t>(i)];
    RigidBody& b = this->Bodies[static_cast<std::size_t>(j)];
    if (hit.Maybe)
    {
      // No exact contact: back to the collision-free state at t0 (or, for a swept test the
      // deadline interrupted, to its safe time S: contact-free up to there), push along the
      // centres.
      const bool partial = hit.Swept && hit.Impact.S > 0.0 && !moved[static_cast<std::size_t>(i)] &&
                           !moved[static_cast<std::size_t>(j)];
      a.Where = partial ? motion[static_cast<std::size_t>(i)].at(hit.Impact.S)
                        : motion[static_cast<std::size_t>(i)].Start;
      b.Where = partial ? motion[static_cast<std::size_t>(j)].at(hit.Impact.S)
                        : motion[static_cast<std::size_t>(j)].Start;
      if (!partial)
      {
        reverted[static_cast<std::size_t>(i)] = reverted[static_cast<std::size_t>(j)] = 1;
      }
      const auto [nrm, point] = centreLine(i, j);
      separateAndPush(i, j, nrm, point, 0.0);
    }
    else if (hit.Swept && hit.Impact.Distance > 0.0 && !moved[static_cast<std::size_t>(i)] &&
             !moved[static_cast<std::size_t>(j)])
    {
      // The time of impact: both bodies where they first come within the tolerance.
      a.Where = motion[static_cast<std::size_t>(i)].at(hit.Impact.S);
      b.Where = motion[static_cast<std::size_t>(j)].at(hit.Impact.S);
      separateAndPush(i, j, hit.Impact.Normal, hit.Impact.Point, 0.0);
    }
    else if (budgeted && Clock::now() >= responseDeadline)
    {
      // No time left for the penetration depth: the conservative response, both back to the
      // collision-free state at t0, pushed apart along the centres.
      a.Where = motion[static_cast<std::size_t>(i)].Start;
      b.Where = motion[static_cast<std::size_t>(j)].Start;
      reverted[static_cast<std::size_t>(i)] = reverted[static_cast<std::size_t>(j)] = 1;
      const auto [nrm, point] = centreLine(i, j);
      separateAndPush(i, j, nrm, point, 0.0);
      ++stats.Conservative;
    }
    else if (!overlapResponse(i, j))
    {
      return; // an earlier response moved them apart
    }
    markMoved(i);
    markMoved(j);
  };
  // Each response timed, to learn the per-item costs of the deadline model.
  double yesMs = 0.0;
  double maybeMs = 0.0;
  std::size_t yesCount = 0;
  for (const Hit& hit : hits)
  {
    const Clock::time_point start = Clock::now();
    respond(hit);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    (hit.Maybe ? maybeMs : yesMs) += ms;
    yesCount += !hit.Maybe;
  }
  // The re-checks (new bounds settled, pairs of moved bodies) test only before the narrow
  // phase's deadline (as the reserve left it): afterwards they are mandatory work, timed.
  const Clock::time_point rechecksStart = Clock::now();
  const Clock::time_point recheckDeadline = deadlineNow();
  double recheckTestsMs = 0.0;
  // Detect again until no collision remains: only pairs with a body that moved in the last
  // round can collide now, and only where their bounding spheres overlap.
  auto recheckPairs = [&](const std::vector<char>& changed, const std::vector<int>& changedList)
  {
    std::vector<std::pair<int, int>> pairs;
    auto consider = [&](int i, int j)
    {
      if (i > j)
      {
        std::swap(i, j);
      }
      const RigidBody& a = this->Bodies[static_cast<std::size_t>(i)];
      const RigidBody& b = this->Bodies[static_cast<std::size_t>(j)];
      BoundingSphere sa{ this->Centre[static_cast<std::size_t>(i)], a.radius() };
      BoundingSphere sb{ this->Centre[static_cast<std::size_t>(j)], b.radius() };
      if (sa.overlaps(sb))
      {
        pairs.emplace_back(i, j);
      }
    };
    if (queued)
    {
      this->Queue.settle(t1, this->Options.Method);
      for (int k : changedList) // only the bodies that moved (no pass over all n)
      {
        for (int partner : this->Queue.partners(k))
        {
          if (!changed[static_cast<std::size_t>(partner)] || partner > k)
          {
            consider(k, partner);
          }
        }
      }
    }
    else if (this->Options.Schedule == Scheduling::Recompute)
    {
      // The broad phase over the current bounding spheres' boxes.
      std::vector<Aabb> boxes(n);
      for (std::size_t i = 0; i < n; ++i)
      {
        boxes[i].add(this->Centre[i]);
        boxes[i].inflate(this->Bodies[i].radius() * (1.0 + 1e-12));
      }
      for (const auto& [i, j] : findOverlappingPairs(boxes, this->Options.Method))
      {
        if (changed[static_cast<std::size_t>(i)] || changed[static_cast<std::size_t>(j)])
        {
          consider(i, j);
        }
      }
    }
    else
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        for (std::size_t j = i + 1; j < n; ++j)
        {
          if (changed[i] || changed[j])
          {
            consider(static_cast<int>(i), static_cast<int>(j));
          }
        }
      }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
  };
  // The bodies that moved in the last round, as flags and as a list (the rounds touch only
  // those, not all n bodies).
  std::vector<char> changed = moved;
  std::vector<int> changedList;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (changed[k])
    {
      changedList.push_back(static_cast<int>(k));
    }
  }
  std::vector<char> now(n, 0);
  std::vector<int> nowList;
  auto setNow = [&](int k)
  {
    if (!now[static_cast<std::size_t>(k)])
    {
      now[static_cast<std::size_t>(k)] = 1;
      nowList.push_back(k);
    }
  };
  std::vector<std::pair<int, int>> sentBack; // pairs sent back untested (as "maybe"s)
  for (int round = 0; !changedList.empty(); ++round)
  {
    const auto pairs = recheckPairs(changed, changedList);
    for (int k : changedList)
    {
      moved[static_cast<std::size_t>(k)] = 0; // moved == changed at the start of a round
    }
    const bool test = round < 8 && !(budgeted && Clock::now() >= recheckDeadline);
    for (const auto& [i, j] : pairs)
    {
      // Before a response can change them: the motion of an examined body (its pose at t0).
      for (int k : { i, j })
      {
        prepare(static_cast<std::size_t>(k));
        this->materialize(static_cast<std::size_t>(k));
      }
      if (test)
      {
        // Optional work (time the narrow phase left): not part of the re-checks' cost.
        const Clock::time_point testStart = Clock::now();
        ++stats.PairsTested;
        if (atEnd(i, j) && overlapResponse(i, j))
        {
          markMoved(i);
          markMoved(j);
          setNow(i);
          setNow(j);
        }
        recheckTestsMs +=
          std::chrono::duration<double, std::milli>(Clock::now() - testStart).count();
        continue;
      }
      if (stuck(i, j))
      {
        // Sent back (or "maybe") in the last step already: going back again could repeat
        // forever, so the exact test now (mandatory work, a few us; no penetration depth).
        ++stats.PairsTested;
        ++stats.Unstuck;
        if (!atEnd(i, j))
        {
          continue; // no contact: both keep their state
        }
      }
      // Conservative: both back to their collision-free state at t0 (untested).
      bool sent = false;
      for (int k : { i, j })
      {
        if (!reverted[static_cast<std::size_t>(k)])
        {
          // The state at t0: the centre and spin angle from the step's start, that pose.
          const std::size_t u = static_cast<std::size_t>(k);
          if (involved[u])
          {
            prepare(u);
            this->Bodies[u].Where = motion[u].Start;
          }
          else
          {
            this->Centre[u] = this->CentreStart[u];
            this->Angle[u] = this->AngleStart[u];
            this->Stamp[u] = 0;
            this->materialize(u);
          }
          reverted[static_cast<std::size_t>(k)] = 1;
          markMoved(k);
          setNow(k);
          sent = true;
        }
      }
      ++stats.Conservative;
      if (sent)
      {
        sentBack.emplace_back(i, j);
      }
    }
    for (int k : changedList)
    {
      changed[static_cast<std::size_t>(k)] = 0;
    }
    changed.swap(now); // now is all zero again
    changedList.swap(nowList);
    nowList.clear();
  }

  for (const auto& [i, j] : sentBack)
  {
    sendBack(i, j);
  }
  if (!this->LastMaybe.empty())
  {
    // Sorted by pair, each pair once (its longest streak).
    std::sort(this->LastMaybe.begin(),
      this->LastMaybe.end(),
      [](const Streak& x, const Streak& y)
      { return x.first < y.first || (x.first == y.first && x.second > y.second); });
    this->LastMaybe.erase(std::unique(this->LastMaybe.begin(),
                            this->LastMaybe.end(),
                            [](const Streak& x, const Streak& y) { return x.first == y.first; }),
      this->LastMaybe.end());
  }
  phase(stats.ResponseCpuMilliseconds);
  const Clock::time_point renewStart = Clock::now();
  const double rechecksMs =
    std::chrono::duration<double, std::milli>(renewStart - rechecksStart).count() - recheckTestsMs;
  // 5. The queue: renew the examined pairs' bounds and schedule them again.
  if (queued)
  {
    this->Queue.settle(t1, this->Options.Method);
    std::vector<char> renewed(n, 0);
    for (const auto& [i, j] : candidates)
    {
      for (int k : { i, j })
      {
        if (!renewed[static_cast<std::size_t>(k)])
        {
          renewed[static_cast<std::size_t>(k)] = 1;
          this->Queue.update(k, this->boundOf(static_cast<std::size_t>(k), t1), t1, false);
          ++stats.BoundUpdates;
        }
      }
      this->Queue.schedule(i, j, t1);
    }
  }
  phase(stats.RenewCpuMilliseconds);
  if (budgeted)
  {
    // Learn the per-item costs (wall clock, what the deadline is about): running means that
    // rise fast (half the way to a higher sample) and fall slowly (a tenth of the way), so
    // they follow the costly steps, the tail that overruns the budget; each sample at most a
    // quarter of the budget per item (a preempted step must not starve the narrow phase).
    const double most = 0.25 * this->Options.BudgetMs;
    auto learn = [most](double& mean, double total, std::size_t count)
    {
      if (count > 0)
      {
        const double sample = std::min(most, total / double(count));
        mean += (sample > mean ? 0.5 : 0.1) * (sample - mean);
      }
    };
    const double renewMs =
      std::chrono::duration<double, std::milli>(Clock::now() - renewStart).count();
    learn(this->Costs.YesMs, yesMs, yesCount);
    learn(this->Costs.MaybeMs, maybeMs, hits.size() - yesCount);
    learn(this->Costs.RecheckMs, rechecksMs, hits.size());
    learn(this->Costs.RenewMs, renewMs, candidates.size());
  }
  if (this->Options.Adaptive)
  {
    int most = this->Options.MaxDetectionSteps;
    if (budgeted && fixedMs > 0.0)
    {
      // Keep the per-step work (bounds, broad phase, motion) under half the frame budget.
      most = std::max(1, std::min(most, static_cast<int>(0.5 * this->Options.BudgetMs / fixedMs)));
    }
    // Collisions and pairs that needed the (costlier) swept test, per examined pair.
    const double likelihood =
      double(stepCollisions + swept) / double(std::max<std::size_t>(1, candidates.size()));
    if (maybe > 0)
    {
      // Time ran out: fewer, longer steps leave each more of the budget.
      this->Steps = std::max(1, std::min(most, this->Steps / 2));
    }
    else if (queued)
    {
      // The queue examines each pair when it may collide, so the step only follows the
      // fraction of examined pairs that collided or moved fast: shorter above a tenth or when
      // a pair needed the swept test (which costs many distance queries: shorter steps turn
      // it into cheap tests at the step's end), longer below 2 % while no examined pair would
      // need the swept test over a step twice as long.
      if (likelihood > 0.1 || swept > 0)
      {
        this->Steps = std::min(most, this->Steps * 2);
      }
      else if ((likelihood < 0.02 && mostReach < 0.5) || this->Steps > most)
      {
        this->Steps = std::max(1, std::min(most, this->Steps / 2));
      }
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
  this->FrameMotionMs = 0.0;
  for (auto& b : this->Bodies)
  {
    b.Colliding = false;
  }
  const double total = this->Options.FrameSeconds;
  const bool queued = this->Options.Schedule == Scheduling::Queue;
  const int most = std::max(1, this->Options.MaxDetectionSteps);
  const bool keep = this->Options.KeepBudget && this->Options.BudgetMs > 0.0;
  // KeepBudget: the shortest step a frame advances (progress whatever the budget), and the
  // share of the budget the prediction aims at (the rest absorbs its error).
  const double least = total / (4.0 * most);
  const double aim = 0.85 * this->Options.BudgetMs;
  // The frame's detection wall ms so far (motion integration excluded, as in the budget).
  auto spentMs = [this](Clock::time_point at)
  {
    return std::chrono::duration<double, std::milli>(at - this->FrameStart).count() -
           this->FrameMotionMs;
  };
  double done = 0.0;
  while (done < total * (1.0 - 1e-12))
  {
    // The simulated time this frame may still advance: the rest of dt_r, or under KeepBudget
    // what the rest of the budget affords at the learned detection rate.
    double room = total - done;
    if (keep && this->DetectionRateMs > 0.0)
    {
      const double afford = (aim - spentMs(Clock::now())) / this->DetectionRateMs;
      if (afford < room)
      {
        if (stats.DetectionSteps > 0 && afford < least)
        {
          break; // the frame ends here: the simulation falls behind real time
        }
        room = std::min(room, std::max(afford, least));
        this->Slowed = true;
      }
    }
    const Clock::time_point stepStart = Clock::now();
    const double motionBefore = this->FrameMotionMs;
    double dt = std::min(total / this->Steps, room);
    if (queued && this->Options.Adaptive)
    {
      // Hubbard's adaptive step: up to the earliest possible collision, but at least the step
      // the collision likelihood asks for (dt_r / m), at most the rest of the frame.
      // KeepBudget: the horizon renewals (learned cost each, with settle()) may take half the
      // budget left (at least 16 of them); the step ends before those not reached.
      std::size_t renewals = std::numeric_limits<std::size_t>::max();
      if (keep && this->HorizonRenewMs > 0.0)
      {
        const double leftMs = aim - spentMs(stepStart);
        renewals = std::max<std::size_t>(
          16, static_cast<std::size_t>(0.5 * std::max(0.0, leftMs) / this->HorizonRenewMs));
      }
      const double horizonCpu = threadCpuMs();
      const double covered = this->refreshQueue(this->Time, this->Time + room, stats, renewals);
      if (covered - this->Time < room)
      {
        room = covered - this->Time;
        this->Slowed = true;
      }
      const double next = this->Queue.nextTime() - this->Time;
      stats.HorizonCpuMilliseconds += threadCpuMs() - horizonCpu;
      if (!(room > 0.0))
      {
        continue; // renewals only (each call makes at least 16): the frame goes on from here
      }
      dt = std::min(room, std::max(total / std::min(most, this->Steps), next));
    }
    // The step's share of the frame's budget: of dt_r, or of the simulated time the frame
    // affords (its last step gets the whole rest).
    const double planned = done + room;
    done += dt;
    this->detectionStep(dt, std::min(1.0, done / planned), stats);
    ++stats.DetectionSteps;
    this->Time += dt;
    // Learn the detection rate (wall ms per simulated second, motion integration excluded);
    // one preempted step moves it by at most a factor of 2.
    const double stepMs =
      std::chrono::duration<double, std::milli>(Clock::now() - stepStart).count() -
      (this->FrameMotionMs - motionBefore);
    const double sample = std::max(0.0, stepMs) / dt;
    this->DetectionRateMs =
      this->DetectionRateMs > 0.0
        ? 0.75 * this->DetectionRateMs + 0.25 * std::min(sample, 5.0 * this->DetectionRateMs)
        : sample;
  }
  stats.FrameSeconds = total;
  stats.SimulatedSeconds = done;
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
    s.Culled += f.Culled;
    s.Interrupted += f.Interrupted;
    s.CandidatePairs += f.CandidatePairs;
    s.Collisions += f.Collisions;
    s.Maybe += f.Maybe;
    s.Conservative += f.Conservative;
    s.Unstuck += f.Unstuck;
    s.BoundUpdates += f.BoundUpdates;
    s.Rebuilds += f.Rebuilds;
    s.Refreshes += f.Refreshes;
    if (budgetMs > 0.0 && f.detectionMilliseconds() > 1.1 * budgetMs)
    {
      ++s.OverBudgetDetection;
    }
    if (budgetMs > 0.0 && f.detectionCpuMilliseconds() > 1.1 * budgetMs)
    {
      ++s.OverBudgetDetectionCpu;
    }
    s.Missed += f.Missed;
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
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  std::vector<double> detection;
  std::vector<double> detectionCpu;
  std::vector<double> motion;
  std::vector<double> motionCpu;
  for (const FrameStats& f : frames)
  {
    detection.push_back(f.detectionMilliseconds());
    detectionCpu.push_back(f.detectionCpuMilliseconds());
    motion.push_back(f.MotionMilliseconds);
    motionCpu.push_back(f.MotionCpuMilliseconds);
  }
  s.MedianDetectionMs = median(detection);
  s.MedianDetectionCpuMs = median(detectionCpu);
  s.MaxDetectionCpuMs = *std::max_element(detectionCpu.begin(), detectionCpu.end());
  s.MedianMotionMs = median(motion);
  s.MedianMotionCpuMs = median(motionCpu);
  s.MeanDetectionSteps = steps / double(frames.size());
  double simulated = 0.0;
  double real = 0.0;
  for (const FrameStats& f : frames)
  {
    simulated += f.SimulatedSeconds;
    real += f.FrameSeconds;
    if (f.FrameSeconds > 0.0)
    {
      s.MinSimulatedRatio = std::min(s.MinSimulatedRatio, f.SimulatedSeconds / f.FrameSeconds);
    }
  }
  s.SimulatedRatio = real > 0.0 ? simulated / real : 1.0;
  return s;
}
} // namespace parallax
