// SPDX-License-Identifier: GPL-3.0-or-later
// The Audio dock: a tone attached to a scene object (undoable), rendered to a file over
// headphones and loudspeakers, and the HRTF's measurement directions in the 3-D view.
#include "../pxGuiTestUtilities.h"
#include "extensions/Acoustics/pxAudioPanel.h"
#include "extensions/Mocap/pxMocapPanel.h"
#include "pxDisplayPanel.h"
#include "pxHeadTrial.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxSceneDocument.h"
#include "pxSoundFile.h"
#include "pxStreamingRenderer.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QThread>

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace
{
using parallax::gui::AudioPanel;

struct Energies
{
  double Left = 0, Right = 0;
};
Energies energies(const QString& wav)
{
  const parallax::SoundBuffer out = parallax::SoundFile::read(wav.toStdString());
  Energies e;
  for (std::size_t i = 0; i < out.frames(); ++i)
  {
    e.Left += out.Channels[0][i] * out.Channels[0][i];
    e.Right += out.Channels[1][i] * out.Channels[1][i];
  }
  return e;
}

// A window with the Audio dock shown, KEMAR chosen and noise attached to a sphere 2 m to the
// left of the origin (-x).
AudioPanel* noiseOnTheLeft(parallax::gui::MainWindow& window)
{
  auto* panel = window.findChild<AudioPanel*>("AudioPanel");
  if (!panel)
  {
    return nullptr;
  }
  window.action("actionAudio")->trigger();
  panel->hrtfEdit()->setText(PARALLAX_KEMAR_SOFA);
  const parallax::NodeId node = window.addSource("sphere");
  if (!window.waitUntilIdle())
  {
    return nullptr;
  }
  parallax::TransformSpec left;
  left.Translate = { -2.0, 0.0, 0.0 };
  window.document().setTransform(node, left);
  return panel->attachSound(node, QString(), "noise") ? panel : nullptr;
}

// The source 2 m ahead of where the head of tests/data/Acoustics/head-turn.trc starts (scene
// (1, 1.6, -2), facing -z): the last node added, the sphere the noise is attached to, is moved
// to (1, 1.6, -4). Returns that node (NoNode when the scene is empty).
parallax::NodeId placeSourceAheadOfTheTrialHead(parallax::gui::MainWindow& window)
{
  const parallax::Scene& scene = window.document().scene();
  parallax::NodeId node = parallax::NoNode;
  for (parallax::NodeId id : scene.depthFirst())
  {
    node = id;
  }
  if (node != parallax::NoNode)
  {
    parallax::TransformSpec ahead;
    ahead.Translate = { 1.0, 1.6, -4.0 };
    window.document().setTransform(node, ahead);
  }
  return node;
}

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

namespace
{
TEST(AcousticsGui, ListenerFollowsTheHeadPose)
{
  if (!QFile::exists(PARALLAX_KEMAR_SOFA))
  {
    GTEST_SKIP() << PARALLAX_KEMAR_SOFA " is absent (Debian package libmysofa1)";
  }
  auto window = parallax::gui::test::makeWindow();
  AudioPanel* panel = noiseOnTheLeft(*window);
  ASSERT_NE(panel, nullptr);
  // The Display dock's head turned around (yaw 180): the source at -x is now on its right.
  parallax::HeadPose head;
  head.Position = { 0, 0, 0 };
  head.Yaw = 180;
  window->displayPanel()->setHead(head);
  QString why;
  const QString fixed = parallax::gui::test::outputDir() + "/audio-scene-listener.wav";
  ASSERT_TRUE(panel->renderToFile(fixed, &why)) << why.toStdString();
  const Energies a = energies(fixed);
  EXPECT_GT(a.Left, 2 * a.Right) << "the sounds section's listener looks along -z";
  panel->followHeadBox()->setChecked(true);
  EXPECT_TRUE(
    panel->listenerHead().isApprox(parallax::Transform::rotation(180, { 0, 1, 0 }), 1e-12));
  const QString followed = parallax::gui::test::outputDir() + "/audio-head-pose.wav";
  ASSERT_TRUE(panel->renderToFile(followed, &why)) << why.toStdString();
  const Energies b = energies(followed);
  EXPECT_GT(b.Right, 2 * b.Left) << "the listener did not follow the head pose";
}

TEST(AcousticsGui, ListenerFromAMotionCaptureTrial)
{
  if (!QFile::exists(PARALLAX_KEMAR_SOFA) || !parallax::HeadTrial::available())
  {
    GTEST_SKIP() << "needs " PARALLAX_KEMAR_SOFA " and the Kinematics module";
  }
  auto window = parallax::gui::test::makeWindow();
  AudioPanel* panel = noiseOnTheLeft(*window);
  ASSERT_NE(panel, nullptr);
  // The source 2 m ahead of where the trial's head starts (scene (1, 1.6, -2), facing -z);
  // the head then turns 90 degrees left, so for most of the file the source is on its right.
  ASSERT_NE(placeSourceAheadOfTheTrialHead(*window), parallax::NoNode);
  QString why;
  const QString plain = parallax::gui::test::outputDir() + "/audio-no-trial.wav";
  ASSERT_TRUE(panel->renderToFile(plain, &why)) << why.toStdString();
  panel->headTrialEdit()->setText(PARALLAX_TEST_DATA_DIR "/Acoustics/head-turn.trc");
  EXPECT_EQ(panel->headSegmentEdit()->text().toStdString(), "markers LFHD,RFHD,LBHD,RBHD");
  const QString turned = parallax::gui::test::outputDir() + "/audio-head-trial.wav";
  ASSERT_TRUE(panel->renderToFile(turned, &why)) << why.toStdString();
  const Energies a = energies(plain), b = energies(turned);
  EXPECT_GT(b.Right, 4 * b.Left) << "the listener did not turn with the trial's head";
  EXPECT_GT(b.Right / b.Left, 2 * a.Right / a.Left);
  // A bad segment is a clear error, not a crash.
  panel->headSegmentEdit()->setText("markers LFHD,RFHD,NOSE");
  EXPECT_FALSE(panel->renderToFile(turned, &why));
  EXPECT_NE(why.toStdString().find("has no marker 'NOSE'"), std::string::npos) << why.toStdString();
}

TEST(AcousticsGui, HeadTrialFromTheMocapDock)
{
  if (!QFile::exists(PARALLAX_KEMAR_SOFA) || !parallax::HeadTrial::available())
  {
    GTEST_SKIP() << "needs " PARALLAX_KEMAR_SOFA " and the Kinematics module";
  }
  auto window = parallax::gui::test::makeWindow();
  AudioPanel* panel = noiseOnTheLeft(*window);
  ASSERT_NE(panel, nullptr);
  auto* mocap = window->findChild<parallax::gui::MocapPanel*>(QStringLiteral("MocapPanel"));
  if (!mocap)
  {
    GTEST_SKIP() << "this build has no Motion capture dock";
  }
  QString why;
  EXPECT_FALSE(panel->useMocapTrial(&why));
  EXPECT_TRUE(why.contains("no trial is open in the Motion capture dock")) << why.toStdString();
  EXPECT_TRUE(panel->headTrialEdit()->text().isEmpty());

  // The trial opened in the Mocap dock becomes the listener's head with one click.
  ASSERT_TRUE(mocap->openTrial(PARALLAX_TEST_DATA_DIR "/Acoustics/head-turn.trc"));
  panel->headTrialFromMocapButton()->click();
  EXPECT_EQ(panel->headTrialEdit()->text().toStdString(), mocap->filePath().toStdString());
  ASSERT_NE(placeSourceAheadOfTheTrialHead(*window), parallax::NoNode);
  const QString turned = parallax::gui::test::outputDir() + "/audio-mocap-dock-trial.wav";
  ASSERT_TRUE(panel->renderToFile(turned, &why)) << why.toStdString();
  const Energies b = energies(turned);
  EXPECT_GT(b.Right, 4 * b.Left) << "the listener did not turn with the Mocap dock's trial";
}

TEST(AcousticsGui, PlayWithoutADeviceSaysWhy)
{
  if (!QFile::exists(PARALLAX_KEMAR_SOFA))
  {
    GTEST_SKIP() << PARALLAX_KEMAR_SOFA " is absent (Debian package libmysofa1)";
  }
  auto window = parallax::gui::test::makeWindow();
  AudioPanel* panel = noiseOnTheLeft(*window);
  ASSERT_NE(panel, nullptr);
  panel->deviceEdit()->setText("parallax-no-such-device");
  QString why;
  EXPECT_FALSE(panel->play(&why));
  EXPECT_TRUE(why.contains("no output device matches 'parallax-no-such-device'") ||
              why.contains("no sound output device"))
    << why.toStdString();
  EXPECT_FALSE(panel->playing());
  EXPECT_TRUE(panel->playButton()->isEnabled());
  EXPECT_FALSE(panel->stopButton()->isEnabled());
  EXPECT_TRUE(panel->latencyLabel()->text().startsWith("Not playing"))
    << panel->latencyLabel()->text().toStdString();
}

TEST(AcousticsGui, PlayOnAnAlsaFileDeviceWithTheLiveHead)
{
  if (!QFile::exists(PARALLAX_KEMAR_SOFA) || !QFile::exists("/usr/share/alsa/alsa.conf"))
  {
    GTEST_SKIP() << "needs " PARALLAX_KEMAR_SOFA " and ALSA's alsa.conf";
  }
  // ALSA's file plugin as the device "parallax_test" (read when PortAudio starts).
  setenv("ALSA_CONFIG_PATH", "/usr/share/alsa/alsa.conf:" PARALLAX_GUI_ALSA_CONF, 1);
  setenv("JACK_DEFAULT_SERVER", "parallax-test-no-server", 1);
  auto window = parallax::gui::test::makeWindow();
  AudioPanel* panel = noiseOnTheLeft(*window);
  ASSERT_NE(panel, nullptr);
  parallax::HeadPose head;
  head.Position = { 0, 0.1, 0 };
  head.Yaw = 90;
  window->displayPanel()->setHead(head);
  panel->followHeadBox()->setChecked(true);
  panel->deviceEdit()->setText("parallax_test");
  QString why;
  ASSERT_TRUE(panel->play(&why)) << why.toStdString();
  EXPECT_TRUE(panel->playing());
  EXPECT_FALSE(panel->playButton()->isEnabled());
  EXPECT_TRUE(panel->latencyLabel()->text().contains("'parallax_test' (ALSA)"))
    << panel->latencyLabel()->text().toStdString();
  EXPECT_TRUE(panel->latencyLabel()->text().contains("block 128 frames"));
  EXPECT_TRUE(panel->latencyLabel()->text().contains("output latency"));
  // The audio thread renders for the live head (the GUI thread does not touch the renderer
  // until it processes events again).
  parallax::StreamingRenderer* live = panel->liveRenderer();
  ASSERT_NE(live, nullptr);
  for (int i = 0; i < 2000 && live->position() == 0; ++i)
  {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(live->position(), 0u) << "the stream callback never ran";
  EXPECT_TRUE(live->lastHead().isApprox(panel->listenerHead(), 1e-12));
  // It plays to the end (10 s of audio; the null device takes it as fast as it comes).
  for (int i = 0; i < 3000 && panel->playing(); ++i)
  {
    QCoreApplication::processEvents();
    QThread::msleep(10);
  }
  EXPECT_FALSE(panel->playing());
  EXPECT_TRUE(panel->statusLabel()->text().startsWith("Played "))
    << panel->statusLabel()->text().toStdString();
  EXPECT_TRUE(QFile::exists(PARALLAX_GUI_ALSA_RAW));
}
} // namespace
