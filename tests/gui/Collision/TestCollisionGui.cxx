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
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTest>
#include <QWindow>

#include "pxMeshDistance.h"
#include "pxMeshFile.h"
#include "pxSceneRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTriangleFilter.h>

namespace
{
using parallax::gui::CollisionPanel;

/** The widget position (Qt, top left origin) where the world point p is drawn. */
QPoint widgetPosition(parallax::gui::MainWindow& window, const std::array<double, 3>& p)
{
  vtkRenderer* renderer = window.view().renderer();
  renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  const int* size = renderer->GetRenderWindow()->GetSize();
  const double ratio = window.view().widget()->devicePixelRatioF();
  return QPoint(static_cast<int>(std::lround(d[0] / ratio)),
    static_cast<int>(std::lround((size[1] - 1 - d[1]) / ratio)));
}

/** An actor's surface in world coordinates as a collision mesh. */
std::unique_ptr<parallax::CollisionMesh> worldMesh(vtkActor* actor)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput()));
  triangles->Update();
  parallax::TriangleMesh mesh = parallax::meshFromPolyData(triangles->GetOutput());
  for (auto& p : mesh.Points)
  {
    const double x[4] = { p[0], p[1], p[2], 1.0 };
    double y[4];
    actor->GetMatrix()->MultiplyPoint(x, y);
    p = { y[0], y[1], y[2] };
  }
  return std::make_unique<parallax::CollisionMesh>(std::move(mesh), "actor");
}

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
  // The same with every broad phase; the dock names it, the pairs tested, the time per frame
  // and the budget.
  for (const char* method : { "all", "octree", "bsp", "sap", "grid" })
  {
    panel->broadPhaseBox()->setCurrentText(method);
    EXPECT_EQ(panel->detect(), 1) << method;
    const std::string text = panel->statisticsLabel()->text().toStdString();
    EXPECT_NE(text.find(std::string("Broad phase ") + method), std::string::npos) << text;
    EXPECT_NE(text.find("1 pairs tested"), std::string::npos) << text;
    EXPECT_NE(text.find("ms per frame"), std::string::npos) << text;
  }
  auto* budget = panel->findChild<QDoubleSpinBox*>();
  ASSERT_NE(budget, nullptr);
  budget->setValue(16.0);
  EXPECT_EQ(panel->detect(), 1);
  EXPECT_NE(panel->statisticsLabel()->text().toStdString().find("budget 16 ms"), std::string::npos)
    << panel->statisticsLabel()->text().toStdString();
  budget->setValue(0.0);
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

