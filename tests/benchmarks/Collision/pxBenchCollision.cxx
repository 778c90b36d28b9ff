// SPDX-License-Identifier: GPL-3.0-or-later
// Side-by-side timings of Parallax::Collision against FCL 0.7 and Bullet 3.24, in one process,
// peers interleaved round by round; prints Markdown tables (docs/benchmarks/Collision.md).
//
//   px-bench-collision [--quick] [--rounds R] [--time-critical | --queue]
//                      [--objects N] [--frames F] [--budget B] [--stagger S] (the
//                      time-critical table for N objects, F frames, budget B ms, stagger S only)
#include "pxBroadPhase.h"
#include "pxCollisionMesh.h"
#include "pxCollisionSimulation.h"
#include "pxCollisionTestUtilities.h"
#include "pxMeshFile.h"
#include "pxNarrowPhase.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace parallax;

namespace
{
using test::median;

/**
 * The benchmark's clock: CPU time of this thread, so that other processes on the shared 2-core
 * machine do not count; the time-critical tables give wall time and CPU time side by side.
 */
struct CpuClock
{
  static double now() { return test::threadCpuMs(); }
};

double msSince(double start)
{
  return CpuClock::now() - start;
}

/** FCL's generateRandomTransforms over FCL's extents for env/rob (test_fcl_utility.h). */
std::vector<Pose> fclRandomPoses(std::size_t count, unsigned seed)
{
  return test::fclRandomPoses({ -3000, -3000, 0, 3000, 3000, 3000 }, count, seed);
}

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> fclModel(const TriangleMesh& mesh)
{
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points;
  for (const auto& p : mesh.Points)
  {
    points.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<fcl::Triangle> triangles;
  for (const auto& t : mesh.Triangles)
  {
    triangles.emplace_back(t[0], t[1], t[2]);
  }
  model->beginModel();
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

fcl::Transform3d fclTransform(const Pose& p)
{
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  fcl::Matrix3d r;
  r << p.R[0], p.R[1], p.R[2], p.R[3], p.R[4], p.R[5], p.R[6], p.R[7], p.R[8];
  tf.linear() = r;
  tf.translation() = fcl::Vector3d(p.T[0], p.T[1], p.T[2]);
  return tf;
}

void benchMeshMesh(std::size_t poseCount, int rounds)
{
  const std::string dir = std::string(PARALLAX_TEST_DATA_DIR) + "/Collision/";
  const TriangleMesh envMesh = readTriangleMesh(dir + "env.obj");
  const TriangleMesh robMesh = readTriangleMesh(dir + "rob.obj");
  const CollisionMesh env(envMesh, "env.obj");
  const CollisionMesh rob(robMesh, "rob.obj");
  const auto envFcl = fclModel(envMesh);
  const auto robFcl = fclModel(robMesh);
  const auto poses = fclRandomPoses(poseCount, 1);
  const fcl::Transform3d identity = fcl::Transform3d::Identity();

  std::vector<double> oursAll, fclAll, oursFirst, fclFirst;
  std::size_t disagreeBool = 0, disagreeCount = 0, colliding = 0;
  for (int r = 0; r < rounds; ++r)
  {
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
      const fcl::Transform3d tf = fclTransform(poses[i]);
      // All intersecting pairs.
      auto t0 = CpuClock::now();
      const MeshContact ours = collide(env, poses[i], rob, Pose::identity());
      oursAll.push_back(msSince(t0));
      fcl::CollisionRequestd all(1000000, false);
      fcl::CollisionResultd resultAll;
      t0 = CpuClock::now();
      fcl::collide(envFcl.get(), tf, robFcl.get(), identity, all, resultAll);
      fclAll.push_back(msSince(t0));
      // Yes/no only.
      NarrowPhaseOptions first;
      first.StopAtFirst = true;
      first.CheckContainment = false;
      t0 = CpuClock::now();
      const bool oursBool = collide(env, poses[i], rob, Pose::identity(), first).Collide;
      oursFirst.push_back(msSince(t0));
      fcl::CollisionRequestd one(1, false);
      fcl::CollisionResultd resultOne;
      t0 = CpuClock::now();
      fcl::collide(envFcl.get(), tf, robFcl.get(), identity, one, resultOne);
      fclFirst.push_back(msSince(t0));
      if (r == 0)
      {
        colliding += ours.Collide ? 1 : 0;
        disagreeBool += (ours.Collide != resultAll.isCollision()) || (oursBool != ours.Collide);
        disagreeCount += ours.TrianglePairs.size() != resultAll.numContacts();
      }
    }
  }
  std::printf("\n## env.obj (2180 triangles, moved) against rob.obj (216), %zu FCL random poses "
              "x %d rounds\n\n",
    poses.size(),
    rounds);
  std::printf("colliding poses: %zu (%.1f %%); disagreements with FCL OBBRSS: %zu yes/no, %zu "
              "pair counts\n\n",
    colliding,
    100.0 * double(colliding) / double(poses.size()),
    disagreeBool,
    disagreeCount);
  std::printf("| query | Parallax median ms | FCL OBBRSS median ms | ratio |\n|---|---|---|---|\n");
  std::printf("| all intersecting pairs | %.4f | %.4f | %.2f |\n",
    median(oursAll),
    median(fclAll),
    median(oursAll) / median(fclAll));
  std::printf("| yes/no (first pair) | %.4f | %.4f | %.2f |\n",
    median(oursFirst),
    median(fclFirst),
    median(oursFirst) / median(fclFirst));
}

/** N moving boxes, about 1.25 overlaps per box, precomputed frames (the same for all). */
std::vector<std::vector<Aabb>> movingBoxes(std::size_t n, int frames, unsigned seed)
{
  std::mt19937 random(seed);
  const double world = 100.0 * std::cbrt(double(n) / 1000.0);
  const double size = 0.5 * world * std::cbrt(1.25 / double(n));
  std::uniform_real_distribution<double> pos(0.0, world - size);
  std::uniform_real_distribution<double> vel(-0.1 * size, 0.1 * size);
  std::vector<std::array<double, 3>> p(n), v(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    p[i] = { pos(random), pos(random), pos(random) };
    v[i] = { vel(random), vel(random), vel(random) };
  }
  std::vector<std::vector<Aabb>> all;
  for (int f = 0; f < frames; ++f)
  {
    std::vector<Aabb> boxes(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        p[i][k] += v[i][k];
        if (p[i][k] < 0 || p[i][k] > world - size)
        {
          v[i][k] = -v[i][k];
          p[i][k] += 2 * v[i][k];
        }
        boxes[i].Min[k] = p[i][k];
        boxes[i].Max[k] = p[i][k] + size;
      }
    }
    all.push_back(std::move(boxes));
  }
  return all;
}

struct BroadRow
{
  std::size_t N;
  std::vector<double> Ms[8];
  std::size_t Pairs[8] = {};
};

bool fclCount(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data)
{
  // FCL reports AABB-overlapping pairs; count those whose boxes really overlap (as ours).
  if (a->getAABB().overlap(b->getAABB()))
  {
    ++*static_cast<std::size_t*>(data);
  }
  return false;
}

void benchBroadPhase(const std::vector<std::size_t>& sizes, int rounds)
{
  const std::vector<BroadPhase> ours = { BroadPhase::Grid,
    BroadPhase::SweepAndPrune,
    BroadPhase::Kd,
    BroadPhase::Octree,
    BroadPhase::AllPairs };
  std::vector<BroadRow> rows;
  for (std::size_t n : sizes)
  {
    const int frames = n >= 100000 ? 3 : (n >= 10000 ? 10 : 30);
    const auto scene = movingBoxes(n, frames, 42);
    BroadRow row;
    row.N = n;
    // FCL dynamic AABB tree manager, boxes registered once and moved every frame.
    auto boxShape = std::make_shared<fcl::Boxd>(scene[0][0].Max[0] - scene[0][0].Min[0],
      scene[0][0].Max[0] - scene[0][0].Min[0],
      scene[0][0].Max[0] - scene[0][0].Min[0]);
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
    std::vector<fcl::CollisionObjectd*> raw;
    for (std::size_t i = 0; i < n; ++i)
    {
      objects.push_back(std::make_unique<fcl::CollisionObjectd>(boxShape));
      const auto c = scene[0][i].center();
      objects.back()->setTranslation(fcl::Vector3d(c[0], c[1], c[2]));
      objects.back()->computeAABB();
      raw.push_back(objects.back().get());
    }
    fcl::DynamicAABBTreeCollisionManagerd manager;
    manager.registerObjects(raw);
    manager.setup();
    // Bullet dbvt broad phase.
    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher(&configuration);
    btDbvtBroadphase dbvt;
    std::vector<btBroadphaseProxy*> proxies;
    for (std::size_t i = 0; i < n; ++i)
    {
      const Aabb& b = scene[0][i];
      proxies.push_back(dbvt.createProxy(btVector3(b.Min[0], b.Min[1], b.Min[2]),
        btVector3(b.Max[0], b.Max[1], b.Max[2]),
        BOX_SHAPE_PROXYTYPE,
        nullptr,
        1,
        -1,
        &dispatcher));
    }
    dbvt.calculateOverlappingPairs(&dispatcher);
    const std::size_t oursCount = ours.size() - (n >= 100000 ? 1 : 0) - (n > 10000 ? 0 : 0);
    for (int r = 0; r < rounds; ++r)
    {
      for (std::size_t m = 0; m < oursCount; ++m)
      {
        if (ours[m] == BroadPhase::AllPairs && n > 10000)
        {
          continue;
        }
        for (const auto& boxes : scene)
        {
          const auto t0 = CpuClock::now();
          const auto pairs = findOverlappingPairs(boxes, ours[m]);
          row.Ms[m].push_back(msSince(t0));
          row.Pairs[m] = pairs.size();
        }
      }
      for (const auto& boxes : scene)
      {
        const auto t0 = CpuClock::now();
        for (std::size_t i = 0; i < n; ++i)
        {
          const auto c = boxes[i].center();
          objects[i]->setTranslation(fcl::Vector3d(c[0], c[1], c[2]));
          objects[i]->computeAABB();
        }
        manager.update();
        std::size_t count = 0;
        manager.collide(&count, fclCount);
        row.Ms[5].push_back(msSince(t0));
        row.Pairs[5] = count;
      }
      for (const auto& boxes : scene)
      {
        const auto t0 = CpuClock::now();
        for (std::size_t i = 0; i < n; ++i)
        {
          const Aabb& b = boxes[i];
          dbvt.setAabb(proxies[i],
            btVector3(b.Min[0], b.Min[1], b.Min[2]),
            btVector3(b.Max[0], b.Max[1], b.Max[2]),
            &dispatcher);
        }
        dbvt.calculateOverlappingPairs(&dispatcher);
        row.Ms[6].push_back(msSince(t0));
        row.Pairs[6] =
          static_cast<std::size_t>(dbvt.getOverlappingPairCache()->getNumOverlappingPairs());
      }
    }
    rows.push_back(std::move(row));
    std::fprintf(stderr, "broad phase N = %zu done\n", n);
  }
  std::printf("\n## Broad phase: N moving boxes (about 1.25 overlaps per box), ms per frame "
              "(update + all overlapping pairs), medians of %d rounds\n\n",
    rounds);
  std::printf("| N | grid | sap | bsp | octree | all | FCL DynamicAABBTree | Bullet dbvt | pairs "
              "(ours / FCL / Bullet) | ratio grid / best peer "
              "|\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const BroadRow& row : rows)
  {
    std::printf("| %zu |", row.N);
    for (int m = 0; m < 7; ++m)
    {
      if (row.Ms[m].empty())
      {
        std::printf(" - |");
      }
      else
      {
        std::printf(" %.3f |", median(row.Ms[m]));
      }
    }
    const double best = std::min(median(row.Ms[5]), median(row.Ms[6]));
    std::printf(" %zu / %zu / %zu | %.2f |\n",
      row.Pairs[0],
      row.Pairs[5],
      row.Pairs[6],
      median(row.Ms[0]) / best);
  }
  // Fitted exponent: least squares of log t against log N.
  const char* names[7] = { "grid", "sap", "bsp", "octree", "all", "FCL", "Bullet" };
  std::printf("\nFitted scaling exponent (t ~ N^k, least squares over the sizes):");
  for (int m = 0; m < 7; ++m)
  {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int count = 0;
    for (const BroadRow& row : rows)
    {
      if (row.Ms[m].empty())
      {
        continue;
      }
      const double x = std::log(double(row.N));
      const double y = std::log(median(row.Ms[m]));
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      ++count;
    }
    if (count >= 2)
    {
      const double k = (count * sxy - sx * sy) / (count * sxx - sx * sx);
      std::printf(" %s %.2f;", names[m], k);
    }
  }
  std::printf("\n");
}

std::string loadAverage()
{
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (!f)
  {
    return "unknown";
  }
  char text[128] = {};
  const bool ok = std::fgets(text, sizeof(text), f) != nullptr;
  std::fclose(f);
  std::string s = ok ? text : "unknown";
  return s.substr(0, s.find(' ', s.find(' ', s.find(' ') + 1) + 1)); // the three averages
}

/**
 * Hubbard's queue against recomputing every bound and the broad phase every step, on the same
 * generated scene (same seed and steps: fixed m = 2 for both, then the queue's adaptive dt_d).
 */
void benchQueue(const std::vector<int>& objects, int frames, int rounds)
{
  std::printf("\n## Time-critical scheduling: queue against recompute-everything, generated "
              "scene, %d frames x %d rounds, grid broad phase, no budget (load average before: "
              "%s)\n\n",
    frames,
    rounds,
    loadAverage().c_str());
  std::printf("| objects | scheduling | dt_d | median ms (wall) | median ms (CPU) | pairs "
              "examined / frame | bounds computed / frame | narrow tests / frame | collisions | "
              "ratio CPU to recompute |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : objects)
  {
    struct Variant
    {
      const char* Name;
      Scheduling Schedule;
      bool Adaptive;
    };
    const Variant variants[] = { { "recompute", Scheduling::Recompute, false },
      { "queue", Scheduling::Queue, false },
      { "queue", Scheduling::Queue, true } };
    std::vector<std::vector<double>> wall(3), cpu(3);
    std::vector<double> examined(3), bounds(3), tests(3), collisions(3);
    for (int r = 0; r < rounds; ++r)
    {
      for (std::size_t v = 0; v < 3; ++v) // interleaved round by round
      {
        SimulationOptions options;
        options.Objects = n;
        options.Method = BroadPhase::Grid;
        options.Schedule = variants[v].Schedule;
        options.Adaptive = variants[v].Adaptive;
        options.DetectionSteps = 2;
        CollisionSimulation simulation(options);
        for (int f = 0; f < frames; ++f)
        {
          const FrameStats s = simulation.frame();
          wall[v].push_back(s.Milliseconds);
          cpu[v].push_back(s.CpuMilliseconds);
          if (r == 0)
          {
            examined[v] += double(s.CandidatePairs) / frames;
            bounds[v] += double(s.BoundUpdates) / frames;
            tests[v] += double(s.PairsTested) / frames;
            collisions[v] += double(s.Collisions);
          }
        }
      }
    }
    for (std::size_t v = 0; v < 3; ++v)
    {
      std::printf("| %d | %s | %s | %.3f | %.3f | %.0f | %.0f | %.0f | %.0f | %.2f |\n",
        n,
        variants[v].Name,
        variants[v].Adaptive ? "adaptive" : "dt_r / 2",
        median(wall[v]),
        median(cpu[v]),
        examined[v],
        bounds[v],
        tests[v],
        collisions[v],
        median(cpu[v]) / median(cpu[0]));
    }
  }
  std::printf("\n(load average after: %s)\n", loadAverage().c_str());
}

void benchTimeCritical(const std::vector<int>& objects,
  int frames,
  double onlyBudget,
  double onlyStagger)
{
  std::printf("\n## Time-critical mode: generated scene, %d frames, grid broad phase, queue "
              "scheduling (adaptive), wall-clock and thread CPU times (load average before: "
              "%s)\n\n",
    frames,
    loadAverage().c_str());
  std::printf(
    "Detection = frame minus motion integration (what the budget governs); frame = the whole "
    "frame() call (the earlier definition); render = materialising every pose for rendering "
    "(bodies()), after the frame. Within = frames <= 1.1 x budget. Stagger 0: the whole "
    "horizon rebuilt at once (the earlier scheme); 0.9: staggered horizons. Keep: KeepBudget (a "
    "frame that cannot afford dt_r advances less simulated time); sim = simulated over real "
    "time (all frames, and the slowest frame).\n\n");
  std::printf("| objects | budget ms | stagger | keep | sim %% (min) | detection CPU median ms | "
              "detection CPU max ms | "
              "within (detection, CPU) | within (detection, wall) | frame CPU median ms | "
              "within (frame, CPU) | within (frame, wall) | motion CPU median ms | render CPU "
              "median ms | horizon renewals / frame | pairs tested | collisions | still maybe "
              "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : objects)
  {
    for (double budget : { 1.0, 16.0 })
    {
      if (onlyBudget > 0.0 && budget != onlyBudget)
      {
        continue;
      }
      for (double stagger : { 0.0, 0.9 })
      {
        if (onlyStagger >= 0.0 && stagger != onlyStagger)
        {
          continue;
        }
        for (bool keep : { false, true })
        {
          if (keep && stagger == 0.0)
          {
            continue; // KeepBudget with the default stagger only
          }
          SimulationOptions options;
          options.KeepBudget = keep;
          options.Objects = n;
          options.Method = BroadPhase::Grid;
          options.BudgetMs = budget;
          options.Stagger = stagger;
          CollisionSimulation simulation(options);
          std::vector<FrameStats> all;
          std::vector<double> render;
          for (int f = 0; f < frames; ++f)
          {
            all.push_back(simulation.frame());
            const double start = test::threadCpuMs();
            const auto& bodies = simulation.bodies();
            render.push_back(test::threadCpuMs() - start + 0.0 * double(bodies.size()));
          }
          const auto s = CollisionSimulation::summarize(all, budget);
          const auto& q = simulation.queueStatistics();
          {
            std::vector<double> ho, sc, na, re, rn;
            for (const FrameStats& f : all)
            {
              ho.push_back(f.HorizonCpuMilliseconds);
              sc.push_back(f.ScheduleCpuMilliseconds);
              na.push_back(f.NarrowCpuMilliseconds);
              re.push_back(f.ResponseCpuMilliseconds);
              rn.push_back(f.RenewCpuMilliseconds);
            }
            std::fprintf(stderr,
              "N = %d, budget %.0f, stagger %.1f, keep %d: phases (CPU median ms): horizon "
              "renewals "
              "%.3f schedule %.3f narrow %.3f response %.3f renew %.3f\n",
              n,
              budget,
              stagger,
              int(keep),
              median(ho),
              median(sc),
              median(na),
              median(re),
              median(rn));
          }
          std::fprintf(stderr,
            "queue: rebuilds %zu refreshes %zu settled %zu grid visits %zu pairs %zu heap %zu "
            "times %zu extensions %zu\n",
            q.Rebuilds,
            q.Refreshes,
            q.Settled,
            q.GridVisits,
            q.HorizonPairs,
            q.HeapSize,
            q.TimesComputed,
            q.Extensions);
          std::printf(
            "| %d | %.0f | %.1f | %s | %.1f (%.1f) | %.3f | %.3f | %.1f %% | %.1f %% | %.3f | "
            "%.1f %% | %.1f %% | %.3f | %.3f | %.0f | %zu | %zu | %zu |\n",
            n,
            budget,
            stagger,
            keep ? "yes" : "no",
            100.0 * s.SimulatedRatio,
            100.0 * s.MinSimulatedRatio,
            s.MedianDetectionCpuMs,
            s.MaxDetectionCpuMs,
            100.0 * double(s.Frames - s.OverBudgetDetectionCpu) / double(s.Frames),
            100.0 * double(s.Frames - s.OverBudgetDetection) / double(s.Frames),
            s.MedianCpuMs,
            100.0 * double(s.Frames - s.OverBudgetCpu) / double(s.Frames),
            100.0 * double(s.Frames - s.OverBudget) / double(s.Frames),
            s.MedianMotionCpuMs,
            median(render),
            double(s.Refreshes + s.Rebuilds * std::size_t(n)) / double(s.Frames),
            s.PairsTested,
            s.Collisions,
            s.Maybe);
        }
      }
    }
  }
  std::printf("\n(load average after: %s)\n", loadAverage().c_str());
}
} // namespace

int main(int argc, char** argv)
{
  bool quick = false;
  bool onlyTimeCritical = false;
  bool onlyQueue = false;
  int rounds = 5;
  int objects = 0;       // --objects N: the time-critical table for N objects only
  int frames = 0;        // --frames F: its number of frames
  double budget = 0.0;   // --budget B: only that budget (1 or 16)
  double stagger = -1.0; // --stagger S: only that stagger (0 or 0.9)
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--time-critical"))
    {
      onlyTimeCritical = true;
    }
    else if (!std::strcmp(argv[i], "--queue"))
    {
      onlyQueue = true;
    }
    else if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc)
    {
      rounds = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--objects") && i + 1 < argc)
    {
      objects = std::max(1, std::atoi(argv[++i]));
      onlyTimeCritical = true;
    }
    else if (!std::strcmp(argv[i], "--budget") && i + 1 < argc)
    {
      budget = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--stagger") && i + 1 < argc)
    {
      stagger = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
    }
  }
  std::printf(
    "# px-bench-collision%s, %d rounds (single thread)\n", quick ? " --quick" : "", rounds);
  if (onlyQueue)
  {
    benchQueue(quick ? std::vector<int>{ 1000 } : std::vector<int>{ 1000, 8000 },
      quick ? 30 : 60,
      quick ? 1 : rounds);
    return 0;
  }
  if (!onlyTimeCritical)
  {
    benchMeshMesh(quick ? 300 : 2000, rounds);
    benchBroadPhase(quick ? std::vector<std::size_t>{ 1000, 10000 }
                          : std::vector<std::size_t>{ 1000, 10000, 100000 },
      rounds);
  }
  if (!onlyTimeCritical)
  {
    benchQueue(quick ? std::vector<int>{ 1000 } : std::vector<int>{ 1000, 8000 },
      quick ? 30 : 60,
      quick ? 1 : rounds);
  }
  benchTimeCritical(objects > 0 ? std::vector<int>{ objects }
                    : quick     ? std::vector<int>{ 1000 }
                                : std::vector<int>{ 1000, 10000 },
    frames > 0 ? frames
    : quick    ? 60
               : 200,
    budget,
    stagger);
  return 0;
}
