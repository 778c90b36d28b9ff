// SPDX-License-Identifier: GPL-3.0-or-later
// The Motion capture dock: load a trial, play, the frame changes; step and scrub; bad files.
#include "../pxGuiTestUtilities.h"
#include "extensions/Mocap/pxMocapPanel.h"
#include "pxMainWindow.h"

#include <QApplication>
#include <QLabel>
#include <QTableWidget>
#include <QTest>

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>

namespace
{
using parallax::gui::MocapPanel;

QString trial(const char* name)
{
  return QString(PARALLAX_TEST_DATA_DIR) + "/Mocap/" + name;
}

TEST(MocapGui, LoadPlayAndStep)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<MocapPanel*>("MocapPanel");
  ASSERT_NE(panel, nullptr) << "no Motion capture dock";
  ASSERT_TRUE(panel->openTrial(trial("Eb015pi.c3d")));
  EXPECT_EQ(panel->frameCount(), 450);
  EXPECT_EQ(panel->currentFrame(), 0);
  EXPECT_EQ(panel->markerTable()->rowCount(), 26);
  EXPECT_EQ(panel->markerTable()->item(0, 0)->text(), "RFT1");
  EXPECT_TRUE(panel->frameLabel()->text().contains("Frame 1 "));
  EXPECT_TRUE(panel->markerActor()->GetVisibility());

  const QString before = panel->markerTable()->item(0, 2)->text();
  panel->play();
  EXPECT_TRUE(panel->isPlaying());
  QTest::qWait(600);
  panel->pause();
  EXPECT_FALSE(panel->isPlaying());
  const int played = panel->currentFrame();
  EXPECT_GT(played, 0) << "playing did not advance the frame";
  EXPECT_TRUE(panel->frameLabel()->text().contains(QString("Frame %1 ").arg(played + 1)))
    << panel->frameLabel()->text().toStdString();

  panel->step(1);
  EXPECT_EQ(panel->currentFrame(), played + 1);
  panel->step(-2);
  EXPECT_EQ(panel->currentFrame(), played - 1);
  panel->setFrame(449);
  EXPECT_TRUE(panel->frameLabel()->text().contains("t = 8.980 s"))
    << panel->frameLabel()->text().toStdString();
  panel->setFrame(0);
  EXPECT_EQ(panel->markerTable()->item(0, 2)->text(), before);
  // The rendered view shows the markers (the frame differs from the background alone).
  const QImage withMarkers = parallax::gui::test::frame(*window);
  panel->markerActor()->VisibilityOff();
  const QImage without = parallax::gui::test::frame(*window);
  panel->markerActor()->VisibilityOn();
  EXPECT_GT(parallax::gui::test::differingPixels(withMarkers, without), 20);
}

TEST(MocapGui, BvhShowsTheSkeleton)
{
  const QString path = QString(PARALLAX_GUI_TEST_OUTPUT_DIR) + "/mocap-arm.bvh";
  parallax::gui::test::writeBytes(path,
    "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n JOINT B\n"
    " {\n  OFFSET 10 0 0\n  CHANNELS 1 Zrotation\n  End Site\n  {\n   OFFSET 10 0 0\n  }\n }\n}\n"
    "MOTION\nFrames: 3\nFrame Time: 0.1\n0 0 0 0\n0 0 0 45\n0 0 0 90\n");
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<MocapPanel*>("MocapPanel");
  ASSERT_NE(panel, nullptr);
  ASSERT_TRUE(panel->openTrial(path));
  EXPECT_EQ(panel->frameCount(), 3);
  EXPECT_EQ(panel->markerTable()->rowCount(), 3);
  EXPECT_TRUE(panel->skeletonActor()->GetVisibility());
  auto* bones = vtkPolyData::SafeDownCast(panel->skeletonActor()->GetMapper()->GetInput());
  ASSERT_NE(bones, nullptr);
  EXPECT_EQ(bones->GetNumberOfLines(), 2);
  panel->setFrame(2); // the end site swings to (10, 10, 0)
  EXPECT_EQ(panel->markerTable()->item(2, 2)->text(), "10.00");
  EXPECT_EQ(panel->markerTable()->item(2, 3)->text(), "10.00");
}

TEST(MocapGui, BadTrialIsReported)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<MocapPanel*>("MocapPanel");
  ASSERT_NE(panel, nullptr);
  EXPECT_FALSE(panel->openTrial(trial("badParameterOffset.c3d")));
  EXPECT_EQ(panel->frameCount(), 0);
  EXPECT_TRUE(panel->fileLabel()->text().contains("badParameterOffset.c3d: bad parameter offset"))
    << panel->fileLabel()->text().toStdString();
  // A good trial still opens afterwards.
  EXPECT_TRUE(panel->openTrial(trial("MyCube.c3d")));
  EXPECT_EQ(panel->frameCount(), 1);
  EXPECT_EQ(panel->markerTable()->rowCount(), 14);
  EXPECT_FALSE(panel->skeletonActor()->GetVisibility());
}
} // namespace
