// SPDX-License-Identifier: GPL-3.0-or-later
// The Spatial dock: the octree of a selected sphere is drawn and its statistics bound the
// sphere's volume; an open surface or no selection is refused with the reason; octrees of a
// point cloud and of an image; the point-cloud level of detail follows the camera; BSP split
// planes and translucent drawing in BSP order.
#include "../pxGuiTestUtilities.h"
#include "extensions/Spatial/pxOctreePanel.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QRegularExpression>
#include <QSpinBox>

#include <gtest/gtest.h>

#include "pxSceneRenderer.h"
#include "vtkPxBSPDepthSortFilter.h"
#include "vtkPxPointCloudLODFilter.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <regex>

namespace
{
using parallax::gui::OctreePanel;

TEST(SpatialGui, OctreeOfSelectedSphere)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<OctreePanel*>("SpatialOctreePanel");
  ASSERT_NE(panel, nullptr) << "no Octree dock";
  QAction* action = window->action("actionSpatialOctree");
  ASSERT_NE(action, nullptr);
  const parallax::NodeId sphere = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  window->selectNode(sphere);
  panel->depthBox()->setValue(4);
  const int actorsBefore = window->view().renderer()->GetActors()->GetNumberOfItems();
  action->trigger();
  ASSERT_NE(panel->octreeActor(), nullptr) << panel->statisticsLabel()->text().toStdString();
  EXPECT_TRUE(panel->isVisible());
  EXPECT_EQ(window->view().renderer()->GetActors()->GetNumberOfItems(), actorsBefore + 1);
  EXPECT_GT(panel->octreeActor()->GetMapper()->GetInput()->GetNumberOfCells(), 0);
  const std::string text = panel->statisticsLabel()->text().toStdString();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("lies in \\[([0-9.e+-]+), ([0-9.e+-]+)\\]")))
    << text;
  // The sphere source's polyhedron (radius 0.5, resolution 32 or so): volume a little below
  // 4/3 pi 0.125 = 0.5236, so it lies inside the bounds, which are not trivially wide.
  const double lower = std::stod(m[1]);
  const double upper = std::stod(m[2]);
  EXPECT_LT(lower, 0.5236);
  EXPECT_GT(upper, 0.45);
  EXPECT_GT(lower, 0.15);
  EXPECT_LT(upper, 1.0);
  panel->clear();
  EXPECT_EQ(panel->octreeActor(), nullptr);
  EXPECT_EQ(window->view().renderer()->GetActors()->GetNumberOfItems(), actorsBefore);
}

TEST(SpatialGui, OctreeNeedsAClosedSelection)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<OctreePanel*>("SpatialOctreePanel");
  ASSERT_NE(panel, nullptr);
  EXPECT_FALSE(panel->showOctree(3)); // nothing selected
  EXPECT_TRUE(panel->statisticsLabel()->text().contains("Select"));
  const parallax::NodeId plane = window->addSource("plane");
  ASSERT_TRUE(window->waitUntilIdle());
  window->selectNode(plane);
  EXPECT_FALSE(panel->showOctree(3));
  EXPECT_TRUE(panel->statisticsLabel()->text().contains("not closed"))
    << panel->statisticsLabel()->text().toStdString();
  EXPECT_EQ(panel->octreeActor(), nullptr);
}

TEST(SpatialGui, OctreeOfPointCloudAndOfImage)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<OctreePanel*>("SpatialOctreePanel");
  ASSERT_NE(panel, nullptr);
  window->openFiles({ QString(PARALLAX_TEST_DATA_DIR) + "/cloud_bin_0.pcd",
    QString(PARALLAX_TEST_DATA_DIR) + "/Spatial/quadtree8x8.vti" });
  ASSERT_TRUE(window->waitUntilIdle());
  const auto& scene = window->document().scene();
  const parallax::NodeId cloud = parallax::gui::test::findNode(scene, "cloud_bin_0.pcd");
  const parallax::NodeId image = parallax::gui::test::findNode(scene, "quadtree8x8.vti");
  ASSERT_NE(cloud, parallax::NoNode);
  ASSERT_NE(image, parallax::NoNode);
  window->selectNode(cloud);
  ASSERT_TRUE(panel->showOctree(4)) << panel->statisticsLabel()->text().toStdString();
  EXPECT_TRUE(panel->statisticsLabel()->text().contains("occupied"))
    << panel->statisticsLabel()->text().toStdString();
  EXPECT_GT(panel->octreeActor()->GetMapper()->GetInput()->GetNumberOfCells(), 8);
  // The hand-worked quadtree (tests/data/Spatial/README.md): 2 black, 8 white at threshold 100.
  window->selectNode(image);
  panel->thresholdBox()->setValue(100);
  ASSERT_TRUE(panel->showOctree(8)) << panel->statisticsLabel()->text().toStdString();
  EXPECT_TRUE(panel->statisticsLabel()->text().contains("8 white, 2 black, 0 partial"))
    << panel->statisticsLabel()->text().toStdString();
}

