// SPDX-License-Identifier: GPL-3.0-or-later
// The seed's detection loop: no collision remains after a frame, no tunnelling, the broad
// phase does not change the outcome, and the budgeted mode stays conservative.
#include "pxCollisionSimulation.h"
#include "pxNarrowPhase.h"

#include <gtest/gtest.h>

#include <memory>

using namespace parallax;

namespace
{
/** Exact check over all pairs (no broad phase): does any pair of bodies collide? */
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

TEST(CollisionSimulation, NoCollisionRemainsAfterAFrame)
{
  SimulationOptions options;
  options.Objects = 64;
  options.Speed = 20.0;
  CollisionSimulation simulation(options);
  EXPECT_EQ(collidingPairs(simulation.bodies()), 0U);
  std::size_t collisions = 0;
  for (int f = 0; f < 30; ++f)
  {
    const FrameStats stats = simulation.frame();
    collisions += stats.Collisions;
    EXPECT_EQ(stats.Maybe, 0U); // no budget: every answer exact
    ASSERT_EQ(collidingPairs(simulation.bodies()), 0U) << "frame " << f;
  }
  EXPECT_GT(collisions, 0U); // the scene is dense enough to collide
}

TEST(CollisionSimulation, BudgetedModeStaysConservative)
{
  SimulationOptions options;
  options.Objects = 64;
  options.Speed = 20.0;
  options.BudgetMs = 0.02; // far too little: most pairs stay "maybe"
  CollisionSimulation simulation(options);
  std::size_t maybe = 0;
  for (int f = 0; f < 20; ++f)
  {
    maybe += simulation.frame().Maybe;
    ASSERT_EQ(collidingPairs(simulation.bodies()), 0U) << "frame " << f;
  }
  EXPECT_GT(maybe, 0U);
}

TEST(CollisionSimulation, AmpleBudgetEqualsTheExactLoop)
{
  // The deadline model (reserves for the responses, the open pairs and the renewals, learned
  // costs) must not stop a test while there is time: under a budget far above the frame's
  // cost every answer is exact, and the motion equals the loop without a budget (the exact
  // test in one pass) frame by frame, body by body.
  SimulationOptions exact;
  exact.Objects = 125;
  exact.Speed = 15.0;
  SimulationOptions ample = exact;
  ample.BudgetMs = 1000.0;
  CollisionSimulation reference(exact);
  CollisionSimulation budgeted(ample);
  std::size_t collisions = 0;
  for (int f = 0; f < 20; ++f)
  {
    const FrameStats r = reference.frame();
    const FrameStats b = budgeted.frame();
    EXPECT_EQ(b.Maybe, 0U) << "frame " << f;
    EXPECT_EQ(b.Conservative, r.Conservative) << "frame " << f;
    EXPECT_EQ(b.Collisions, r.Collisions) << "frame " << f;
    EXPECT_EQ(b.CandidatePairs, r.CandidatePairs) << "frame " << f;
    collisions += r.Collisions;
  }
  EXPECT_GT(collisions, 0U); // the scene collides
  const auto& rb = reference.bodies();
  const auto& bb = budgeted.bodies();
  for (std::size_t i = 0; i < rb.size(); ++i)
  {
    EXPECT_EQ(bb[i].Where.T, rb[i].Where.T) << "body " << i;
  }
}

TEST(CollisionSimulation, EveryBroadPhaseGivesTheSameMotion)
{
  std::vector<std::vector<RigidBody>> finals;
  std::vector<std::size_t> candidates;
  for (BroadPhase method : allBroadPhases())
  {
    SimulationOptions options;
    options.Objects = 125;
    options.Speed = 15.0;
    options.Method = method;
    CollisionSimulation simulation(options);
    std::size_t total = 0;
    for (int f = 0; f < 12; ++f)
    {
      total += simulation.frame().CandidatePairs;
    }
    finals.push_back(simulation.bodies());
    candidates.push_back(total);
  }
  for (std::size_t m = 1; m < finals.size(); ++m)
  {
    EXPECT_EQ(candidates[m], candidates[0]) << broadPhaseName(allBroadPhases()[m]);
    for (std::size_t i = 0; i < finals[0].size(); ++i)
    {
      EXPECT_EQ(finals[m][i].Where.T, finals[0][i].Where.T)
        << broadPhaseName(allBroadPhases()[m]) << " body " << i;
    }
  }
}

TEST(CollisionSimulation, FastObjectDoesNotTunnelThroughAThinPlate)
{
  TriangleMesh plate;
  plate.Points = { { -3, -3, 0 }, { 3, -3, 0 }, { 3, 3, 0 }, { -3, 3, 0 } };
  plate.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  RigidBody wall;
  wall.Mesh = std::make_shared<const CollisionMesh>(plate, "plate");
  wall.InverseMass = 0.0; // immovable
  RigidBody bullet;
  bullet.Mesh = std::make_shared<const CollisionMesh>(
    TriangleMesh::box({ -0.05, -0.05, -0.05 }, { 0.05, 0.05, 0.05 }), "bullet");
  bullet.Where = Pose::translation(0.0, 0.0, 1.0); // above the plate's centre: bounces straight
  bullet.Velocity = { 0, 0, -150.0 }; // 2.5 units per 1/60 s step: through the plate in one
  Aabb world;
  world.Min = { -10, -10, -10 };
  world.Max = { 10, 10, 10 };
  SimulationOptions options;
  options.DetectionSteps = 1;
  options.Adaptive = false;
  CollisionSimulation simulation({ wall, bullet }, world, options);
  bool hit = false;
  for (int f = 0; f < 10; ++f)
  {
    const FrameStats stats = simulation.frame();
    if (!hit && stats.Collisions > 0)
    {
      hit = true;
      // It bounced off the immovable plate (restitution 0.9), from the time of impact.
      EXPECT_NEAR(simulation.bodies()[1].Velocity[2], 0.9 * 150.0, 1e-9);
    }
    EXPECT_GT(simulation.bodies()[1].Where.T[2], 0.0) << "tunnelled in frame " << f;
  }
  EXPECT_TRUE(hit);
  // The plate stayed where it was.
  EXPECT_EQ(simulation.bodies()[0].Where.T, (std::array<double, 3>{ 0, 0, 0 }));
}

TEST(CollisionSimulation, SummaryStatistics)
{
  std::vector<FrameStats> frames(5);
  const double ms[5] = { 3, 1, 2, 10, 1.05 };
  for (int i = 0; i < 5; ++i)
  {
    frames[static_cast<std::size_t>(i)].Milliseconds = ms[i];
    frames[static_cast<std::size_t>(i)].PairsTested = 2;
  }
  const SimulationSummary s = CollisionSimulation::summarize(frames, 1.0);
  EXPECT_DOUBLE_EQ(s.MedianMs, 2.0);
  EXPECT_DOUBLE_EQ(s.MaxMs, 10.0);
  EXPECT_DOUBLE_EQ(s.MeanMs, 17.05 / 5.0);
  EXPECT_EQ(s.PairsTested, 10U);
  EXPECT_EQ(s.OverBudget, 3U); // 3, 2 and 10 ms exceed 1.1 ms
}
