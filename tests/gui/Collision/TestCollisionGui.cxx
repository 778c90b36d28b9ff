// SPDX-License-Identifier: GPL-3.0-or-later
// The Collision dock: two overlapping spheres of the scene are found and highlighted, moving
// one away clears it, and Tools > Detect collisions switches detection on and off.
#include "../pxGuiTestUtilities.h"
#include "extensions/Collision/pxCollisionPanel.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxSceneDocument.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkRenderer.h>

namespace
{
using parallax::gui::CollisionPanel;

TEST(CollisionGui, OverlappingSpheresAreHighlighted)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<CollisionPanel*>("CollisionPanel");
  ASSERT_NE(panel, nullptr) << "no Collision dock";
  QAction* action = window->action("actionCollisionDetect");
  ASSERT_NE(action, nullptr);
  const parallax::NodeId a = window->addSource("sphere");
  const parallax::NodeId b = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  parallax::TransformSpec apart;
  apart.Translate = { 3.0, 0.0, 0.0 };
  window->document().setTransform(b, apart);
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_EQ(panel->detect(), 0);
  EXPECT_TRUE(panel->highlights().empty());

  parallax::TransformSpec overlapping;
  overlapping.Translate = { 0.6, 0.0, 0.0 }; // radius 0.5 each: they overlap by 0.4
  window->document().setTransform(b, overlapping);
  ASSERT_TRUE(window->waitUntilIdle());
  const int actors = window->view().renderer()->GetActors()->GetNumberOfItems();
  action->trigger(); // on: detects at once
  EXPECT_TRUE(panel->enabledBox()->isChecked());
  EXPECT_TRUE(panel->isVisible());
  ASSERT_EQ(panel->highlights().size(), 2U) << panel->statisticsLabel()->text().toStdString();
  EXPECT_EQ(window->view().renderer()->GetActors()->GetNumberOfItems(), actors + 2);
  EXPECT_TRUE(panel->statisticsLabel()->text().contains("1 colliding"))
    << panel->statisticsLabel()->text().toStdString();
  // The same with every broad phase.
  for (const char* method : { "all", "octree", "bsp", "sap", "grid" })
  {
    panel->broadPhaseBox()->setCurrentText(method);
    EXPECT_EQ(panel->detect(), 1) << method;
  }
  // Off: the highlights go.
  action->trigger();
  EXPECT_FALSE(panel->enabledBox()->isChecked());
  EXPECT_TRUE(panel->highlights().empty());
  EXPECT_EQ(window->view().renderer()->GetActors()->GetNumberOfItems(), actors);
  (void)a;
}

TEST(CollisionGui, MovingIntoContactIsTakenBack)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<CollisionPanel*>("CollisionPanel");
  ASSERT_NE(panel, nullptr);
  window->addSource("sphere");
  const parallax::NodeId b = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  parallax::TransformSpec apart;
  apart.Translate = { 3.0, 0.0, 0.0 };
  window->document().setTransform(b, apart);
  ASSERT_TRUE(window->waitUntilIdle());
  panel->enabledBox()->setChecked(true);
  // A move that stays free is kept.
  parallax::TransformSpec nearer;
  nearer.Translate = { 1.5, 0.0, 0.0 };
  window->document().setTransform(b, nearer);
  QApplication::processEvents();
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_EQ(window->document().scene().find(b)->Xform.Translate[0], 1.5);
  // A move into the other sphere is taken back to the last free placement.
  parallax::TransformSpec into;
  into.Translate = { 0.6, 0.0, 0.0 };
  window->document().setTransform(b, into);
  QApplication::processEvents();
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_EQ(window->document().scene().find(b)->Xform.Translate[0], 1.5);
  EXPECT_EQ(panel->detect(), 0);
  // With detection off, objects may pass through each other.
  panel->enabledBox()->setChecked(false);
  window->document().setTransform(b, into);
  QApplication::processEvents();
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_EQ(window->document().scene().find(b)->Xform.Translate[0], 0.6);
}

TEST(CollisionGui, TimeCriticalDemoRuns)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<CollisionPanel*>("CollisionPanel");
  ASSERT_NE(panel, nullptr);
  const int actors = window->view().renderer()->GetActors()->GetNumberOfItems();
  panel->startDemo(64);
  ASSERT_NE(panel->demoActor(), nullptr);
  EXPECT_EQ(window->view().renderer()->GetActors()->GetNumberOfItems(), actors + 1);
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_TRUE(panel->stepDemo());
  }
  // 64 bodies cycling through three icospheres (80 triangles) and three boxes (12): 33 and 31.
  const vtkIdType cells = panel->demoActor()->GetMapper()->GetInput()->GetNumberOfCells();
  EXPECT_EQ(cells, 33 * 80 + 31 * 12);
  auto* label = panel->findChild<QLabel*>("collisionDemoStatistics");
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(label->text().contains("64 objects")) << label->text().toStdString();
  panel->stopDemo();
  EXPECT_EQ(panel->demoActor(), nullptr);
  EXPECT_FALSE(panel->stepDemo());
  EXPECT_EQ(window->view().renderer()->GetActors()->GetNumberOfItems(), actors);
}
} // namespace
