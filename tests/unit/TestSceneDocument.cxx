// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxError.h"
#include "pxSceneDocument.h"
#include "pxSceneFile.h"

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

TEST(SceneDocument, EveryEditUndoesAndRedoes)
{
  SceneDocument doc;
  std::vector<SceneChange::Kind> heard;
  doc.addListener([&](const SceneChange& c) { heard.push_back(c.What); });
  doc.reset(SceneFile::load(PARALLAX_DEMO_SCENE));
  const Scene before = doc.scene();
  EXPECT_FALSE(doc.isModified());

  const NodeId group = doc.addNode(named("group"));
  const NodeId first = before.roots().front();
  doc.reparent(first, group);
  TransformSpec t;
  t.Translate = { 1, 2, 3 };
  doc.setTransform(first, t);
  Material m;
  m.Opacity = 0.25;
  doc.setMaterial(first, m);
  doc.setVisible(first, false);
  doc.rename(first, "renamed");
  const NodeId second = before.roots()[1];
  doc.removeNode(second);
  EXPECT_TRUE(doc.isModified());
  EXPECT_EQ(doc.scene().at(first).Name, "renamed");
  EXPECT_EQ(doc.scene().find(second), nullptr);
  EXPECT_EQ(doc.undoText(), "Delete " + before.at(second).Name);

  const std::size_t edits = doc.undoCount();
  EXPECT_EQ(edits, 7u);
  while (doc.canUndo())
  {
    doc.undo();
  }
  EXPECT_FALSE(doc.isModified());
  // Back to the loaded scene, node for node, with the subtree of 'second' restored.
  EXPECT_EQ(doc.scene().depthFirst(), before.depthFirst());
  for (NodeId id : before.depthFirst())
  {
    EXPECT_EQ(doc.scene().at(id).Name, before.at(id).Name);
    EXPECT_EQ(doc.scene().at(id).Xform, before.at(id).Xform);
    EXPECT_EQ(doc.scene().at(id).Look, before.at(id).Look);
    EXPECT_EQ(doc.scene().at(id).Parent, before.at(id).Parent);
  }
  while (doc.canRedo())
  {
    doc.redo();
  }
  EXPECT_EQ(doc.scene().at(first).Parent, group);
  EXPECT_EQ(doc.scene().at(first).Look.Opacity, 0.25);
  EXPECT_FALSE(doc.scene().at(first).Visible);
  EXPECT_EQ(doc.scene().find(second), nullptr);
  EXPECT_FALSE(heard.empty());
  EXPECT_EQ(heard.front(), SceneChange::Kind::Reset);
}

TEST(SceneDocument, SliderDragsMergeIntoOneStep)
{
  SceneDocument doc;
  const NodeId a = doc.addNode(named("a"));
  Material m;
  for (int i = 1; i <= 10; ++i)
  {
    m.Opacity = i / 10.0;
    doc.setMaterial(a, m);
  }
  EXPECT_EQ(doc.undoCount(), 2u); // add + one merged material change
  doc.undo();
  EXPECT_EQ(doc.scene().at(a).Look.Opacity, Material().Opacity);
}

TEST(SceneDocument, ListenersSeeTheStateAfterRedoAndBreakMergeSplitsSteps)
{
  SceneDocument doc;
  const NodeId a = doc.addNode(named("a"));
  doc.undo();
  bool canRedoSeen = true;
  doc.addListener([&](const SceneChange&) { canRedoSeen = doc.canRedo(); });
  doc.redo();
  EXPECT_FALSE(canRedoSeen) << "listeners must see the state after the redo";
  Material m;
  m.Color = { 1, 0, 0 };
  doc.setMaterial(a, m);
  doc.breakMerge();
  m.Opacity = 0.5;
  doc.setMaterial(a, m);
  EXPECT_EQ(doc.undoCount(), 3u) << "colour and opacity are two steps";
}

TEST(SceneDocument, NoMergeAcrossTheSavedState)
{
  SceneDocument doc;
  const NodeId a = doc.addNode(named("a"));
  TransformSpec t;
  t.Translate = { 1, 0, 0 };
  doc.setTransform(a, t);
  doc.markClean();
  t.Translate = { 2, 0, 0 };
  doc.setTransform(a, t);
  EXPECT_TRUE(doc.isModified());
  doc.undo();
  EXPECT_FALSE(doc.isModified());
  EXPECT_EQ(doc.scene().at(a).Xform.Translate[0], 1.0);
}

TEST(SceneDocument, NewEditAfterUndoDropsRedoAndCleanState)
{
  SceneDocument doc;
  const NodeId a = doc.addNode(named("a"));
  doc.markClean();
  doc.undo();
  doc.addNode(named("b"));
  EXPECT_FALSE(doc.canRedo());
  EXPECT_TRUE(doc.isModified());
  EXPECT_EQ(doc.scene().find(a), nullptr);
}

TEST(SceneDocument, ReparentUnderOwnChildIsRefused)
{
  SceneDocument doc;
  const NodeId a = doc.addNode(named("a"));
  const NodeId b = doc.addNode(named("b"), a);
  EXPECT_THROW(doc.reparent(a, b), Error);
  EXPECT_EQ(doc.undoCount(), 2u);
}

TEST(SceneDocument, CameraIsUndoable)
{
  SceneDocument doc;
  CameraSpec c;
  c.Position = { 9, 9, 9 };
  doc.setCamera(c);
  ASSERT_TRUE(doc.scene().Camera.has_value());
  doc.undo();
  EXPECT_FALSE(doc.scene().Camera.has_value());
}
