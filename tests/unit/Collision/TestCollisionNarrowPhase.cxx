// SPDX-License-Identifier: GPL-3.0-or-later
// The exact narrow phase against CGAL's published answers, analytic touching cases, and a
// brute-force triangle-triangle check with CGAL's predicates written here independently.
#include "pxCollisionMesh.h"
#include "pxCollisionTestUtilities.h"
#include "pxError.h"
#include "pxMeshFile.h"
#include "pxNarrowPhase.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <set>

using namespace parallax;

namespace
{
std::unique_ptr<CollisionMesh> load(const std::string& name)
{
  return std::make_unique<CollisionMesh>(readTriangleMesh(test::collisionData(name)), name);
}

std::unique_ptr<CollisionMesh> unitBox(double x = 0, double y = 0, double z = 0)
{
  return std::make_unique<CollisionMesh>(
    TriangleMesh::box({ x, y, z }, { x + 1, y + 1, z + 1 }), "box");
}

/** Brute force: every triangle pair, CGAL Epick do_intersect on Pose::apply()'d points. */
std::vector<std::pair<int, int>> bruteForce(const TriangleMesh& a,
  const Pose& pa,
  const TriangleMesh& b,
  const Pose& pb)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto triangles = [](const TriangleMesh& m, const Pose& pose)
  {
    std::vector<K::Triangle_3> out;
    for (const auto& t : m.Triangles)
    {
      K::Point_3 p[3];
      for (int k = 0; k < 3; ++k)
      {
        const auto w =
          pose.apply(m.Points[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])]);
        p[k] = K::Point_3(w[0], w[1], w[2]);
      }
      out.emplace_back(p[0], p[1], p[2]);
    }
    return out;
  };
  const auto ta = triangles(a, pa);
  const auto tb = triangles(b, pb);
  std::vector<CGAL::Bbox_3> boxB;
  for (const auto& t : tb)
  {
    boxB.push_back(t.bbox());
  }
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < ta.size(); ++i)
  {
    const CGAL::Bbox_3 box = ta[i].bbox();
    for (std::size_t j = 0; j < tb.size(); ++j)
    {
      if (CGAL::do_overlap(box, boxB[j]) && CGAL::do_intersect(ta[i], tb[j]))
      {
        pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
  return pairs;
}
} // namespace

TEST(CollisionNarrowPhase, CgalTetrahedraGiveFourIntersectingPairs)
{
  const char* names[] = { "tetra1.off", "reference_tetrahedron.off", "tetra2.off", "tetra4.off" };
  std::vector<std::unique_ptr<CollisionMesh>> meshes;
  for (const char* name : names)
  {
    meshes.push_back(load(name));
    EXPECT_TRUE(meshes.back()->closed()) << name;
    EXPECT_TRUE(meshes.back()->degenerateTriangles().empty()) << name;
  }
  std::set<std::pair<int, int>> found;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      const MeshContact c = collide(*meshes[i], Pose::identity(), *meshes[j], Pose::identity());
      if (c.Collide)
      {
        found.emplace(i, j);
      }
      // Surface-only answers are the same here (CGAL: "surface and volume tests alike").
      NarrowPhaseOptions surface;
      surface.CheckContainment = false;
      EXPECT_EQ(c.Collide,
        collide(*meshes[i], Pose::identity(), *meshes[j], Pose::identity(), surface).Collide);
    }
  }
  const std::set<std::pair<int, int>> expected{ { 0, 1 }, { 0, 2 }, { 1, 2 }, { 1, 3 } };
  EXPECT_EQ(found, expected);
}

TEST(CollisionNarrowPhase, OverlappingCoplanarTrianglesIntersect)
{
  const TriangleMesh soup = readTriangleMesh(test::collisionData("overlapping_triangles.off"));
  ASSERT_EQ(soup.Triangles.size(), 2U);
  TriangleMesh first;
  TriangleMesh second;
  first.Points = soup.Points;
  second.Points = soup.Points;
  first.Triangles = { soup.Triangles[0] };
  second.Triangles = { soup.Triangles[1] };
  const CollisionMesh a(first, "t0");
  const CollisionMesh b(second, "t1");
  NarrowPhaseOptions options;
  options.ComputeContacts = true;
  const MeshContact c = collide(a, Pose::identity(), b, Pose::identity(), options);
  EXPECT_TRUE(c.Collide);
  EXPECT_EQ(c.Kind, ContactKind::Surface);
  EXPECT_FALSE(c.Segments.empty());
}

