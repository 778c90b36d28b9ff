// SPDX-License-Identifier: GPL-3.0-or-later
// The Octree dock: the octree of a selected sphere is drawn and its statistics bound the
// sphere's volume; an open surface or no selection is refused with the reason.
#include "../pxGuiTestUtilities.h"
#include "extensions/Spatial/pxOctreePanel.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"

#include <QAction>
#include <QLabel>
#include <QSpinBox>

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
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
} // namespace
