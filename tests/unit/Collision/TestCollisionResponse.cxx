// SPDX-License-Identifier: GPL-3.0-or-later
// Collision response: contact normal and depth from the exact narrow phase (analytic boxes),
// separation along the normal, and the impulse with restitution in the simulation.
#include "pxCollisionSimulation.h"
#include "pxNarrowPhase.h"
#include "pxPenetration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace parallax;

TEST(Penetration, OverlappingBoxesAnalytic)
{
  const CollisionMesh unit(TriangleMesh::box({ 0, 0, 0 }, { 1, 1, 1 }), "unit");
  const CollisionMesh small(TriangleMesh::box({ 0, 0, 0 }, { 0.5, 0.5, 0.5 }), "small");
  // The small box enters the unit box's x = 1 face by 0.1: normal +x (from A to B), depth 0.1.
  const Pose into = Pose::translation(0.9, 0.25, 0.25);
  const Penetration p = penetration(unit, Pose::identity(), small, into);
  ASSERT_TRUE(p.Collide);
  EXPECT_NEAR(p.Normal[0], 1.0, 1e-12);
  EXPECT_NEAR(p.Depth, 0.1, 1e-12);
  // The contact point (mean of the contact segments' midpoints) lies in the overlap region.
  EXPECT_GE(p.Point[0], 0.9);
  EXPECT_LE(p.Point[0], 1.0);
  for (int k = 1; k < 3; ++k)
  {
    EXPECT_GE(p.Point[k], 0.25);
    EXPECT_LE(p.Point[k], 0.75);
  }
  // Moving B by a little more than the depth along the normal separates them.
  const Pose out = Pose::translation(0.9 + p.Depth * (1 + 1e-9), 0.25, 0.25);
  EXPECT_FALSE(collide(unit, Pose::identity(), small, out).Collide);
  // From above, deeper in z than in x: the smaller depth wins (z by 0.05).
  const Penetration q =
    penetration(unit, Pose::identity(), small, Pose::translation(0.7, 0.25, 0.95));
  EXPECT_NEAR(q.Normal[2], 1.0, 1e-12);
  EXPECT_NEAR(q.Depth, 0.05, 1e-12);
  // Rotated by 45 degrees about z, a corner edge enters the x = 1 face: depth along x is the
  // half diagonal minus the distance of the centre, 0.25 sqrt 2 - (cx - 1).
  const double pi = 3.14159265358979323846;
  const Pose turned = Pose::axisAngle(0, 0, 1, pi / 4, { 0, 0, 0 });
  Pose placed = turned;
  const auto c = turned.apply(std::array<double, 3>{ 0.25, 0.25, 0.25 });
  placed.T = { 1.3 - c[0], 0.5 - c[1], 0.5 - c[2] }; // its centre at (1.3, 0.5, 0.5)
  const Penetration r = penetration(unit, Pose::identity(), small, placed);
  ASSERT_TRUE(r.Collide);
  EXPECT_NEAR(r.Normal[0], 1.0, 1e-12);
  EXPECT_NEAR(r.Depth, 0.25 * std::sqrt(2.0) - 0.3, 1e-12);
  // Apart: no contact.
  EXPECT_FALSE(penetration(unit, Pose::identity(), small, Pose::translation(2, 0, 0)).Collide);
}

TEST(Penetration, EdgeEdgeBoxesAnalytic)
{
  // Two cubes of half size h: A turned 45 degrees about y (its top is an edge along y at
  // z = h sqrt 2), B turned 45 degrees about x (its bottom is an edge along x), B's centre
  // off the z axis by (0.2, 0.15) so the edges cross at (0, 0.15): edge-edge contact with
  // depth d along z, their common perpendicular. Neither a face normal nor the line of
  // centres gives d (0.25 and 0.13 here); only the cross product of the two edges does.
  const double pi = 3.14159265358979323846;
  const double h = 0.5;
  const double d = 0.05;
  const double cz = 2.0 * h * std::sqrt(2.0) - d;
  const CollisionMesh cube(TriangleMesh::box({ -h, -h, -h }, { h, h, h }), "cube");
  const Pose poseA = Pose::axisAngle(0, 1, 0, pi / 4, { 0, 0, 0 });
  const Pose poseB = Pose::axisAngle(1, 0, 0, pi / 4, { 0.2, 0.15, cz });
  // Independent reference: the separating-axis theorem over the 15 axes of two boxes (3 + 3
  // face normals, 9 edge cross products), overlap r_A(n) + r_B(n) - |(c_B - c_A).n|.
  auto column = [](const Pose& p, int k)
  {
    return std::array<double, 3>{ p.R[static_cast<std::size_t>(k)],
      p.R[static_cast<std::size_t>(3 + k)],
      p.R[static_cast<std::size_t>(6 + k)] };
  };
  std::vector<std::array<double, 3>> axes;
  for (int k = 0; k < 3; ++k)
  {
    axes.push_back(column(poseA, k));
    axes.push_back(column(poseB, k));
    for (int l = 0; l < 3; ++l)
    {
      const auto u = column(poseA, k);
      const auto v = column(poseB, l);
      axes.push_back(
        { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] });
    }
  }
  double reference = 1e300;
  for (auto n : axes)
  {
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l < 1e-12)
    {
      continue;
    }
    n = { n[0] / l, n[1] / l, n[2] / l };
    double r = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      for (const Pose* p : { &poseA, &poseB })
      {
        const auto a = column(*p, k);
        r += h * std::abs(a[0] * n[0] + a[1] * n[1] + a[2] * n[2]);
      }
    }
    const double centre = std::abs(0.2 * n[0] + 0.15 * n[1] + cz * n[2]);
    reference = std::min(reference, r - centre);
  }
  ASSERT_NEAR(reference, d, 1e-12); // the set-up is the edge-edge case it claims to be
  const Penetration p = penetration(cube, poseA, cube, poseB);
  ASSERT_TRUE(p.Collide);
  EXPECT_NEAR(p.Depth, d, 1e-9);
  EXPECT_NEAR(p.Normal[2], 1.0, 1e-9);
  // Moving B by a little more than the depth along the normal separates them; by less not.
  Pose out = poseB;
  Pose in = poseB;
  for (std::size_t k = 0; k < 3; ++k)
  {
    out.T[k] += p.Depth * (1.0 + 1e-6) * p.Normal[k];
    in.T[k] += p.Depth * 0.9 * p.Normal[k];
  }
  EXPECT_FALSE(collide(cube, poseA, cube, out).Collide);
  EXPECT_TRUE(collide(cube, poseA, cube, in).Collide);
}

