// SPDX-License-Identifier: GPL-3.0-or-later
// The Colour dock: open a LAS cloud (the exploration readers are in the GUI's registry),
// colour it by an array with a colour map and a scalar bar, and back to its material.
#include "../pxGuiTestUtilities.h"
#include "extensions/Exploration/pxColorPanel.h"
#include "pxColorMap.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxSceneRenderer.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>

#include <vtkActor.h>
#include <vtkLookupTable.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

using namespace parallax;
using namespace parallax::gui;

TEST(ExplorationGui, ColorDockColoursSelectedObject)
{
  auto window = test::makeWindow();
  window->openFiles({ QStringLiteral(PARALLAX_TEST_DATA_DIR "/Exploration/simple.las") });
  ASSERT_TRUE(window->waitUntilIdle());
  ASSERT_TRUE(window->errors().isEmpty()) << window->errors().join("; ").toStdString();
  const NodeId id = test::findNode(window->document().scene(), "simple.las");
  ASSERT_NE(id, NoNode);
  window->selectNode(id);

  QAction* open = window->action("actionExplorationColor");
  ASSERT_NE(open, nullptr);
  open->trigger();
  auto* panel = window->findChild<ColorPanel*>("ExplorationColorPanel");
  ASSERT_NE(panel, nullptr);
  EXPECT_TRUE(panel->isVisible());
  const int intensity = panel->arrayBox()->findText("point:Intensity");
  ASSERT_GE(intensity, 0);
  EXPECT_GE(panel->arrayBox()->findText("point:RGB:magnitude"), 0);
  panel->arrayBox()->setCurrentIndex(intensity);
  panel->mapBox()->setCurrentText("plasma");
  panel->customRangeBox()->setChecked(true);
  panel->minimumBox()->setValue(10);
  panel->maximumBox()->setValue(200);
  ASSERT_TRUE(panel->apply()) << panel->statusLabel()->text().toStdString();

  auto* mapper = vtkPolyDataMapper::SafeDownCast(window->sceneRenderer().actor(id)->GetMapper());
  ASSERT_NE(mapper, nullptr);
  EXPECT_STREQ(mapper->GetArrayName(), "Intensity");
  auto* lut = vtkLookupTable::SafeDownCast(mapper->GetLookupTable());
  ASSERT_NE(lut, nullptr);
  EXPECT_DOUBLE_EQ(lut->GetRange()[0], 10.0);
  EXPECT_DOUBLE_EQ(lut->GetRange()[1], 200.0);
  double rgb[3];
  lut->GetColor(10.0, rgb);
  EXPECT_NEAR(rgb[0], ColorMap::preset("plasma").at(0)[0], 1.0 / 255);
  ASSERT_NE(panel->scalarBar(), nullptr);
  EXPECT_TRUE(window->view().renderer()->HasViewProp(panel->scalarBar()));
  const QImage coloured = test::frame(*window);

  panel->clear();
  EXPECT_EQ(panel->scalarBar(), nullptr);
  EXPECT_EQ(mapper->GetScalarMode(), VTK_SCALAR_MODE_DEFAULT);
  const QImage material = test::frame(*window);
  EXPECT_GT(test::differingPixels(coloured, material), 50);

  // An unknown array is reported, not applied.
  panel->arrayBox()->addItem("point:NoSuchArray");
  panel->arrayBox()->setCurrentText("point:NoSuchArray");
  EXPECT_FALSE(panel->apply());
  EXPECT_FALSE(panel->statusLabel()->text().isEmpty());
}
