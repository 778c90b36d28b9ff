// SPDX-License-Identifier: GPL-3.0-or-later
// Swept tests for rotation and translation: mesh distance against brute force and analytic
// values, conservative advancement against analytic first contact times (a spinning thin
// blade that a test at the step ends misses), and no tunnelling in the simulation.
#include "pxCollisionSimulation.h"
#include "pxMeshDistance.h"
#include "pxNarrowPhase.h"
#include "pxRigidMotion.h"
#include "pxTimeOfImpact.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <random>

using namespace parallax;

namespace
{
const double pi = 3.14159265358979323846;

std::shared_ptr<const CollisionMesh> box(const std::array<double, 3>& lo,
  const std::array<double, 3>& hi,
  const char* name)
{
  return std::make_shared<const CollisionMesh>(TriangleMesh::box(lo, hi), name);
}

/** The blade: half length 1, half width and thickness w, along x, centred at the origin. */
const double w = 0.01;
std::shared_ptr<const CollisionMesh> blade()
{
  return box({ -1, -w, -w }, { 1, w, w }, "blade");
}

/**
 * The post: x in [0.4, 0.6], y in [0.2, 0.3], z in [-0.5, 0.5]. A blade turning
 * counter-clockwise about z first touches its corner (0.6, 0.2) with its face y = w, at the
 * angle atan2(0.2, 0.6) - asin(w / |(0.6, 0.2)|).
 */
std::shared_ptr<const CollisionMesh> post()
{
  return box({ 0.4, 0.2, -0.5 }, { 0.6, 0.3, 0.5 }, "post");
}
double firstContactAngle()
{
  return std::atan2(0.2, 0.6) - std::asin(w / std::hypot(0.6, 0.2));
}

double bruteForceDistance(const CollisionMesh& a,
  const Pose& pa,
  const CollisionMesh& b,
  const Pose& pb)
{
  double best = 1e300;
  for (const auto& ta : a.mesh().Triangles)
  {
    std::array<std::array<double, 3>, 3> wa;
    for (int k = 0; k < 3; ++k)
    {
      wa[k] = pa.apply(a.mesh().Points[ta[k]]);
    }
    for (const auto& tb : b.mesh().Triangles)
    {
      std::array<std::array<double, 3>, 3> wb;
      for (int k = 0; k < 3; ++k)
      {
        wb[k] = pb.apply(b.mesh().Points[tb[k]]);
      }
      const double* x[3] = { wa[0].data(), wa[1].data(), wa[2].data() };
      const double* y[3] = { wb[0].data(), wb[1].data(), wb[2].data() };
      double p[3];
      double q[3];
      best = std::min(best, triangleDistance(x, y, p, q));
    }
  }
  return best;
}
// The plate [-5, 5]^2 in z = 0, two triangles.
TriangleMesh squarePlate()
{
  TriangleMesh plate;
  plate.Points = { { -5, -5, 0 }, { 5, -5, 0 }, { 5, 5, 0 }, { -5, 5, 0 } };
  plate.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  return plate;
}

// A body at height z moving down by 10 in one step.
RigidMotion fallingTenFrom(double z)
{
  RigidMotion fall = RigidMotion::still(Pose::translation(0, 0, z), { 0, 0, 0 });
  fall.Displacement = { 0, 0, -10 };
  return fall;
}
} // namespace

TEST(MeshDistance, TrianglesAnalytic)
{
  const double a0[3] = { 0, 0, 0 }, a1[3] = { 1, 0, 0 }, a2[3] = { 0, 1, 0 };
  const double* a[3] = { a0, a1, a2 };
  double p[3];
  double q[3];
  // A parallel triangle 2 above: face-face distance 2.
  const double b0[3] = { 0.1, 0.1, 2 }, b1[3] = { 0.3, 0.1, 2 }, b2[3] = { 0.1, 0.3, 2 };
  const double* b[3] = { b0, b1, b2 };
  EXPECT_DOUBLE_EQ(triangleDistance(a, b, p, q), 2.0);
  // Skew edges: the segment (0.5, -1, 1)-(0.5, 1, 1) passes 1 above the edge y = 0.
  const double c0[3] = { 0.5, -1, 1 }, c1[3] = { 0.5, 1, 1 }, c2[3] = { 0.5, 0, 5 };
  const double* c[3] = { c0, c1, c2 };
  EXPECT_NEAR(triangleDistance(a, c, p, q), 1.0, 1e-15);
  // Piercing (no vertex near the other triangle): 0.
  const double d0[3] = { 0.2, 0.2, -1 }, d1[3] = { 0.2, 0.2, 1 }, d2[3] = { 5, 5, 0 };
  const double* d[3] = { d0, d1, d2 };
  EXPECT_EQ(triangleDistance(a, d, p, q), 0.0);
}