TEST(CollisionGui, MouseDragStopsAtTheExactContact)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<CollisionPanel*>("CollisionPanel");
  ASSERT_NE(panel, nullptr);
  const parallax::NodeId a = window->addSource("sphere");
  const parallax::NodeId b = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  parallax::TransformSpec apart;
  apart.Translate = { 3.0, 0.0, 0.0 };
  window->document().setTransform(b, apart);
  ASSERT_TRUE(window->waitUntilIdle());
  vtkRenderer* renderer = window->view().renderer();
  // Far enough that both spheres stay in view however narrow the docks leave the view (B's
  // centre is 1.5 from the view's centre: at z = 12 a 250-pixel-wide view showed +-1.52).
  renderer->GetActiveCamera()->SetPosition(1.5, 0.0, 20.0);
  renderer->GetActiveCamera()->SetFocalPoint(1.5, 0.0, 0.0);
  renderer->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();
  window->view().render();
  panel->enabledBox()->setChecked(true);
  panel->dragBox()->setChecked(true);
  // A real drag with the mouse: press on B's centre, move in five steps to A's centre (deep
  // inside A: the spheres have radius 0.5), release.
  QWidget* view = window->view().widget();
  QWindow* top = view->window()->windowHandle();
  ASSERT_NE(top, nullptr);
  auto at = [&](const std::array<double, 3>& p)
  { return view->mapTo(view->window(), widgetPosition(*window, p)); };
  const QPoint from = at({ 3.0, 0.0, 0.5 }); // B's front, facing the camera
  const QPoint to = at({ 0.0, 0.0, 0.5 });
  QTest::mousePress(top, Qt::LeftButton, Qt::NoModifier, from);
  for (int k = 1; k <= 5; ++k)
  {
    QTest::mouseMove(top, from + (to - from) * k / 5);
    QApplication::processEvents();
  }
  QTest::mouseRelease(top, Qt::LeftButton, Qt::NoModifier, to);
  ASSERT_TRUE(window->waitUntilIdle());
  const double x = window->document().scene().find(b)->Xform.Translate[0];
  EXPECT_LT(x, 2.5) << "the drag did not move the sphere";
  // It stopped where the surfaces touch: apart, but within 1e-3 (the mouse steps were 0.6;
  // the last free placement would have been up to 0.6 away).
  auto ma = worldMesh(window->sceneRenderer().actor(a));
  auto mb = worldMesh(window->sceneRenderer().actor(b));
  const auto d =
    parallax::meshDistance(*ma, parallax::Pose::identity(), *mb, parallax::Pose::identity());
  EXPECT_GT(d.Distance, 0.0);
  EXPECT_LT(d.Distance, 1e-3) << "x = " << x;
  EXPECT_EQ(panel->detect(), 0);
  // The camera did not turn while dragging.
  EXPECT_DOUBLE_EQ(renderer->GetActiveCamera()->GetPosition()[2], 20.0);
}

TEST(CollisionGui, RightDragTurnsAndStopsAtContact)
{
  // Two unit cubes, B at x = 1.1 (a gap of 0.1). Turning B about the view axis (z) swings its
  // corner edges out to 0.5 sqrt 2 from its centre: they touch A's face x = 0.5 when
  // 0.5 sqrt 2 cos(pi / 4 - theta) = 0.6, i.e. at theta = pi / 4 - acos(0.6 / (0.5 sqrt 2)).
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<CollisionPanel*>("CollisionPanel");
  ASSERT_NE(panel, nullptr);
  const parallax::NodeId a = window->addSource("cube");
  const parallax::NodeId b = window->addSource("cube");
  ASSERT_TRUE(window->waitUntilIdle());
  parallax::TransformSpec beside;
  beside.Translate = { 1.1, 0.0, 0.0 };
  window->document().setTransform(b, beside);
  ASSERT_TRUE(window->waitUntilIdle());
  vtkRenderer* renderer = window->view().renderer();
  renderer->GetActiveCamera()->SetPosition(0.5, 0.0, 12.0);
  renderer->GetActiveCamera()->SetFocalPoint(0.5, 0.0, 0.0);
  renderer->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();
  window->view().render();
  panel->enabledBox()->setChecked(true);
  panel->dragBox()->setChecked(true);
  EXPECT_EQ(panel->detect(), 0);
  const std::size_t built = panel->meshesBuilt();
  // A real right-button drag: 60 pixels to the right in six moves (0.6 rad asked for).
  QWidget* view = window->view().widget();
  QWindow* top = view->window()->windowHandle();
  ASSERT_NE(top, nullptr);
  const QPoint from = view->mapTo(view->window(), widgetPosition(*window, { 1.1, 0.0, 0.5 }));
  QTest::mousePress(top, Qt::RightButton, Qt::NoModifier, from);
  for (int k = 1; k <= 6; ++k)
  {
    QTest::mouseMove(top, from + QPoint(10 * k, 0));
    QApplication::processEvents();
  }
  QTest::mouseRelease(top, Qt::RightButton, Qt::NoModifier, from + QPoint(60, 0));
  ASSERT_TRUE(window->waitUntilIdle());
  const parallax::Node* node = window->document().scene().find(b);
  ASSERT_TRUE(node->Xform.Matrix.has_value()) << "the drag did not turn the cube";
  const parallax::Transform& m = *node->Xform.Matrix;
  const double theta = std::abs(std::atan2(m(1, 0), m(0, 0)));
  const double pi = 3.14159265358979323846;
  const double expected = pi / 4 - std::acos(0.6 / (0.5 * std::sqrt(2.0)));
  EXPECT_NEAR(theta, expected, 1e-4);
  // Turned about its centre: the centre stayed at (1.1, 0, 0).
  EXPECT_NEAR(m.applyPoint({ 0, 0, 0 })[0], 1.1, 1e-9);
  EXPECT_NEAR(m.applyPoint({ 0, 0, 0 })[1], 0.0, 1e-9);
  // Apart, within 1e-3 of touching, and no collision.
  auto ma = worldMesh(window->sceneRenderer().actor(a));
  auto mb = worldMesh(window->sceneRenderer().actor(b));
  const auto d =
    parallax::meshDistance(*ma, parallax::Pose::identity(), *mb, parallax::Pose::identity());
  EXPECT_GT(d.Distance, 0.0);
  EXPECT_LT(d.Distance, 1e-3);
  EXPECT_EQ(panel->detect(), 0);
  // Moved by its transform: no collision mesh was rebuilt for the moves.
  EXPECT_EQ(panel->meshesBuilt(), built);
  // The camera did not turn.
  EXPECT_DOUBLE_EQ(renderer->GetActiveCamera()->GetPosition()[2], 12.0);
}

