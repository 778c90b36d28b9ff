// SPDX-License-Identifier: GPL-3.0-or-later
// The Segments dock: fit the OpenSim subject01 legs, axes drawn per frame, residual table.
#include "../pxGuiTestUtilities.h"
#include "extensions/Kinematics/pxKinematicsPanel.h"
#include "extensions/Mocap/pxMocapChart.h"
#include "extensions/Mocap/pxMocapPanel.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "vtkPxSegmentAxesSource.h"

#include <QFileInfo>
#include <QTableWidget>

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <cmath>

namespace
{
using parallax::gui::KinematicsPanel;

const QString Shared = QString(PARALLAX_KINEMATICS_SHARED_DIR) + "/mocap/opensim-models/";
const QString Segments = QString(PARALLAX_TEST_DATA_DIR) + "/Kinematics/opensim_legs.segments.json";

TEST(KinematicsGui, FitDrawsAxesAndResiduals)
{
  if (!QFileInfo::exists(Shared + "subject01_walk1.trc"))
  {
    GTEST_SKIP() << "shared data not found: " << Shared.toStdString();
  }
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<KinematicsPanel*>("KinematicsPanel");
  ASSERT_NE(panel, nullptr) << "no Segments dock";
  EXPECT_FALSE(panel->axesActor()->GetVisibility());
  ASSERT_TRUE(
    panel->fit(Shared + "subject01_static.trc", Shared + "subject01_walk1.trc", Segments));
  EXPECT_EQ(panel->frameCount(), 151);
  QTableWidget* table = panel->segmentTable();
  ASSERT_EQ(table->rowCount(), 5);
  EXPECT_EQ(table->item(0, 0)->text(), "r_thigh");
  EXPECT_EQ(table->item(0, 2)->text(), "151");
  // Frame 1 of the right thigh: the shared Kabsch vector's rms, 0.160 mm.
  EXPECT_EQ(table->item(0, 5)->text(), "0.160");
  EXPECT_TRUE(panel->axesActor()->GetVisibility());
  vtkPolyData* axes = panel->axesSource()->GetOutput();
  panel->axesSource()->Update();
  EXPECT_EQ(axes->GetNumberOfLines(), 15);
  double before[3];
  axes->GetPoint(0, before);
  panel->setFrame(100);
  EXPECT_EQ(panel->currentFrame(), 100);
  panel->axesSource()->Update();
  double after[3];
  panel->axesSource()->GetOutput()->GetPoint(0, after);
  // The thigh moves forward during the walk.
  EXPECT_GT(std::abs(after[0] - before[0]) + std::abs(after[2] - before[2]), 100.0);
  EXPECT_NE(table->item(0, 5)->text(), "0.160");
  // The fit drives and follows the Motion capture timeline: the dynamic trial is open there,
  // moving its frame moves the fitted segments, the residuals and the chart's cursor.
  parallax::gui::MocapPanel* timeline = panel->timeline();
  ASSERT_NE(timeline, nullptr) << "the Segments dock does not follow the timeline";
  EXPECT_TRUE(timeline->filePath().endsWith("subject01_walk1.trc"));
  EXPECT_EQ(timeline->frameCount(), 151);
  EXPECT_EQ(timeline->currentFrame(), 100);
  timeline->setFrame(40);
  EXPECT_EQ(panel->currentFrame(), 40);
  double R[9], p[3], rms = 0.0;
  ASSERT_TRUE(panel->pose(0, 40, R, p, rms));
  EXPECT_EQ(table->item(0, 5)->text(), QString::number(rms, 'f', 3));
  panel->axesSource()->Update();
  double origin[3];
  panel->axesSource()->GetOutput()->GetPoint(0, origin);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(origin[k], p[k], 1e-6) << "axes not at the fitted origin of frame 40";
  }
  // The residual chart: one series per segment, the fit's rms per frame, cursor at 40 / rate.
  parallax::gui::MocapChart* chart = panel->residualChart();
  ASSERT_EQ(chart->seriesCount(), 5);
  EXPECT_NEAR(chart->series(0).Y[0], 0.160, 5e-4);
  EXPECT_DOUBLE_EQ(chart->series(0).Y[40], rms);
  EXPECT_DOUBLE_EQ(chart->cursorTime(), chart->series(0).X[40]);
  EXPECT_DOUBLE_EQ(chart->valueAtCursor(0), rms);
  timeline->step(1);
  EXPECT_EQ(panel->currentFrame(), 41);
  // And the Frame box moves the timeline.
  panel->setFrame(7);
  EXPECT_EQ(timeline->currentFrame(), 7);

  // The axes are in the rendered view.
  window->view().renderer()->ResetCamera();
  const QImage withAxes = parallax::gui::test::frame(*window);
  panel->axesActor()->SetVisibility(false);
  const QImage without = parallax::gui::test::frame(*window);
  EXPECT_GT(parallax::gui::test::differingPixels(withAxes, without), 0);
}

TEST(KinematicsGui, BadFilesAreReported)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<KinematicsPanel*>("KinematicsPanel");
  ASSERT_NE(panel, nullptr);
  EXPECT_FALSE(panel->fit("/no/such/static.trc", "/no/such/dynamic.trc", Segments));
  EXPECT_FALSE(panel->fit("/no/such/static.trc", "/no/such/dynamic.trc", "/no/such/seg.json"));
  EXPECT_EQ(panel->frameCount(), 0);
  EXPECT_FALSE(panel->axesActor()->GetVisibility());
}
} // namespace