TEST(MeshDistance, EqualsBruteForceUnderRandomPoses)
{
  const CollisionMesh s1(TriangleMesh::icosphere({ 0, 0, 0 }, 1.0, 1), "s1");
  const CollisionMesh b1(TriangleMesh::box({ -0.5, -0.2, -0.3 }, { 0.5, 0.2, 0.3 }), "b1");
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 60; ++trial)
  {
    double ax = u(random), ay = u(random), az = u(random);
    const double l = std::sqrt(ax * ax + ay * ay + az * az);
    const Pose pose = Pose::axisAngle(
      ax / l, ay / l, az / l, 3 * u(random), { 2.5 * u(random), 2.5 * u(random), 2.5 * u(random) });
    const MeshDistance d = meshDistance(s1, Pose::identity(), b1, pose);
    EXPECT_NEAR(d.Distance, bruteForceDistance(s1, Pose::identity(), b1, pose), 1e-12)
      << "trial " << trial;
    EXPECT_EQ(
      d.Distance == 0.0, collide(s1, Pose::identity(), b1, pose, {}).TrianglePairs.size() > 0);
  }
  // Two unit boxes 0.25 apart along x.
  const CollisionMesh u1(TriangleMesh::box({ 0, 0, 0 }, { 1, 1, 1 }), "u1");
  EXPECT_NEAR(
    meshDistance(u1, Pose::identity(), u1, Pose::translation(1.25, 0.5, 0)).Distance, 0.25, 1e-15);
}

TEST(RigidMotion, BetweenReproducesTheEndPose)
{
  const Pose start = Pose::axisAngle(0, 0, 1, 0.3, { 1, 2, 3 });
  for (double angle : { 0.0, 0.5, 2.0, 3.1, pi })
  {
    const double l = std::sqrt(1.0 + 4.0 + 9.0);
    const Pose end = Pose::axisAngle(1 / l, 2 / l, 3 / l, angle, { 0, 0, 0 }) * start;
    const RigidMotion m = RigidMotion::between(start, end, { 0.1, 0.2, 0.3 });
    EXPECT_NEAR(m.Angle, angle, 1e-7);
    const Pose at = m.at(1.0);
    for (int k = 0; k < 9; ++k)
    {
      EXPECT_NEAR(at.R[k], end.R[k], 1e-9) << "angle " << angle;
    }
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(at.T[k], end.T[k], 1e-9) << "angle " << angle;
    }
  }
}

TEST(TimeOfImpact, SpinningBladeFirstContactIsAnalytic)
{
  const auto a = blade();
  const auto b = post();
  const double turn = 2.0; // radians in one step: from 0 to about 115 degrees
  RigidMotion spin = RigidMotion::still(Pose::identity(), { 0, 0, 0 });
  spin.Axis = { 0, 0, 1 };
  spin.Angle = turn;
  const RigidMotion still = RigidMotion::still(Pose::identity(), b->sphere().Center);
  // A test at the ends of the step misses it (the blade is past the post at s = 1) ...
  EXPECT_FALSE(collide(*a, spin.at(0.0), *b, Pose::identity()).Collide);
  EXPECT_FALSE(collide(*a, spin.at(1.0), *b, Pose::identity()).Collide);
  // ... and so does the translation-only swept test.
  EXPECT_FALSE(collideSwept(*a, Pose::identity(), { 0, 0, 0 }, *b, Pose::identity()).Collide);
  TimeOfImpactOptions options;
  options.Tolerance = 1e-9;
  const TimeOfImpact toi = timeOfImpact(*a, spin, *b, still, options);
  ASSERT_TRUE(toi.Hit);
  EXPECT_TRUE(toi.Converged);
  const double expected = firstContactAngle() / turn;
  EXPECT_LE(toi.S, expected + 1e-12); // never past the first contact
  EXPECT_GE(toi.S, expected - 1e-8);  // the gap 1e-9 closes at about 1.3 per unit of s
  EXPECT_LE(toi.Distance, 1e-9);
  // The normal at the contact points from the blade's face to the post: +y turned by the angle.
  const double phi = toi.S * turn;
  EXPECT_NEAR(toi.Normal[0], -std::sin(phi), 1e-6);
  EXPECT_NEAR(toi.Normal[1], std::cos(phi), 1e-6);
  // Turning the other way it never reaches the post within half a turn... until it comes
  // round: -2 rad reaches the post's mirror side only after pi - 0.2 rad, so it misses.
  spin.Angle = -turn;
  EXPECT_FALSE(timeOfImpact(*a, spin, *b, still, options).Hit);
}