TEST(SpatialGui, LevelOfDetailFollowsTheCamera)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<OctreePanel*>("SpatialOctreePanel");
  ASSERT_NE(panel, nullptr);
  window->openFiles({ QString(PARALLAX_TEST_DATA_DIR) + "/cloud_bin_0.pcd" });
  ASSERT_TRUE(window->waitUntilIdle());
  const parallax::NodeId cloud =
    parallax::gui::test::findNode(window->document().scene(), "cloud_bin_0.pcd");
  window->selectNode(cloud);
  EXPECT_TRUE(panel->setLevelOfDetail(true)) << panel->lodLabel()->text().toStdString();
  ASSERT_NE(panel->lodActor(), nullptr) << panel->lodLabel()->text().toStdString();
  vtkActor* own = window->sceneRenderer().actor(cloud);
  EXPECT_FALSE(own->GetVisibility()); // the octree's points replace the cloud's
  panel->findChild<QDoubleSpinBox*>("lodPixels")->setValue(8);
  window->resetView();
  window->view().render();
  const vtkIdType near = panel->lodFilter()->GetOutput()->GetNumberOfPoints();
  EXPECT_GT(near, 0);
  EXPECT_LE(near, 3903);
  // Far away the cloud is small on screen: far fewer points, live with the camera.
  window->view().renderer()->GetActiveCamera()->Dolly(0.05);
  window->view().render();
  const vtkIdType far = panel->lodFilter()->GetOutput()->GetNumberOfPoints();
  EXPECT_LT(far, near / 2) << near << " near, " << far << " far";
  EXPECT_TRUE(panel->lodLabel()->text().contains("of 3903 points"))
    << panel->lodLabel()->text().toStdString();
  // The point budget caps the points per frame.
  window->view().renderer()->GetActiveCamera()->Dolly(20);
  panel->findChild<QSpinBox*>("lodBudget")->setValue(100);
  window->view().render();
  EXPECT_LE(panel->lodFilter()->GetOutput()->GetNumberOfPoints(), 100);
  EXPECT_GT(panel->lodFilter()->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(panel->lodFilter()->GetPointBudget(), 100);
  ASSERT_TRUE(panel->setLevelOfDetail(false));
  EXPECT_EQ(panel->lodActor(), nullptr);
  EXPECT_TRUE(own->GetVisibility());
  // A surface is refused.
  window->selectNode(window->addSource("sphere"));
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_FALSE(panel->setLevelOfDetail(true));
  EXPECT_TRUE(panel->lodLabel()->text().contains("point cloud"));
}

TEST(SpatialGui, BspPlanesAndTranslucentDrawing)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<OctreePanel*>("SpatialOctreePanel");
  ASSERT_NE(panel, nullptr);
  const parallax::NodeId sphere = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  window->selectNode(sphere);
  ASSERT_TRUE(panel->showSplitPlanes(3)) << panel->bspLabel()->text().toStdString();
  const vtkIdType planes = panel->planesActor()->GetMapper()->GetInput()->GetNumberOfCells();
  EXPECT_GE(planes, 3); // root, two children, ... (a node whose cell misses the box is skipped)
  EXPECT_LE(planes, 7);
  EXPECT_TRUE(panel->bspLabel()->text().contains(QRegularExpression("[0-9]+ in power leaves")))
    << panel->bspLabel()->text().toStdString();
  panel->clearSplitPlanes();
  EXPECT_EQ(panel->planesActor(), nullptr);

  ASSERT_TRUE(panel->setBspTranslucency(true)) << panel->bspLabel()->text().toStdString();
  ASSERT_NE(panel->bspActor(), nullptr);
  EXPECT_FALSE(window->sceneRenderer().actor(sphere)->GetVisibility());
  EXPECT_LT(panel->bspActor()->GetProperty()->GetOpacity(), 1.0);
  // The eye follows the camera (the sphere has no transform: the same point).
  vtkCamera* camera = window->view().renderer()->GetActiveCamera();
  camera->SetPosition(0.3, -2.0, 1.5);
  window->view().render();
  const double* eye = panel->bspFilter()->GetEyePosition();
  EXPECT_NEAR(eye[0], 0.3, 1e-9);
  EXPECT_NEAR(eye[1], -2.0, 1e-9);
  EXPECT_NEAR(eye[2], 1.5, 1e-9);
  EXPECT_GT(panel->bspFilter()->GetOutput()->GetNumberOfCells(), 0);
  // An object added afterwards is drawn before the blended surface (else its depth hid it).
  const parallax::NodeId cube = window->addSource("cube");
  ASSERT_TRUE(window->waitUntilIdle());
  window->view().render();
  vtkActor* cubeActor = window->sceneRenderer().actor(cube);
  ASSERT_NE(cubeActor, nullptr);
  EXPECT_TRUE(cubeActor->GetVisibility());
  EXPECT_EQ(window->view().renderer()->GetActors()->GetLastActor(), panel->bspActor());
  ASSERT_TRUE(panel->setBspTranslucency(false));
  EXPECT_TRUE(window->sceneRenderer().actor(sphere)->GetVisibility());
}
} // namespace
