// SPDX-License-Identifier: GPL-3.0-or-later
// The Audio dock: a tone attached to a scene object (undoable), rendered to a file over
// headphones and loudspeakers, and the HRTF's measurement directions in the 3-D view.
#include "../pxGuiTestUtilities.h"
#include "extensions/Acoustics/pxAudioPanel.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxSceneDocument.h"
#include "pxSoundFile.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLineEdit>

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkRenderer.h>

namespace
{
using parallax::gui::AudioPanel;

TEST(AcousticsGui, AttachRenderAndDirections)
{
  if (!QFile::exists(PARALLAX_KEMAR_SOFA))
  {
    GTEST_SKIP() << PARALLAX_KEMAR_SOFA " is absent (Debian package libmysofa1)";
  }
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<AudioPanel*>("AudioPanel");
  ASSERT_NE(panel, nullptr) << "no Audio dock";
  QAction* action = window->action("actionAudio");
  ASSERT_NE(action, nullptr);
  action->trigger();
  EXPECT_TRUE(panel->isVisible());
  panel->hrtfEdit()->setText(PARALLAX_KEMAR_SOFA);

  // Rendering without sounds says why.
  QString why;
  EXPECT_FALSE(panel->renderToFile(parallax::gui::test::outputDir() + "/none.wav", &why));
  EXPECT_TRUE(why.contains("no sounds")) << why.toStdString();

  const parallax::NodeId node = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  parallax::TransformSpec left;
  left.Translate = { -2.0, 0.0, 0.0 };
  window->document().setTransform(node, left);
  ASSERT_TRUE(panel->attachSound(node, QString(), "noise"));
  ASSERT_TRUE(window->document().scene().Extensions.count("sounds"));
  EXPECT_NE(
    window->document().scene().Extensions.at("sounds").find("\"noise\""), std::string::npos);

  // Headphones: two channels; the sphere is on the left (-x), so the left ear is louder.
  const QString wav = parallax::gui::test::outputDir() + "/audio-headphones.wav";
  panel->modeBox()->setCurrentIndex(0);
  ASSERT_TRUE(panel->renderToFile(wav, &why)) << why.toStdString();
  const parallax::SoundBuffer out = parallax::SoundFile::read(wav.toStdString());
  ASSERT_EQ(out.Channels.size(), 2u);
  double el = 0, er = 0;
  for (std::size_t i = 0; i < out.frames(); ++i)
  {
    el += out.Channels[0][i] * out.Channels[0][i];
    er += out.Channels[1][i] * out.Channels[1][i];
  }
  EXPECT_GT(el, 2 * er);
  // Loudspeakers with crosstalk cancellation.
  panel->modeBox()->setCurrentIndex(1);
  const QString ctc = parallax::gui::test::outputDir() + "/audio-loudspeakers.flac";
  ASSERT_TRUE(panel->renderToFile(ctc, &why)) << why.toStdString();
  EXPECT_TRUE(QFile::exists(ctc));

  // Undo removes the attached sound.
  window->document().undo();
  EXPECT_FALSE(window->document().scene().Extensions.count("sounds"));

  // The measurement directions as points in the view.
  const int actors = window->view().renderer()->GetActors()->GetNumberOfItems();
  panel->directionsBox()->setChecked(true);
  ASSERT_NE(panel->directionsActor(), nullptr);
  EXPECT_EQ(window->view().renderer()->GetActors()->GetNumberOfItems(), actors + 1);
  EXPECT_EQ(panel->directionsActor()->GetMapper()->GetInput()->GetNumberOfPoints(), 710);
  panel->directionsBox()->setChecked(false);
  EXPECT_EQ(window->view().renderer()->GetActors()->GetNumberOfItems(), actors);
  // Closing the window with the directions shown and a render running is clean.
  panel->directionsBox()->setChecked(true);
  window->document().redo();
  panel->startRender(parallax::gui::test::outputDir() + "/audio-closing.wav");
  EXPECT_TRUE(
    panel->rendering() || QFile::exists(parallax::gui::test::outputDir() + "/audio-closing.wav"));
  window.reset();
}
} // namespace
