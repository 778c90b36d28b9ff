// SPDX-License-Identifier: GPL-3.0-or-later
// Bodies from a scene file: the demo scene data/demo/collision.parallax.json and bad sections.
#include "pxCollisionScene.h"
#include "pxCollisionSimulation.h"
#include "pxNarrowPhase.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

using namespace parallax;

namespace
{
const std::string demo =
  std::string(PARALLAX_TEST_DATA_DIR) + "/../../data/demo/collision.parallax.json";

std::string writeScene(const std::string& name, const std::string& collision)
{
  const std::string path = std::string(PARALLAX_TEST_OUTPUT_DIR) + "/" + name;
  std::ofstream out(path);
  out << R"({ "format": "parallax-scene", "version": 1, "nodes": [
    { "name": "Ball", "object": { "source": "sphere", "params": { "radius": 0.5 } } },
    { "name": "Wall", "object": { "source": "cube", "params": { "center": [3, 0, 0] } } } ],
    "extensions": { "collision": )"
      << collision << " } }\n";
  return path;
}
} // namespace

TEST(CollisionScene, DemoSceneLoadsAndRuns)
{
  const CollisionScene scene = CollisionScene::load(demo);
  ASSERT_EQ(scene.Bodies.size(), 23U);
  ASSERT_EQ(scene.Names.size(), 23U);
  EXPECT_EQ(scene.Names[0], "Floor");
  EXPECT_EQ(scene.Bodies[0].InverseMass, 0.0); // not listed: an obstacle
  EXPECT_EQ(scene.Names[2], "Blade");
  EXPECT_DOUBLE_EQ(scene.Bodies[2].InverseMass, 1.0 / 20.0);
  EXPECT_DOUBLE_EQ(scene.Bodies[2].AngularVelocity[1], 4.0);
  EXPECT_DOUBLE_EQ(scene.Options.Restitution, 0.9);
  EXPECT_DOUBLE_EQ(scene.World.Max[1], 2.5);
  // The blade's surface is in world coordinates: 3.2 long, centred at height 0.6.
  const Aabb blade = scene.Bodies[2].Mesh->mesh().bounds();
  EXPECT_NEAR(blade.Max[0] - blade.Min[0], 3.2, 1e-6);
  EXPECT_NEAR(0.5 * (blade.Max[1] + blade.Min[1]), 0.6, 1e-6);
  // Nothing overlaps at the start, and the run keeps it so while bodies collide.
  SimulationOptions options = scene.Options;
  options.Verify = true;
  CollisionSimulation simulation(scene.Bodies, scene.World, options);
  std::size_t collisions = 0;
  for (int f = 0; f < 90; ++f)
  {
    const FrameStats stats = simulation.frame();
    collisions += stats.Collisions;
    ASSERT_EQ(stats.Missed, 0U) << "frame " << f;
  }
  EXPECT_GT(collisions, 0U);
  const auto& bodies = simulation.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i)
  {
    for (std::size_t j = i + 1; j < bodies.size(); ++j)
    {
      EXPECT_FALSE(
        collide(*bodies[i].Mesh, bodies[i].Where, *bodies[j].Mesh, bodies[j].Where).Collide)
        << scene.Names[i] << " and " << scene.Names[j];
    }
  }
}

TEST(CollisionScene, BadSectionsNameTheKey)
{
  auto message = [](const std::string& path)
  {
    try
    {
      CollisionScene::load(path);
    }
    catch (const std::exception& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(writeScene("c1.parallax.json", R"({ "bodies": { "Bal": {} } })"))
              .find("no visible node with an object is named 'Bal'"),
    std::string::npos);
  EXPECT_NE(
    message(writeScene("c2.parallax.json", R"({ "bodies": { "Ball": { "velocity": [1, 2] } } })"))
      .find("extensions/collision/bodies/Ball/velocity: expected three numbers"),
    std::string::npos);
  EXPECT_NE(
    message(writeScene("c3.parallax.json", R"({ "restitution": 2, "bodies": { "Ball": {} } })"))
      .find("restitution: expected a number in [0, 1]"),
    std::string::npos);
  EXPECT_NE(message(writeScene("c4.parallax.json", R"({ "bodies": {} })")).find("no movable body"),
    std::string::npos);
  // A good one: the ball moves towards the wall (an obstacle), world from the bounds.
  const std::string good =
    writeScene("c5.parallax.json", R"({ "bodies": { "Ball": { "velocity": [1, 0, 0] } } })");
  EXPECT_EQ(message(good), "no error");
  const CollisionScene scene = CollisionScene::load(good);
  ASSERT_EQ(scene.Bodies.size(), 2U);
  EXPECT_EQ(scene.Bodies[0].Velocity[0], 1.0);
  EXPECT_EQ(scene.Bodies[1].InverseMass, 0.0);
  EXPECT_LT(scene.World.Min[0], -0.5);
}