TEST(CollisionNarrowPhase, TouchingFaceEdgeVertexCollideAndOneUlpGapDoesNot)
{
  const auto a = unitBox();
  const double up = std::nextafter(1.0, 2.0);
  struct Case
  {
    const char* What;
    std::array<double, 3> Offset;
    bool Collide;
  };
  const Case cases[] = { { "face", { 1, 0, 0 }, true },
    { "face gap", { up, 0, 0 }, false },
    { "face, shifted", { 1, 0.5, 0.25 }, true },
    { "edge", { 1, 1, 0 }, true },
    { "edge gap", { 1, up, 0 }, false },
    { "vertex", { 1, 1, 1 }, true },
    { "vertex gap", { 1, 1, up }, false },
    { "below", { 0, 0, -1 }, true },
    { "below gap", { 0, 0, -up }, false } };
  for (const Case& c : cases)
  {
    const auto b = unitBox(c.Offset[0], c.Offset[1], c.Offset[2]);
    const MeshContact hit = collide(*a, Pose::identity(), *b, Pose::identity());
    EXPECT_EQ(hit.Collide, c.Collide) << c.What;
    EXPECT_EQ(hit.TrianglePairs.empty(), !c.Collide) << c.What;
    // The same by moving A with a pose instead of moving B's points.
    const auto origin = unitBox();
    const MeshContact moved = collide(*unitBox(),
      Pose::identity(),
      *origin,
      Pose::translation(c.Offset[0], c.Offset[1], c.Offset[2]));
    EXPECT_EQ(moved.Collide, c.Collide) << c.What << " (pose)";
  }
}

TEST(CollisionNarrowPhase, ContactSegmentOfCrossingTriangles)
{
  TriangleMesh flat;
  flat.Points = { { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 } };
  flat.Triangles = { { 0, 1, 2 } };
  TriangleMesh upright;
  upright.Points = { { 1, 1, -1 }, { 3, 1, -1 }, { 2, 1, 1 } };
  upright.Triangles = { { 0, 1, 2 } };
  NarrowPhaseOptions options;
  options.ComputeContacts = true;
  const MeshContact c = collide(
    CollisionMesh(flat), Pose::identity(), CollisionMesh(upright), Pose::identity(), options);
  ASSERT_TRUE(c.Collide);
  ASSERT_EQ(c.Segments.size(), 1U);
  auto p = c.Segments[0].P;
  auto q = c.Segments[0].Q;
  if (p[0] > q[0])
  {
    std::swap(p, q);
  }
  EXPECT_NEAR(p[0], 1.5, 1e-12);
  EXPECT_NEAR(p[1], 1.0, 1e-12);
  EXPECT_NEAR(p[2], 0.0, 1e-12);
  EXPECT_NEAR(q[0], 2.5, 1e-12);
  EXPECT_NEAR(q[1], 1.0, 1e-12);
  EXPECT_NEAR(q[2], 0.0, 1e-12);
}

TEST(CollisionNarrowPhase, ContainmentIsItsOwnKind)
{
  const CollisionMesh big(TriangleMesh::box({ -5, -5, -5 }, { 5, 5, 5 }), "big");
  const CollisionMesh ball(TriangleMesh::icosphere({ 0, 0, 0 }, 1.0, 1), "ball");
  ASSERT_TRUE(big.closed());
  ASSERT_TRUE(ball.closed());
  const Pose tilt = Pose::axisAngle(0, 0.6, 0.8, 0.7, { 1, 2, -1 });
  MeshContact c = collide(ball, tilt, big, Pose::identity());
  EXPECT_TRUE(c.Collide);
  EXPECT_EQ(c.Kind, ContactKind::FirstInsideSecond);
  EXPECT_TRUE(c.TrianglePairs.empty());
  c = collide(big, Pose::identity(), ball, tilt);
  EXPECT_EQ(c.Kind, ContactKind::SecondInsideFirst);
  c = collide(big, tilt, ball, Pose::identity());
  EXPECT_EQ(c.Kind, ContactKind::SecondInsideFirst);
  // Outside, apart: nothing.
  c = collide(ball, Pose::translation(8, 0, 0), big, Pose::identity());
  EXPECT_FALSE(c.Collide);
  // Containment switched off: the surfaces do not meet.
  NarrowPhaseOptions surface;
  surface.CheckContainment = false;
  EXPECT_FALSE(collide(ball, tilt, big, Pose::identity(), surface).Collide);
  // An open box (one triangle removed) contains nothing.
  TriangleMesh open = TriangleMesh::box({ -5, -5, -5 }, { 5, 5, 5 });
  open.Triangles.pop_back();
  const CollisionMesh openBox(open, "open");
  EXPECT_FALSE(openBox.closed());
  EXPECT_FALSE(collide(ball, tilt, openBox, Pose::identity()).Collide);
}

