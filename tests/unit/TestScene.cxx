// SPDX-License-Identifier: GPL-3.0-or-later
// The scene graph (seed I.4.1: hierarchical arrangement of geometries).
#include "pxError.h"
#include "pxScene.h"

#include <gtest/gtest.h>

using namespace parallax;

namespace
{
Node named(const std::string& name)
{
  Node n;
  n.Name = name;
  return n;
}
} // namespace

TEST(Scene, HierarchyAndOrder)
{
  Scene s;
  const NodeId a = s.add(named("a"));
  const NodeId b = s.add(named("b"), a);
  const NodeId c = s.add(named("c"), a, 0); // inserted before b
  const NodeId d = s.add(named("d"));
  EXPECT_EQ(s.roots(), (std::vector<NodeId>{ a, d }));
  EXPECT_EQ(s.children(a), (std::vector<NodeId>{ c, b }));
  EXPECT_EQ(s.depthFirst(), (std::vector<NodeId>{ a, c, b, d }));
  EXPECT_EQ(s.indexOf(b), 1);
  EXPECT_TRUE(s.isAncestorOrSelf(a, b));
  EXPECT_FALSE(s.isAncestorOrSelf(b, a));
}

TEST(Scene, WorldTransformComposesParentFirst)
{
  Scene s;
  Node arm = named("arm");
  arm.Xform.Rotate = { 0, 0, 90 }; // +90 degrees about Z
  const NodeId a = s.add(arm);
  Node hand = named("hand");
  hand.Xform.Translate = { 1, 0, 0 };
  const NodeId h = s.add(hand, a);
  // The hand's origin: translated along the arm's rotated x axis, i.e. world +Y.
  const Vec3 p = s.worldTransform(h).applyPoint({ 0, 0, 0 });
  EXPECT_NEAR(p[0], 0.0, 1e-12);
  EXPECT_NEAR(p[1], 1.0, 1e-12);
  EXPECT_NEAR(p[2], 0.0, 1e-12);
}

TEST(Scene, VisibilityIsInherited)
{
  Scene s;
  const NodeId a = s.add(named("a"));
  const NodeId b = s.add(named("b"), a);
  EXPECT_TRUE(s.visibleInWorld(b));
  s.at(a).Visible = false;
  EXPECT_FALSE(s.visibleInWorld(b));
}

TEST(Scene, RemoveReturnsSubtreeAndReparentRejectsCycles)
{
  Scene s;
  const NodeId a = s.add(named("a"));
  const NodeId b = s.add(named("b"), a);
  const NodeId c = s.add(named("c"), b);
  EXPECT_THROW(s.reparent(a, c), Error);
  s.reparent(c, NoNode, 0);
  EXPECT_EQ(s.roots().front(), c);
  const auto removed = s.remove(a);
  ASSERT_EQ(removed.size(), 2u);
  EXPECT_EQ(removed[0].Id, a);
  EXPECT_EQ(removed[1].Id, b);
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(s.find(b), nullptr);
  // Ids are never reused.
  EXPECT_GT(s.add(named("e")), c);
}

TEST(Scene, FromDataFileResolvesAgainstItsFolder)
{
  const Scene s = Scene::fromDataFile("/data/meshes/cow.obj");
  ASSERT_EQ(s.size(), 1u);
  const Node& n = s.at(s.roots().front());
  EXPECT_EQ(n.Object.Type, ObjectSpec::Kind::File);
  EXPECT_EQ(s.resolvePath(n.Object.File), "/data/meshes/cow.obj");
}