TEST(TimeOfImpact, TranslationFirstContactIsAnalytic)
{
  // A unit cube 3 above a plate moving down by 10 in one step: contact at s = 3 / 10.
  const CollisionMesh wall(squarePlate(), "plate");
  const CollisionMesh cube(TriangleMesh::box({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }), "cube");
  RigidMotion fall = fallingTenFrom(3.5);
  TimeOfImpactOptions options;
  options.Tolerance = 1e-10;
  const TimeOfImpact toi =
    timeOfImpact(cube, fall, wall, RigidMotion::still(Pose::identity(), { 0, 0, 0 }), options);
  ASSERT_TRUE(toi.Hit);
  EXPECT_LE(toi.S, 0.3 + 1e-15);
  EXPECT_GE(toi.S, 0.3 - 1e-10);
  EXPECT_NEAR(toi.Normal[2], -1.0, 1e-9); // from the cube down to the plate
  // Stopping short: no contact.
  fall.Displacement = { 0, 0, -2.999 };
  EXPECT_FALSE(
    timeOfImpact(cube, fall, wall, RigidMotion::still(Pose::identity(), { 0, 0, 0 }), options).Hit);
}

TEST(TimeOfImpact, InterruptedAtTheDeadlineIsSafeUpToS)
{
  // The cube falling 10 onto the plate from 3 (contact at s = 0.3): with a deadline already
  // passed the test stops after its first distance query, contact-free up to the S it reached
  // (no hit, Interrupted); without a deadline the same motion hits at 0.3.
  const CollisionMesh wall(squarePlate(), "plate");
  const CollisionMesh cube(TriangleMesh::box({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }), "cube");
  RigidMotion fall = fallingTenFrom(3.5);
  fall.Axis = { 1, 0, 0 };
  fall.Angle = 0.7; // turning too: several advancement steps
  const RigidMotion still = RigidMotion::still(Pose::identity(), { 0, 0, 0 });
  TimeOfImpactOptions options;
  options.Tolerance = 1e-10;
  const TimeOfImpact full = timeOfImpact(cube, fall, wall, still, options);
  ASSERT_TRUE(full.Hit);
  EXPECT_FALSE(full.Interrupted);
  EXPECT_GT(full.Iterations, 2);
  options.Deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  const TimeOfImpact cut = timeOfImpact(cube, fall, wall, still, options);
  EXPECT_TRUE(cut.Interrupted);
  EXPECT_FALSE(cut.Hit);
  EXPECT_EQ(cut.Iterations, 1);
  EXPECT_LT(cut.S, full.S);
  // Contact-free over [0, S]: a dense scan of the distance stays positive.
  for (int k = 0; k <= 200; ++k)
  {
    const double s = cut.S * k / 200.0;
    EXPECT_GT(meshDistance(cube, fall.at(s), wall, still.at(s), 1e-12).Distance, 0.0) << s;
  }
}

TEST(CollisionSimulation, SpinningBladeDoesNotTunnel)
{
  // The blade spins at 120 rad/s about z (2 rad per 1/60 s step) next to an immovable post.
  RigidBody spinner;
  spinner.Mesh = blade();
  spinner.AngularVelocity = { 0, 0, 120.0 };
  RigidBody obstacle;
  obstacle.Mesh = post();
  obstacle.InverseMass = 0.0;
  Aabb world;
  world.Min = { -5, -5, -5 };
  world.Max = { 5, 5, 5 };
  for (Scheduling schedule : { Scheduling::Queue, Scheduling::Recompute })
  {
    SimulationOptions options;
    options.DetectionSteps = 1;
    options.Adaptive = false;
    options.Schedule = schedule;
    options.Restitution = 0.5;
    CollisionSimulation simulation({ spinner, obstacle }, world, options);
    const FrameStats stats = simulation.frame();
    EXPECT_EQ(stats.Collisions, 1U) << schedulingName(schedule);
    EXPECT_EQ(stats.Swept, 1U);
    const RigidBody& b = simulation.bodies()[0];
    EXPECT_FALSE(collide(*b.Mesh, b.Where, *obstacle.Mesh, obstacle.Where).Collide);
    // It stopped at the first contact angle, not past the post; the impulse at the contact
    // slowed the spin and pushes the blade away from the post.
    const double angle = std::atan2(b.Where.R[3], b.Where.R[0]);
    EXPECT_NEAR(angle, firstContactAngle(), 1e-5);
    EXPECT_LT(b.AngularVelocity[2], 120.0);
    EXPECT_LT(-std::sin(angle) * b.Velocity[0] + std::cos(angle) * b.Velocity[1], 0.0);
    for (int f = 0; f < 20; ++f)
    {
      simulation.frame();
      const RigidBody& c = simulation.bodies()[0];
      ASSERT_FALSE(collide(*c.Mesh, c.Where, *obstacle.Mesh, obstacle.Where).Collide) << f;
    }
  }
}