TEST(CollisionNarrowPhase, DegenerateTrianglesAreReportedAndKeptFromCgal)
{
  TriangleMesh mesh = TriangleMesh::box({ 0, 0, 0 }, { 1, 1, 1 });
  mesh.Points.push_back({ 0, 0, 0 });
  mesh.Points.push_back({ 0.5, 0.5, 0.5 });
  mesh.Points.push_back({ 1, 1, 1 });
  const int n = static_cast<int>(mesh.Points.size());
  mesh.Triangles.push_back({ n - 3, n - 2, n - 1 }); // collinear
  mesh.Triangles.push_back({ 0, 0, 1 });             // repeated corner
  const CollisionMesh m(mesh, "with-degenerate");
  EXPECT_EQ(m.degenerateTriangles(), (std::vector<int>{ 12, 13 }));
  EXPECT_FALSE(m.closed());
  EXPECT_TRUE(collide(m, Pose::identity(), *unitBox(0.5, 0.5, 0.5), Pose::identity()).Collide);

  TriangleMesh line;
  line.Points = { { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 } };
  line.Triangles = { { 0, 1, 2 } };
  EXPECT_THROW(CollisionMesh(line, "line"), Error);
}

TEST(CollisionNarrowPhase, BadMeshesGiveClearErrors)
{
  TriangleMesh nan;
  nan.Points = { { 0, 0, 0 }, { 1, std::numeric_limits<double>::quiet_NaN(), 0 }, { 0, 1, 0 } };
  nan.Triangles = { { 0, 1, 2 } };
  try
  {
    CollisionMesh m(nan, "nan.off");
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_STREQ(e.what(), "nan.off: point 1 has a NaN or infinite coordinate");
  }
  TriangleMesh empty;
  EXPECT_THROW(CollisionMesh(empty, "empty"), Error);
  TriangleMesh index;
  index.Points = { { 0, 0, 0 } };
  index.Triangles = { { 0, 1, 2 } };
  EXPECT_THROW(CollisionMesh(index, "index"), Error);
}

TEST(CollisionNarrowPhase, EnvRobRandomPosesEqualBruteForce)
{
  const auto env = load("env.obj");
  const auto rob = load("rob.obj");
  ASSERT_EQ(env->mesh().Triangles.size(), 2180U);
  ASSERT_EQ(rob->mesh().Triangles.size(), 216U);
  ASSERT_TRUE(env->degenerateTriangles().empty());
  ASSERT_TRUE(rob->degenerateTriangles().empty());
  EXPECT_FALSE(env->closed()); // PROVENANCE: not closed
  EXPECT_FALSE(rob->closed());
  const auto poses = test::fclRandomPoses({ -3000, -3000, 0, 3000, 3000, 3000 }, 250, 7);
  int colliding = 0;
  for (std::size_t i = 0; i < poses.size(); ++i)
  {
    const MeshContact c = collide(*env, poses[i], *rob, Pose::identity());
    const auto expected = bruteForce(env->mesh(), poses[i], rob->mesh(), Pose::identity());
    ASSERT_EQ(c.TrianglePairs, expected) << "pose " << i;
    EXPECT_EQ(c.Collide, !expected.empty());
    colliding += c.Collide ? 1 : 0;
    // Stopping at the first pair gives the same answer.
    NarrowPhaseOptions first;
    first.StopAtFirst = true;
    EXPECT_EQ(collide(*env, poses[i], *rob, Pose::identity(), first).Collide, c.Collide);
    // Moving rob by the inverse pose instead is not bit-identical, but swapping roles is.
    const MeshContact swapped = collide(*rob, Pose::identity(), *env, poses[i]);
    EXPECT_EQ(swapped.TrianglePairs.size(), c.TrianglePairs.size()) << "pose " << i;
  }
  // PROVENANCE: about 39 % of FCL's random poses collide.
  EXPECT_GT(colliding, 60);
  EXPECT_LT(colliding, 140);
}