TEST(CollisionGui, DemoSceneFileRuns)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<CollisionPanel*>("CollisionPanel");
  ASSERT_NE(panel, nullptr);
  window->openFiles({ QString::fromStdString(
    std::string(PARALLAX_TEST_DATA_DIR) + "/../../data/demo/collision.parallax.json") });
  ASSERT_TRUE(window->waitUntilIdle());
  ASSERT_GT(window->document().scene().size(), 10U);
  ASSERT_TRUE(panel->startSceneDemo());
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_TRUE(panel->stepDemo());
  }
  auto* label = panel->findChild<QLabel*>("collisionDemoStatistics");
  ASSERT_NE(label, nullptr);
  EXPECT_TRUE(label->text().contains("23 objects")) << label->text().toStdString();
  EXPECT_TRUE(label->text().contains("ms per frame (detection ")) << label->text().toStdString();
  panel->stopDemo();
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
TEST(CollisionGui, KeepBudgetDemoSlowsTheSimulation)
{
  // A budget far below the work of a 1000-object demo (0.01 ms) with "keep the budget": after
  // the first frame
  // (which learns the detection rate) every frame advances less simulated time than dt_r, and
  // the readout says so; without the box every frame advances dt_r (100 %).
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<CollisionPanel*>("CollisionPanel");
  ASSERT_NE(panel, nullptr);
  auto* keep = panel->findChild<QCheckBox*>("collisionKeepBudget");
  ASSERT_NE(keep, nullptr);
  ASSERT_EQ(keep, panel->keepBudgetBox());
  panel->budgetBox()->setValue(0.01);
  auto* label = panel->findChild<QLabel*>("collisionDemoStatistics");
  ASSERT_NE(label, nullptr);
  auto simulatedPercent = [&]()
  {
    const QString text = label->text();
    const int at = text.indexOf("simulated time ");
    EXPECT_GE(at, 0) << text.toStdString();
    const QString rest = text.mid(at + 15);
    return rest.left(rest.indexOf(' ')).toDouble();
  };
  for (bool kept : { false, true })
  {
    keep->setChecked(kept);
    panel->startDemo(1000);
    for (int i = 0; i < 4; ++i)
    {
      EXPECT_TRUE(panel->stepDemo());
      if (i > 0)
      {
        if (kept)
        {
          EXPECT_LT(simulatedPercent(), 100.0) << label->text().toStdString();
        }
        else
        {
          EXPECT_EQ(simulatedPercent(), 100.0) << label->text().toStdString();
        }
      }
    }
    panel->stopDemo();
  }
}
} // namespace
