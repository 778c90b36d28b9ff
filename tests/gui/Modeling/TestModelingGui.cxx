// SPDX-License-Identifier: GPL-3.0-or-later
// The modeling part of the desktop app: CSG of two scene objects, teapot and implicit sources.
#include "../pxGuiTestUtilities.h"
#include "extensions/Modeling/pxModelingActions.h"
#include "pxMainWindow.h"
#include "pxMeshMeasures.h"
#include "pxReaderRegistry.h"
#include "pxSceneDocument.h"
#include "pxSceneFile.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <gtest/gtest.h>

#include <vtkDataObject.h>
#include <vtkPolyData.h>

#include <cmath>

namespace
{
using parallax::NodeId;
using parallax::NoNode;
using parallax::gui::ModelingActions;

double fileVolume(const std::string& path)
{
  vtkSmartPointer<vtkDataObject> data = parallax::ReaderRegistry::instance().read(path);
  return parallax::measureMesh(vtkPolyData::SafeDownCast(data)).Volume;
}

TEST(ModelingGui, BooleanOfTwoObjects)
{
  QStandardPaths::setTestModeEnabled(true);
  auto window = parallax::gui::test::makeWindow();
  ASSERT_NE(window->findChild<QAction*>("actionModelingBoolean"), nullptr);
  const QString dir = parallax::gui::test::outputDir();
  const QString a = dir + "/modeling-a.vtp", b = dir + "/modeling-b.vtp";
  parallax::gui::test::writeSphere(a, { 0, 0, 0 }, 1.0);
  parallax::gui::test::writeSphere(b, { 0.8, 0.1, 0.05 }, 1.0);
  window->openFiles({ a, b });
  ASSERT_TRUE(window->waitUntilIdle());
  const auto& scene = window->document().scene();
  const NodeId na = parallax::gui::test::findNode(scene, "modeling-a.vtp");
  const NodeId nb = parallax::gui::test::findNode(scene, "modeling-b.vtp");
  ASSERT_NE(na, NoNode);
  ASSERT_NE(nb, NoNode);

  ModelingActions actions(*window);
  QString error;
  const NodeId u = actions.booleanOfNodes(na, nb, "union", &error);
  ASSERT_NE(u, NoNode) << error.toStdString();
  const NodeId i = actions.booleanOfNodes(na, nb, "intersection", &error);
  ASSERT_NE(i, NoNode) << error.toStdString();
  const auto& now = window->document().scene();
  EXPECT_FALSE(now.at(na).Visible); // the inputs are hidden
  // The results are "csg" objects (the tree is saved with the scene), not files.
  EXPECT_EQ(now.at(u).Object.Source, "csg");
  EXPECT_NE(now.at(u).Object.Description.find("modeling-a.vtp"), std::string::npos);
  auto volumeOf = [&](parallax::NodeId id)
  { return parallax::measureMesh(window->cache().object(now.at(id).Object, now)).Volume; };
  // Inclusion-exclusion: V(A u B) + V(A n B) = V(A) + V(B).
  EXPECT_NEAR(
    volumeOf(u) + volumeOf(i), fileVolume(a.toStdString()) + fileVolume(b.toStdString()), 1e-6);
  EXPECT_GT(volumeOf(i), 0.5);
  // Saved and loaded again, the tree gives the same solid.
  const parallax::Scene again = parallax::SceneFile::parse(
    parallax::SceneFile::serialize(now, now.BaseDir), "again.parallax.json", now.BaseDir);
  EXPECT_EQ(again.at(again.roots().back()).Object, now.at(i).Object);
  // Undo removes the result node again.
  window->document().undo(); // visibility of b
  window->document().undo(); // visibility of a
  window->document().undo(); // the intersection node
  EXPECT_EQ(window->document().scene().find(i), nullptr);
}

TEST(ModelingGui, AddSourcesAndErrors)
{
  QStandardPaths::setTestModeEnabled(true);
  auto window = parallax::gui::test::makeWindow();
  ASSERT_NE(window->findChild<QAction*>("actionAddTeapot"), nullptr);
  ASSERT_NE(window->findChild<QAction*>("actionAddImplicitShape"), nullptr);
  ModelingActions actions(*window);
  QString error;
  const NodeId teapot = actions.addTeapot(4, &error);
  ASSERT_NE(teapot, NoNode) << error.toStdString();
  const auto& scene = window->document().scene();
  // A procedural source saved as its parameters.
  EXPECT_EQ(scene.at(teapot).Object.Source, "teapot");
  EXPECT_EQ(scene.at(teapot).Object.Params.at("resolution"), std::vector<double>{ 4 });
  EXPECT_EQ(
    window->cache().object(scene.at(teapot).Object, scene)->GetNumberOfPolys(), 32 * 4 * 4 * 2);

  const NodeId ball = actions.addImplicit(R"({"primitive": "sphere", "radius": 1})", 48, &error);
  ASSERT_NE(ball, NoNode) << error.toStdString();
  const auto& scene2 = window->document().scene();
  EXPECT_EQ(scene2.at(ball).Object.Source, "csg"); // a one-leaf tree with the shape
  const double v =
    parallax::measureMesh(window->cache().object(scene2.at(ball).Object, scene2)).Volume;
  EXPECT_NEAR(v, 4.0 / 3.0 * 3.14159265358979, 0.02 * 4.0);

  EXPECT_EQ(actions.addImplicit(R"({"primitive": "blob"})", 32, &error), NoNode);
  EXPECT_TRUE(error.contains("unknown primitive")) << error.toStdString();
  EXPECT_EQ(actions.booleanOfNodes(teapot, teapot, "union", &error), NoNode);
  EXPECT_TRUE(error.contains("two different objects")) << error.toStdString();
  // The teapot is an open surface: a clear error naming it.
  EXPECT_EQ(actions.booleanOfNodes(teapot, ball, "union", &error), NoNode);
  EXPECT_TRUE(error.contains("Utah teapot")) << error.toStdString();
}
} // namespace