TEST(CollisionNarrowPhase, InterruptibleNeverSaysNoWhereExactSaysYes)
{
  const auto env = load("env.obj");
  const auto rob = load("rob.obj");
  const auto poses = test::fclRandomPoses({ -3000, -3000, 0, 3000, 3000, 3000 }, 120, 11);
  int maybes = 0;
  for (const Pose& pose : poses)
  {
    const bool exact = collide(*env, pose, *rob, Pose::identity()).Collide;
    // Unlimited: the exact answer.
    const InterruptibleResult full = collideInterruptible(*env, pose, *rob, Pose::identity(), {});
    EXPECT_EQ(full.Result == Answer::Yes, exact);
    EXPECT_NE(full.Result, Answer::Maybe);
    for (int level = 0; level <= 14; level += 2)
    {
      RefinementBudget budget;
      budget.MaxLevel = level;
      const InterruptibleResult r =
        collideInterruptible(*env, pose, *rob, Pose::identity(), budget);
      if (exact)
      {
        EXPECT_NE(r.Result, Answer::No) << "level " << level;
      }
      if (r.Result == Answer::Yes)
      {
        EXPECT_TRUE(exact);
      }
      maybes += r.Result == Answer::Maybe ? 1 : 0;
    }
    for (std::size_t tests : { 1, 10, 100, 1000 })
    {
      RefinementBudget budget;
      budget.MaxTests = tests;
      const InterruptibleResult r =
        collideInterruptible(*env, pose, *rob, Pose::identity(), budget);
      if (exact)
      {
        EXPECT_NE(r.Result, Answer::No) << tests << " tests";
      }
    }
    // A deadline in the past: never a wrong "no".
    RefinementBudget past;
    past.Deadline = std::chrono::steady_clock::now();
    if (exact)
    {
      EXPECT_NE(collideInterruptible(*env, pose, *rob, Pose::identity(), past).Result, Answer::No);
    }
  }
  EXPECT_GT(maybes, 0);
}

TEST(CollisionNarrowPhase, InterruptibleFindsContainment)
{
  const CollisionMesh big(TriangleMesh::box({ -5, -5, -5 }, { 5, 5, 5 }), "big");
  const CollisionMesh ball(TriangleMesh::icosphere({ 0, 0, 0 }, 1.0, 2), "ball");
  EXPECT_EQ(
    collideInterruptible(ball, Pose::identity(), big, Pose::identity(), {}).Result, Answer::Yes);
}

TEST(CollisionNarrowPhase, SweptTestStopsTunnellingThroughAThinPlate)
{
  // A plate of zero thickness and a small cube that crosses it within one step.
  TriangleMesh plate;
  plate.Points = { { -2, -2, 0 }, { 2, -2, 0 }, { 2, 2, 0 }, { -2, 2, 0 } };
  plate.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  const CollisionMesh wall(plate, "plate");
  const CollisionMesh cube(TriangleMesh::box({ -0.1, -0.1, -0.1 }, { 0.1, 0.1, 0.1 }), "cube");
  const Pose start = Pose::translation(0.3, -0.2, 1.0);
  const Pose end = Pose::translation(0.3, -0.2, -1.0);
  const std::array<double, 3> d{ 0, 0, -2.0 };
  // Discrete checks at both ends miss it...
  EXPECT_FALSE(collide(cube, start, wall, Pose::identity()).Collide);
  EXPECT_FALSE(collide(cube, end, wall, Pose::identity()).Collide);
  // ...the swept test does not.
  const MeshContact swept = collideSwept(cube, start, d, wall, Pose::identity());
  EXPECT_TRUE(swept.Collide);
  EXPECT_FALSE(swept.TrianglePairs.empty());
  // Tilted and fast: 1000 units in one step through the plate.
  const Pose tilted = Pose::axisAngle(0.0, 0.6, 0.8, 0.9, { -1.0, 0.5, 500.0 });
  EXPECT_TRUE(collideSwept(cube, tilted, { 0.5, 0.1, -1000.0 }, wall, Pose::identity()).Collide);
  // Passing beside the plate, or stopping just above it, is no collision.
  EXPECT_FALSE(collideSwept(cube, Pose::translation(3, 0, 1), d, wall, Pose::identity()).Collide);
  EXPECT_FALSE(collideSwept(cube, start, { 0, 0, -0.8999999 }, wall, Pose::identity()).Collide);
  // Reaching it exactly touches it.
  EXPECT_TRUE(collideSwept(cube, start, { 0, 0, -0.9 }, wall, Pose::identity()).Collide);
  // A swept test of zero displacement is the static test.
  EXPECT_EQ(
    collideSwept(cube, Pose::translation(0, 0, 0.05), { 0, 0, 0 }, wall, Pose::identity()).Collide,
    true);
}