TEST(CollisionSimulation, HeadOnImpulseWithRestitution)
{
  auto cube = std::make_shared<const CollisionMesh>(
    TriangleMesh::box({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }), "cube");
  Aabb world;
  world.Min = { -50, -50, -50 };
  world.Max = { 50, 50, 50 };
  for (double e : { 1.0, 0.5, 0.0 })
  {
    RigidBody a;
    a.Mesh = cube;
    a.Where = Pose::translation(-0.52, 0, 0);
    a.Velocity = { 1, 0, 0 };
    RigidBody b = a;
    b.Where = Pose::translation(0.52, 0, 0);
    b.Velocity = { -1, 0, 0 };
    SimulationOptions options;
    options.Restitution = e;
    options.Adaptive = false;
    options.DetectionSteps = 1;
    CollisionSimulation simulation({ a, b }, world, options);
    std::size_t collisions = 0;
    for (int f = 0; f < 3; ++f)
    {
      collisions += simulation.frame().Collisions;
    }
    EXPECT_EQ(collisions, 1U) << "e = " << e;
    const auto& x = simulation.bodies();
    // Equal masses, central impact: the velocities become -+e, no spin.
    EXPECT_NEAR(x[0].Velocity[0], -e, 1e-9) << "e = " << e;
    EXPECT_NEAR(x[1].Velocity[0], e, 1e-9) << "e = " << e;
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(x[0].AngularVelocity[k], 0.0, 1e-9);
      EXPECT_NEAR(x[1].AngularVelocity[k], 0.0, 1e-9);
    }
    EXPECT_FALSE(collide(*cube, x[0].Where, *cube, x[1].Where).Collide);
    // Separated along x and symmetric about the origin.
    EXPECT_NEAR(x[0].Where.T[0], -x[1].Where.T[0], 1e-12);
    EXPECT_EQ(x[0].Where.T[1], 0.0);
  }
}

TEST(CollisionSimulation, OffCentreImpulseConservesMomentumAndEnergy)
{
  // A cube hits an equal cube off-centre, elastic: linear momentum and kinetic energy (with
  // the solid-ball inertia 2/5 m r^2 of the bounding radius) are conserved.
  auto cube = std::make_shared<const CollisionMesh>(
    TriangleMesh::box({ -0.5, -0.5, -0.5 }, { 0.5, 0.5, 0.5 }), "cube");
  RigidBody a;
  a.Mesh = cube;
  a.Where = Pose::translation(-0.53, 0.4, 0);
  a.Velocity = { 2, 0, 0 };
  RigidBody b = a;
  b.Where = Pose::translation(0.53, -0.4, 0);
  b.Velocity = { 0, 0, 0 };
  Aabb world;
  world.Min = { -50, -50, -50 };
  world.Max = { 50, 50, 50 };
  SimulationOptions options;
  options.Restitution = 1.0;
  options.Adaptive = false;
  options.DetectionSteps = 1;
  CollisionSimulation simulation({ a, b }, world, options);
  auto energy = [&](const std::vector<RigidBody>& bodies)
  {
    double sum = 0.0;
    for (const auto& x : bodies)
    {
      const double inertia = 0.4 * x.radius() * x.radius();
      for (int k = 0; k < 3; ++k)
      {
        sum += 0.5 * x.Velocity[k] * x.Velocity[k] +
               0.5 * inertia * x.AngularVelocity[k] * x.AngularVelocity[k];
      }
    }
    return sum;
  };
  const double before = energy(simulation.bodies());
  std::size_t collisions = 0;
  for (int f = 0; f < 3; ++f)
  {
    collisions += simulation.frame().Collisions;
  }
  ASSERT_GE(collisions, 1U);
  const auto& x = simulation.bodies();
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(x[0].Velocity[k] + x[1].Velocity[k], k == 0 ? 2.0 : 0.0, 1e-9);
  }
  EXPECT_NEAR(energy(x), before, 1e-9 * before);
  EXPECT_GT(std::fabs(x[0].AngularVelocity[2]), 1e-3); // off-centre: it spins now
}
