// SPDX-License-Identifier: GPL-3.0-or-later
// Viewer-centred display in the desktop app: the Display panel drives the stereo pass of the
// main view, the Room view shows the set-up, failures are reported, scenes keep the set-up.

#include "pxGuiTestUtilities.h"

#include "pxDisplayPanel.h"
#include "pxHeadTrajectory.h"
#include "pxLogPanel.h"
#include "pxMainWindow.h"
#include "pxOffAxisProjection.h"
#include "pxRenderView.h"
#include "pxRoomView.h"
#include "pxScreenWindows.h"
#include "pxUserPrompts.h"
#include "pxViewerCentredMode.h"
#include "vtkPxStereoPass.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMouseEvent>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace px = parallax;
namespace pg = parallax::gui;
using namespace parallax::gui::test;

namespace
{
/** Pixels whose red and green differ by more than tolerance (anaglyph fringes). */
long long redGreenPixels(const QImage& image, int tolerance = 24)
{
  const QImage c = image.convertToFormat(QImage::Format_RGB32);
  long long n = 0;
  for (int y = 0; y < c.height(); ++y)
  {
    const auto* row = reinterpret_cast<const QRgb*>(c.constScanLine(y));
    for (int x = 0; x < c.width(); ++x)
    {
      n += std::abs(qRed(row[x]) - qGreen(row[x])) > tolerance ? 1 : 0;
    }
  }
  return n;
}

/** A scene with everything grey: any red/green difference comes from the stereo mode. */
QByteArray greyScene(const char* display, const char* head)
{
  return QByteArray(R"({ "format": "parallax-scene", "version": 1, "name": "Grey",
    "background": [0.5, 0.5, 0.5],)") +
         (display ? QByteArray(R"("display": )") + display + "," : QByteArray()) +
         (head ? QByteArray(R"("head_pose": )") + head + "," : QByteArray()) + QByteArray(R"(
    "nodes": [
      { "name": "Ball", "object": { "source": "sphere" }, "material": { "color": [0.8, 0.8, 0.8] } },
      { "name": "Box", "transform": { "translate": [0.7, 0.2, -0.9] },
        "object": { "source": "cube", "params": { "size": [0.5, 0.5, 0.5] } },
        "material": { "color": [0.25, 0.25, 0.25] } } ] })");
}

/** Room for the docks on both sides and a main view of a useful size. */
void widen(pg::MainWindow& window)
{
  window.resize(1260, 900);
  QTest::qWait(50);
  QApplication::processEvents();
}

std::unique_ptr<pg::MainWindow> wideDemoWindow()
{
  auto window = makeDemoWindow();
  widen(*window);
  return window;
}

std::unique_ptr<pg::MainWindow> openScene(const QString& path)
{
  auto window = makeWindow();
  widen(*window);
  window->openFiles({ path });
  EXPECT_TRUE(window->waitUntilIdle());
  return window;
}

QJsonObject readJson(const QString& path)
{
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
  return QJsonDocument::fromJson(file.readAll()).object();
}

void settle()
{
  for (int i = 0; i < 3; ++i)
  {
    QApplication::processEvents();
  }
}

QImage roomFrame(pg::MainWindow& window)
{
  settle();
  return window.roomView().view().grabFrame();
}

px::HeadPose head(double x, double y, double z, double yaw = 0, double pitch = 0, double roll = 0)
{
  px::HeadPose h;
  h.Position = { x, y, z };
  h.Yaw = yaw;
  h.Pitch = pitch;
  h.Roll = roll;
  return h;
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& bytes)
{
  const QString path = dir.filePath(name);
  writeBytes(path, bytes);
  return path;
}
} // namespace

// The Display panel drives the pass: mode, head, configuration and screen change the frame;
// the anaglyph has red/cyan fringes; turning the mode off brings the normal camera back.
TEST(DisplayPanel, DrivesStereoPass)
{
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  auto window = openScene(writeFile(dir, "grey.parallax.json", greyScene(nullptr, nullptr)));
  ASSERT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
  pg::DisplayPanel* panel = window->displayPanel();
  ASSERT_NE(panel, nullptr);
  vtkRenderer* renderer = window->view().renderer();
  const px::CameraSpec before = window->sceneRenderer().currentCamera();
  const QImage normal = frame(*window);
  EXPECT_FALSE(window->isViewerCentred());
  EXPECT_EQ(renderer->GetPass(), nullptr);

  // On: through the View menu's action (an undoable edit that adds the scene's sections).
  window->action("actionViewerCentred")->trigger();
  EXPECT_TRUE(window->isViewerCentred());
  EXPECT_TRUE(panel->viewerCentredCheck()->isChecked());
  EXPECT_EQ(renderer->GetPass(), window->viewerCentred().pass());
  EXPECT_EQ(window->document().undoText(), "Turn on viewer-centred display");
  EXPECT_EQ(window->document().scene().Extensions.count("display"), 1u);
  EXPECT_EQ(window->document().scene().Extensions.count("head_pose"), 1u);

  panel->setStereoMode(px::StereoMode::Mono);
  panel->setHead(head(0.0, 0.0, 0.6));
  vtkPxStereoPass* pass = window->viewerCentred().pass();
  EXPECT_EQ(pass->GetStereoMode(), px::StereoMode::Mono);
  const QImage mono = frame(*window);
  ASSERT_FALSE(mono.isNull());
  EXPECT_TRUE(pass->GetLastRenderValid());
  EXPECT_GT(differingPixels(mono, normal), mono.width() * mono.height() / 50)
    << "the viewer-centred frame looks like the normal one";
  EXPECT_LT(redGreenPixels(mono), 20) << "a grey scene in mono must stay grey";

  panel->setStereoMode(px::StereoMode::AnaglyphRedCyan);
  const QImage anaglyph = frame(*window);
  EXPECT_EQ(pass->GetEffectiveMode(), px::StereoMode::AnaglyphRedCyan);
  EXPECT_GT(differingPixels(anaglyph, mono), 50);
  EXPECT_GT(redGreenPixels(anaglyph), 200) << "no red/cyan fringes in the anaglyph";
  anaglyph.save(outputDir() + "/display-anaglyph.png");
  window->grab().save(outputDir() + "/main-window-viewer-centred.png");

  // Another head: another frame (off-axis projection and parallax change).
  panel->setHead(head(0.15, 0.05, 0.5));
  const QImage moved = frame(*window);
  EXPECT_GT(differingPixels(moved, anaglyph), moved.width() * moved.height() / 100);
  // The head through the panel's own spin box (what typing does) moves it as well.
  panel->headBox(0)->setValue(-0.15);
  EXPECT_DOUBLE_EQ(panel->settings().Head.Position[0], -0.15);
  EXPECT_EQ(panel->headSlider(0)->value(), -15);
  const QImage typed = frame(*window);
  EXPECT_GT(differingPixels(typed, moved), 100);

  // Other modes render and differ; side-by-side keeps twice the screen's aspect.
  panel->setStereoMode(px::StereoMode::Left);
  const QImage left = frame(*window);
  panel->setStereoMode(px::StereoMode::SideBySide);
  const QImage sideBySide = frame(*window);
  EXPECT_GT(differingPixels(left, sideBySide), 100);
  panel->setStereoMode(px::StereoMode::RowInterlaced);
  EXPECT_GT(differingPixels(frame(*window), left), 100);

  // IPD, near and far reach the pass.
  panel->ipdBox()->setValue(0.07);
  EXPECT_DOUBLE_EQ(pass->GetIpd(), 0.07);

  // Another configuration and another of its screens.
  ASSERT_TRUE(panel->chooseConfiguration("workbench"));
  panel->setStereoMode(px::StereoMode::Mono);
  EXPECT_EQ(panel->settings().Display.Screens.size(), 2u);
  EXPECT_EQ(panel->screenCombo()->count(), 2);
  const QImage table = frame(*window);
  panel->setScreen(1);
  EXPECT_EQ(panel->screenCombo()->currentText(), "wall");
  const QImage wall = frame(*window);
  EXPECT_GT(differingPixels(table, wall), 100);

  // A head behind the screen: nothing to show, and the panel says so.
  panel->setHead(head(0.0, 1.5, -1.0));
  const QImage behind = frame(*window);
  behind.save(outputDir() + "/display-head-behind.png");
  EXPECT_FALSE(window->viewerCentred().eyesInFront());
  EXPECT_LE(distinctColors(behind), 2) << "a stale frame instead of black";
  settle();
  EXPECT_TRUE(panel->report().contains("behind")) << panel->report().toStdString();

  panel->setHead(head(0.0, 1.5, 1.0));
  EXPECT_TRUE(window->viewerCentred().eyesInFront());
  EXPECT_GT(distinctColors(frame(*window)), 50);
  EXPECT_TRUE(pass->GetLastRenderValid());

  // Off (the panel's switch): the pass goes, the normal camera comes back.
  panel->viewerCentredCheck()->setChecked(false);
  EXPECT_FALSE(window->isViewerCentred());
  EXPECT_FALSE(window->action("actionViewerCentred")->isChecked());
  EXPECT_EQ(renderer->GetPass(), nullptr);
  const px::CameraSpec after = window->sceneRenderer().currentCamera();
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(after.Position[k], before.Position[k], 1e-9);
    EXPECT_NEAR(after.FocalPoint[k], before.FocalPoint[k], 1e-9);
  }
  EXPECT_EQ(window->document().scene().Extensions.count("display"), 0u);
  EXPECT_LT(differingPixels(frame(*window), normal), normal.width() * normal.height() / 200);

  // Undo turns it on again, with the set-up it had.
  window->action("actionUndo")->trigger();
  EXPECT_TRUE(window->isViewerCentred());
  EXPECT_EQ(panel->settings().Display.Name, "Virtual workbench");
  EXPECT_EQ(renderer->GetPass(), pass);
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
}

// The mouse still navigates: the interactive camera composes with the fit; Reset View
// returns to the fit alone.
TEST(DisplayPanel, NavigationComposesWithFit)
{
  auto window = wideDemoWindow();
  window->setViewerCentred(true);
  pg::ViewerCentredMode& viewer = window->viewerCentred();
  frame(*window);
  const px::Transform fit = viewer.fit();
  EXPECT_TRUE(viewer.navigation().isApprox(fit, 1e-9));
  // The fit puts the scene's bounding sphere at the monitor's centre, radius 0.4 * 0.30 m.
  const double* b = viewer.fittedBounds();
  const px::Vec3 centre =
    fit.applyPoint({ (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 });
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(centre[k], 0.0, 1e-9);
  }
  const double diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  EXPECT_NEAR(fit(0, 0) * diagonal / 2, 0.4 * 0.30, 1e-6);

  const QImage fitted = frame(*window);
  vtkCamera* camera = window->view().renderer()->GetActiveCamera();
  camera->Azimuth(40.0); // what a trackball drag does
  const QImage turned = frame(*window);
  EXPECT_FALSE(viewer.navigation().isApprox(fit, 1e-6));
  EXPECT_GT(differingPixels(fitted, turned), 500);
  window->resetView();
  EXPECT_TRUE(viewer.navigation().isApprox(fit, 1e-9));
  EXPECT_LT(differingPixels(frame(*window), fitted), 50);

  // A real left drag in the view (trackball): the scene turns in the room.
  QWidget* widget = window->view().widget();
  const QPoint from = widget->rect().center();
  const QPoint to = from + QPoint(90, 0);
  QMouseEvent press(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(widget, &press);
  for (int step = 1; step <= 6; ++step)
  {
    QMouseEvent move(QEvent::MouseMove,
      from + (to - from) * step / 6,
      Qt::NoButton,
      Qt::LeftButton,
      Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
  }
  QMouseEvent release(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(widget, &release);
  const QImage dragged = frame(*window);
  EXPECT_FALSE(viewer.navigation().isApprox(fit, 1e-6)) << "the drag did not navigate";
  EXPECT_GT(differingPixels(fitted, dragged), 500);
  // The scene's centre stays where the fit put it: the drag turns it about its centre.
  const px::Vec3 still =
    viewer.navigation().applyPoint({ (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 });
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(still[k], 0.0, 1e-6);
  }
  EXPECT_EQ(window->selectedNode(), px::NoNode) << "a drag in viewer-centred mode selected";
}

// In viewer-centred mode a click selects what the tracked eye sees at that point of the
// screen: the pixel of the ball's centre (Kooima's projection of its room position) selects
// the ball, mono and in either half of side-by-side; the background and the bars select nothing.
TEST(DisplayPanel, ClickPicksAlongTheEyesLineOfSight)
{
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  auto window = openScene(writeFile(dir, "grey.parallax.json", greyScene(nullptr, nullptr)));
  ASSERT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
  pg::DisplayPanel* panel = window->displayPanel();
  window->setViewerCentred(true);
  panel->setStereoMode(px::StereoMode::Mono);
  panel->setHead(head(0.05, -0.03, 0.6));
  pg::ViewerCentredMode& viewer = window->viewerCentred();
  frame(*window);
  const px::Scene& scene = window->document().scene();
  auto nameOf = [&](px::NodeId id)
  {
    const px::Node* node = scene.find(id);
    return node ? node->Name : std::string("(nothing)");
  };
  QWidget* widget = window->view().widget();
  vtkRenderer* renderer = window->view().renderer();
  const int* size = window->view().renderWindow()->GetSize();
  auto click = [&](double displayX, double displayY)
  {
    const QPoint at(static_cast<int>(std::floor(displayX)),
      widget->height() - 1 - static_cast<int>(std::floor(displayY)));
    window->selectNode(px::NoNode);
    QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, at);
    for (int i = 0; i < 5; ++i)
    {
      QTest::qWait(10);
    }
    return nameOf(window->selectedNode());
  };
  // Display pixel of a world point for one eye, in the sub-viewport [x0, x1] x [y0, y1] of the
  // renderer's viewport (fractions).
  auto pixelOf = [&](const px::Vec3& world, px::Eye eye, double x0, double x1)
  {
    const pg::ViewerSettings& s = viewer.settings();
    const auto p = px::OffAxisProjection::kooima(s.screen(), s.Head.eye(eye, s.Ipd), s.Near, s.Far);
    const px::Vec3 ndc = p.ndc(viewer.navigation().applyPoint(world));
    double vp[4];
    renderer->GetViewport(vp);
    const double w = (vp[2] - vp[0]) * size[0], h = (vp[3] - vp[1]) * size[1];
    const double u = x0 + (x1 - x0) * (ndc[0] + 1) / 2, v = (ndc[1] + 1) / 2;
    return std::make_pair(vp[0] * size[0] + u * w, vp[1] * size[1] + v * h);
  };
  const px::Vec3 ball{ 0.0, 0.0, 0.0 };
  auto [bx, by] = pixelOf(ball, px::Eye::Centre, 0.0, 1.0);
  EXPECT_EQ(click(bx, by), "Ball") << "at " << bx << "," << by;
  // The same pixel with the normal camera's picker would miss: the interactive camera is not
  // the eye. A background pixel (the viewport's corner) and a bar select nothing.
  double vp[4];
  renderer->GetViewport(vp);
  EXPECT_EQ(click(vp[0] * size[0] + 3, vp[1] * size[1] + 3), "(nothing)");
  if (vp[0] > 0.02)
  {
    EXPECT_EQ(click(vp[0] * size[0] / 2, size[1] / 2.0), "(nothing)") << "a bar picked";
  }
  // Side-by-side: each half is its own eye.
  panel->setStereoMode(px::StereoMode::SideBySide);
  frame(*window);
  auto [lx, ly] = pixelOf(ball, px::Eye::Left, 0.0, 0.5);
  auto [rx, ry] = pixelOf(ball, px::Eye::Right, 0.5, 1.0);
  EXPECT_EQ(click(lx, ly), "Ball") << "left half at " << lx;
  EXPECT_EQ(click(rx, ry), "Ball") << "right half at " << rx;
  // A head moved sideways: the ball's pixel moves, picking follows it.
  panel->setStereoMode(px::StereoMode::AnaglyphRedCyan);
  panel->setHead(head(-0.2, 0.05, 0.5));
  frame(*window);
  auto [ax, ay] = pixelOf(ball, px::Eye::Centre, 0.0, 1.0);
  EXPECT_GT(std::abs(ax - bx), 5.0) << "the head move did not move the ball";
  EXPECT_EQ(click(ax, ay), "Ball");
  // With the mode off, the normal picker is back.
  window->setViewerCentred(false);
  frame(*window);
  EXPECT_FALSE(viewer.isEnabled());
}

// View > Window per Screen: one window per wall of the CAVE, each drawn for the tracked head
// with the main view's mode and navigation, live; another configuration gets as many windows
// as it has screens; closing one window or leaving viewer-centred mode closes them all.
TEST(ScreenWindows, OnePerScreenFollowingTheHead)
{
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  auto window = openScene(writeFile(dir, "grey.parallax.json", greyScene(nullptr, nullptr)));
  pg::DisplayPanel* panel = window->displayPanel();
  ASSERT_TRUE(panel->chooseConfiguration("cave4"));
  panel->setStereoMode(px::StereoMode::Mono);
  panel->setHead(head(0.1, 1.6, 0.3));
  pg::ScreenWindows& screens = window->screenWindows();
  QAction* action = window->action("actionScreenWindows");
  ASSERT_NE(action, nullptr);
  action->trigger();
  EXPECT_TRUE(window->isViewerCentred()) << "the windows need the viewer-centred mode";
  ASSERT_TRUE(screens.isOpen());
  const px::DisplayConfiguration& cave = panel->settings().Display;
  ASSERT_EQ(screens.count(), static_cast<int>(cave.Screens.size()));
  ASSERT_EQ(screens.count(), 4);
  auto frames = [&]()
  {
    frame(*window);
    settle();
    screens.refresh();
    std::vector<QImage> images;
    for (int i = 0; i < screens.count(); ++i)
    {
      images.push_back(screens.view(i).grabFrame());
    }
    return images;
  };
  const std::vector<QImage> first = frames();
  const px::Transform navigation = window->viewerCentred().navigation();
  for (int i = 0; i < screens.count(); ++i)
  {
    const std::string name = cave.Screens[static_cast<std::size_t>(i)].Name;
    SCOPED_TRACE(name);
    EXPECT_TRUE(screens.window(i)->isVisible());
    EXPECT_TRUE(screens.window(i)->windowTitle().contains(QString::fromStdString(name)));
    EXPECT_EQ(screens.pass(i)->GetStereoMode(), px::StereoMode::Mono);
    EXPECT_TRUE(screens.pass(i)->GetLastRenderValid());
    ASSERT_FALSE(first[static_cast<std::size_t>(i)].isNull());
    first[static_cast<std::size_t>(i)].save(
      outputDir() + QString("/screen-window-%1.png").arg(QString::fromStdString(name)));
    for (int j = 0; j < i; ++j)
    {
      EXPECT_GT(
        differingPixels(first[static_cast<std::size_t>(i)], first[static_cast<std::size_t>(j)]),
        100)
        << "walls " << i << " and " << j << " show the same image";
    }
  }
  // The front wall's window shows what the main view shows for the front wall: same pass
  // state (screen, head, navigation) and the same scene, so the same ball pixel.
  double origin[3], direction[3], mainOrigin[3], mainDirection[3];
  const std::size_t front = 0;
  panel->setScreen(static_cast<int>(front));
  frames();
  ASSERT_TRUE(screens.pass(0)->GetPickRay(0.3, 0.6, origin, direction));
  ASSERT_TRUE(window->viewerCentred().pass()->GetPickRay(0.3, 0.6, mainOrigin, mainDirection));
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(origin[k], mainOrigin[k], 1e-12);
    EXPECT_NEAR(direction[k], mainDirection[k], 1e-12);
  }
  EXPECT_TRUE(window->viewerCentred().navigation().isApprox(navigation, 1e-12));

  // The head moves: every wall's image changes. A scene edit reaches the windows too.
  panel->setHead(head(-0.4, 1.5, -0.2));
  const std::vector<QImage> moved = frames();
  for (int i = 0; i < screens.count(); ++i)
  {
    EXPECT_GT(
      differingPixels(moved[static_cast<std::size_t>(i)], first[static_cast<std::size_t>(i)]), 20)
      << "wall " << i << " did not follow the head";
  }
  const px::Scene& scene = window->document().scene();
  px::NodeId ball = px::NoNode;
  for (px::NodeId id : scene.depthFirst())
  {
    if (scene.at(id).Name == "Ball")
    {
      ball = id;
    }
  }
  ASSERT_NE(ball, px::NoNode);
  window->document().setVisible(ball, false);
  const std::vector<QImage> hidden = frames();
  long long changed = 0;
  for (int i = 0; i < screens.count(); ++i)
  {
    changed +=
      differingPixels(hidden[static_cast<std::size_t>(i)], moved[static_cast<std::size_t>(i)]);
  }
  EXPECT_GT(changed, 100) << "hiding the ball did not reach the screen windows";

  // Another configuration: as many windows as screens.
  ASSERT_TRUE(panel->chooseConfiguration("workbench"));
  frames();
  EXPECT_EQ(screens.count(), static_cast<int>(panel->settings().Display.Screens.size()));
  // Closing one window closes the set and unchecks the action.
  screens.window(0)->close();
  settle();
  EXPECT_FALSE(screens.isOpen());
  EXPECT_FALSE(action->isChecked());
  // Reopened, then viewer-centred mode off: closed again.
  action->trigger();
  ASSERT_TRUE(screens.isOpen());
  window->setViewerCentred(false);
  frame(*window);
  settle();
  EXPECT_FALSE(screens.isOpen());
}

// The Room view shows every screen of every bundled configuration, the head and the frusta,
// and follows the head live.
TEST(RoomView, ShowsEveryScreen)
{
  auto window = wideDemoWindow();
  pg::DisplayPanel* panel = window->displayPanel();
  pg::RoomView& room = window->roomView();
  for (const char* name : { "monitor", "workbench", "cave4", "cave5" })
  {
    SCOPED_TRACE(name);
    ASSERT_TRUE(panel->chooseConfiguration(name));
    const px::DisplayConfiguration& display = panel->settings().Display;
    const QImage all = roomFrame(*window);
    ASSERT_FALSE(all.isNull());
    ASSERT_EQ(room.screenCount(), static_cast<int>(display.Screens.size()));
    for (int i = 0; i < room.screenCount(); ++i)
    {
      EXPECT_EQ(room.screenLabel(i), display.Screens[static_cast<std::size_t>(i)].Name);
      vtkActor* quad = room.screenActor(i);
      ASSERT_NE(quad, nullptr);
      quad->VisibilityOff();
      const QImage without = room.view().grabFrame();
      quad->VisibilityOn();
      EXPECT_GT(differingPixels(all, without, 6), 30)
        << "screen " << display.Screens[static_cast<std::size_t>(i)].Name << " is not drawn";
    }
    all.save(outputDir() + QString("/room-%1.png").arg(name));
  }

  // The frusta run from the eyes to the main view's screen corners, and follow the head.
  ASSERT_TRUE(panel->chooseConfiguration("cave4"));
  panel->setScreen(3); // floor
  panel->setHead(head(0.3, 1.7, 0.2, 20.0, -30.0, 0.0));
  const QImage before = roomFrame(*window);
  const pg::ViewerSettings& s = panel->settings();
  for (int eye = 0; eye < 2; ++eye)
  {
    vtkPolyData* lines = room.frustumLines(eye);
    ASSERT_EQ(lines->GetNumberOfPoints(), 8);
    const px::Vec3 e = s.Head.eye(eye == 0 ? px::Eye::Left : px::Eye::Right, s.Ipd);
    double p[3];
    lines->GetPoint(0, p);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(p[k], e[k], 1e-6); // VTK keeps points in float
    }
    lines->GetPoint(1, p);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(p[k], s.Display.Screens[3].LowerLeft[k], 1e-6);
    }
  }
  panel->setHead(head(-0.6, 1.2, 0.8));
  const QImage after = roomFrame(*window);
  EXPECT_GT(differingPixels(before, after, 6), 50);
  double p[3];
  room.frustumLines(0)->GetPoint(0, p);
  EXPECT_NEAR(p[0], -0.6 - 0.032, 1e-6);
  window->grab().save(outputDir() + "/main-window-display.png");
}

// Quad-buffer without a stereo-capable view: said in the status bar and the log, and the
// anaglyph fallback is what the pass renders. The view can be swapped to a
// QVTKOpenGLStereoWidget and back.
TEST(DisplayPanel, QuadBufferReportsFallback)
{
  auto window = wideDemoWindow();
  pg::DisplayPanel* panel = window->displayPanel();
  window->setViewerCentred(true);
  panel->setStereoMode(px::StereoMode::QuadBuffer);
  const QString status = window->statusBar()->currentMessage();
  EXPECT_TRUE(status.contains("Quad-buffer")) << status.toStdString();
  EXPECT_TRUE(status.contains("anaglyph")) << status.toStdString();
  EXPECT_TRUE(window->logPanel()->plainText().contains("Quad-buffer stereo needs"));
  EXPECT_EQ(window->viewerCentred().expectedMode(px::StereoMode::QuadBuffer),
    px::StereoMode::AnaglyphRedCyan);
  const QImage fallback = frame(*window);
  EXPECT_EQ(window->viewerCentred().pass()->GetEffectiveMode(), px::StereoMode::AnaglyphRedCyan);
  settle();
  EXPECT_TRUE(panel->report().contains("fallback")) << panel->report().toStdString();
  EXPECT_FALSE(window->isStereoView()) << "Xvfb has no stereo visual; nothing to swap to";

  // The stereo widget, forced: same scene, still viewer-centred, still the fallback here.
  ASSERT_TRUE(window->setStereoView(true));
  EXPECT_TRUE(window->isStereoView());
  EXPECT_TRUE(window->isViewerCentred());
  settle();
  const QImage stereo = frame(*window);
  ASSERT_FALSE(stereo.isNull());
  stereo.save(outputDir() + "/display-stereo-widget.png");
  fallback.save(outputDir() + "/display-quad-fallback.png");
  EXPECT_EQ(window->view().renderer()->GetPass(), window->viewerCentred().pass());
  EXPECT_EQ(window->viewerCentred().pass()->GetEffectiveMode(), px::StereoMode::AnaglyphRedCyan);
  EXPECT_GT(redGreenPixels(stereo), 200);
  EXPECT_EQ(
    window->sceneRenderer().actor(findNode(window->document().scene(), "Spot")) != nullptr, true);
  ASSERT_TRUE(window->setStereoView(false));
  EXPECT_FALSE(window->isStereoView());
  settle();
  const QImage back = frame(*window);
  back.save(outputDir() + "/display-back-native.png");
  EXPECT_LT(differingPixels(back, fallback), back.width() * back.height() / 100);
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
}

// Invalid configuration and trajectory files: one error naming the file and the reason; the
// panel, the document and the app carry on.
TEST(DisplayPanel, InvalidFilesReported)
{
  auto window = wideDemoWindow();
  pg::DisplayPanel* panel = window->displayPanel();
  window->setViewerCentred(true);
  const std::size_t undoBefore = window->document().undoCount();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  struct Bad
  {
    const char* Name;
    QByteArray Bytes;
    const char* Reason;
  };
  const Bad configurations[] = {
    { "skewed.json",
      R"({"name": "Skewed", "screens": [{"name": "s", "lower_left": [0,0,0],
         "lower_right": [1,0,0], "upper_left": [0.2,1,0]}]})",
      "rectangular" },
    { "broken.json", "{ \"name\": \"Broken\", \"screens\": [ ", "JSON" },
    { "typo.json", R"({"name": "Typo", "screenz": []})", "/screenz" },
  };
  pg::UserPrompts::clearRecordedErrors();
  for (const Bad& bad : configurations)
  {
    SCOPED_TRACE(bad.Name);
    window->clearErrors();
    const QString path = writeFile(dir, bad.Name, bad.Bytes);
    EXPECT_FALSE(panel->openConfigurationFile(path));
    ASSERT_EQ(window->errors().size(), 1);
    const QString error = window->errors().first();
    EXPECT_TRUE(error.contains(bad.Name)) << error.toStdString();
    EXPECT_TRUE(error.contains(bad.Reason, Qt::CaseInsensitive)) << error.toStdString();
    EXPECT_TRUE(pg::UserPrompts::recordedErrors().contains(error));
    EXPECT_TRUE(window->logPanel()->plainText().contains(bad.Name));
    EXPECT_EQ(panel->settings().Display.Name, "Desktop monitor");
    EXPECT_EQ(panel->configurationCombo()->currentData().toStringList().value(1), "monitor");
  }
  window->clearErrors();
  EXPECT_FALSE(panel->openConfigurationFile(dir.filePath("missing.json")));
  ASSERT_EQ(window->errors().size(), 1);
  EXPECT_TRUE(window->errors().first().contains("missing.json"));

  const Bad trajectories[] = {
    { "header.csv", "time,x,y,z\n0,0,0,0.6\n1,0,0,0.7\n", "line 1" },
    { "short.csv", "t,x,y,z\n0,0,0,0.6\n1,0,0\n", "line 3: expected 4 values" },
    { "backwards.csv", "t,x,y,z\n1,0,0,0.6\n0.5,0,0,0.7\n", "line 3: t must increase" },
    { "word.csv", "t,x,y,z,yaw,pitch,roll\n0,0,0,0.6,0,0,0\n1,0,zero,0.6,0,0,0\n", "line 3" },
    { "single.csv", "t,x,y,z\n0,0,0,0.6\n", "at least two samples" },
  };
  for (const Bad& bad : trajectories)
  {
    SCOPED_TRACE(bad.Name);
    window->clearErrors();
    EXPECT_FALSE(panel->playTrajectory(writeFile(dir, bad.Name, bad.Bytes)));
    ASSERT_EQ(window->errors().size(), 1);
    const QString error = window->errors().first();
    EXPECT_TRUE(error.contains(bad.Name)) << error.toStdString();
    EXPECT_TRUE(error.contains(bad.Reason)) << error.toStdString();
    EXPECT_FALSE(panel->isPlaying());
  }
  window->clearErrors();
  EXPECT_FALSE(panel->playTrajectory(dir.filePath("nowhere.csv")));
  ASSERT_EQ(window->errors().size(), 1);
  EXPECT_TRUE(window->errors().first().contains("nowhere.csv"));

  EXPECT_TRUE(window->isVisible());
  EXPECT_TRUE(window->isViewerCentred());
  EXPECT_EQ(window->document().undoCount(), undoBefore);
  EXPECT_FALSE(frame(*window).isNull());
}

// A valid trajectory animates the head of the views (not the scene's), and Stop or its end
// brings the scene's head back.
TEST(DisplayPanel, PlaysHeadTrajectory)
{
  auto window = wideDemoWindow();
  pg::DisplayPanel* panel = window->displayPanel();
  window->setViewerCentred(true);
  panel->setHead(head(0.0, 0.0, 0.6));
  const std::size_t undo = window->document().undoCount();
  const std::string storedHead = window->document().scene().Extensions.at("head_pose");
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString csv = writeFile(dir,
    "walk.csv",
    "# a sideways step and a nod\nt,x,y,z,yaw,pitch,roll\n0,0,0,0.6,0,0,0\n"
    "1.0,0.2,0,0.6,10,0,0\n\n2.0,0.2,0.1,0.5,10,-20,0\n");
  const QImage start = frame(*window);
  ASSERT_TRUE(panel->playTrajectory(csv)) << window->errors().join("\n").toStdString();
  EXPECT_TRUE(panel->isPlaying());
  EXPECT_TRUE(panel->stopButton()->isEnabled());
  EXPECT_FALSE(panel->headBox(0)->isEnabled());
  panel->showTrajectoryAt(1.5);
  const px::HeadPose& h = panel->settings().Head;
  EXPECT_NEAR(h.Position[0], 0.2, 1e-12);
  EXPECT_NEAR(h.Position[1], 0.05, 1e-12);
  EXPECT_NEAR(h.Position[2], 0.55, 1e-12);
  EXPECT_NEAR(h.Pitch, -10.0, 1e-12);
  EXPECT_NEAR(panel->headBox(0)->value(), 0.2, 1e-9);
  const QImage middle = frame(*window);
  EXPECT_GT(differingPixels(start, middle), 200);
  EXPECT_EQ(window->document().undoCount(), undo) << "playback must not edit the scene";
  EXPECT_EQ(window->document().scene().Extensions.at("head_pose"), storedHead);
  panel->stopButton()->click();
  EXPECT_FALSE(panel->isPlaying());
  EXPECT_NEAR(panel->settings().Head.Position[0], 0.0, 1e-12);
  EXPECT_TRUE(panel->headBox(0)->isEnabled());

  // The timer: a short trajectory runs to its end by itself.
  // One second, so that even a loaded machine (slow frames) shows intermediate poses.
  const QString quick = writeFile(dir, "quick.csv", "t,x,y,z\n0,0,0,0.6\n1.0,0.1,0,0.6\n");
  QSignalSpy finished(panel, &pg::DisplayPanel::trajectoryFinished);
  QSignalSpy changed(panel, &pg::DisplayPanel::settingsChanged);
  ASSERT_TRUE(panel->playTrajectory(quick));
  EXPECT_TRUE(QTest::qWaitFor([&]() { return !panel->isPlaying(); }, 20000));
  EXPECT_EQ(finished.count(), 1);
  // The start pose, at least one pose in between, and the restored pose at the end.
  EXPECT_GE(changed.count(), 3) << "the timer did not animate the head";
  EXPECT_NEAR(panel->settings().Head.Position[0], 0.0, 1e-12);
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
}

// A scene with display and head_pose sections restores the panel and turns the mode on;
// saving writes them back (and a configuration file path stays found from a new folder).
TEST(DisplayPanel, SceneRoundTrip)
{
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString source = writeFile(dir,
    "viewer.parallax.json",
    greyScene(R"({ "configuration": "workbench", "stereo": "row-interlaced" })",
      R"({ "position": [0.1, 1.65, 1.55], "pitch": -35.0, "yaw": 5 })"));
  auto window = openScene(source);
  ASSERT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
  pg::DisplayPanel* panel = window->displayPanel();
  EXPECT_TRUE(window->isViewerCentred());
  EXPECT_TRUE(window->action("actionViewerCentred")->isChecked());
  EXPECT_TRUE(panel->viewerCentredCheck()->isChecked());
  EXPECT_EQ(panel->configurationCombo()->currentData().toStringList(),
    (QStringList{ "bundled", "workbench" }));
  EXPECT_EQ(panel->stereoCombo()->currentText(), "row-interlaced");
  EXPECT_NEAR(panel->headBox(0)->value(), 0.1, 1e-9);
  EXPECT_NEAR(panel->headBox(1)->value(), 1.65, 1e-9);
  EXPECT_NEAR(panel->headBox(2)->value(), 1.55, 1e-9);
  EXPECT_NEAR(panel->headBox(3)->value(), 5.0, 1e-9);
  EXPECT_NEAR(panel->headBox(4)->value(), -35.0, 1e-9);
  EXPECT_EQ(window->viewerCentred().pass()->GetStereoMode(), px::StereoMode::RowInterlaced);
  EXPECT_FALSE(window->document().isModified());
  EXPECT_FALSE(frame(*window).isNull());

  const QString saved = dir.filePath("copy.parallax.json");
  ASSERT_TRUE(window->saveTo(saved)) << window->errors().join("\n").toStdString();
  QJsonObject root = readJson(saved);
  EXPECT_EQ(root["display"].toObject()["configuration"].toString(), "workbench");
  EXPECT_EQ(root["display"].toObject()["stereo"].toString(), "row-interlaced");
  QJsonObject h = root["head_pose"].toObject();
  EXPECT_EQ(h["position"].toArray(), (QJsonArray{ 0.1, 1.65, 1.55 }));
  EXPECT_DOUBLE_EQ(h["pitch"].toDouble(), -35.0);
  EXPECT_DOUBLE_EQ(h["yaw"].toDouble(), 5.0);
  EXPECT_DOUBLE_EQ(h["roll"].toDouble(), 0.0);

  // Edits are undoable steps and are saved.
  panel->setHead(head(-0.2, 1.6, 1.4, 0.0, -30.0, 2.0));
  EXPECT_EQ(window->document().undoText(), "Move head");
  panel->setStereoMode(px::StereoMode::AnaglyphRedCyan);
  EXPECT_EQ(window->document().undoText(), "Change stereo mode");
  EXPECT_TRUE(window->document().isModified());
  ASSERT_TRUE(window->saveTo(saved));
  root = readJson(saved);
  EXPECT_EQ(root["display"].toObject()["stereo"].toString(), "anaglyph");
  h = root["head_pose"].toObject();
  EXPECT_EQ(h["position"].toArray(), (QJsonArray{ -0.2, 1.6, 1.4 }));
  EXPECT_DOUBLE_EQ(h["roll"].toDouble(), 2.0);
  window->action("actionUndo")->trigger();
  EXPECT_EQ(panel->stereoCombo()->currentText(), "row-interlaced");
  window->action("actionUndo")->trigger();
  EXPECT_NEAR(panel->settings().Head.Position[0], 0.1, 1e-12);

  // Reopened in another window: the same set-up.
  auto again = openScene(saved);
  ASSERT_TRUE(again->errors().isEmpty()) << again->errors().join("\n").toStdString();
  EXPECT_TRUE(again->isViewerCentred());
  EXPECT_EQ(again->displayPanel()->settings().Mode, px::StereoMode::AnaglyphRedCyan);
  EXPECT_NEAR(again->displayPanel()->settings().Head.Position[0], -0.2, 1e-12);

  // A configuration file next to the scene, saved into another folder: the path follows.
  QDir(dir.path()).mkpath("a");
  QDir(dir.path()).mkpath("b");
  writeFile(dir,
    "a/desk.json",
    R"({"name": "Desk", "ipd": 0.06, "screens": [{"name": "panel", "lower_left": [-0.3,0,0],
        "lower_right": [0.3,0,0], "upper_left": [-0.3,0.4,0]}]})");
  const QString inA = writeFile(dir,
    "a/desk.parallax.json",
    greyScene(R"({ "configuration": "desk.json", "stereo": "mono" })", nullptr));
  auto desk = openScene(inA);
  ASSERT_TRUE(desk->errors().isEmpty()) << desk->errors().join("\n").toStdString();
  EXPECT_TRUE(desk->isViewerCentred());
  EXPECT_EQ(desk->displayPanel()->settings().Display.Name, "Desk");
  EXPECT_DOUBLE_EQ(desk->displayPanel()->settings().Ipd, 0.06);
  // No head_pose section: 0.6 m in front of the screen's centre.
  EXPECT_NEAR(desk->displayPanel()->settings().Head.Position[1], 0.2, 1e-12);
  EXPECT_NEAR(desk->displayPanel()->settings().Head.Position[2], 0.6, 1e-12);
  const QString inB = dir.filePath("b/desk.parallax.json");
  ASSERT_TRUE(desk->saveTo(inB));
  EXPECT_EQ(readJson(inB)["display"].toObject()["configuration"].toString(), "../a/desk.json");
  auto fromB = openScene(inB);
  EXPECT_TRUE(fromB->errors().isEmpty()) << fromB->errors().join("\n").toStdString();
  EXPECT_EQ(fromB->displayPanel()->settings().Display.Name, "Desk");

  // A scene whose display section cannot be used: reported with the scene's name, the mode
  // stays off, the rest of the scene opens.
  const QString bad = writeFile(
    dir, "bad-display.parallax.json", greyScene(R"({ "configuration": "holodeck" })", nullptr));
  auto broken = openScene(bad);
  ASSERT_EQ(broken->errors().size(), 1);
  EXPECT_TRUE(broken->errors().first().contains("bad-display.parallax.json"))
    << broken->errors().first().toStdString();
  EXPECT_TRUE(broken->errors().first().contains("holodeck"));
  EXPECT_FALSE(broken->isViewerCentred());
  EXPECT_EQ(broken->document().scene().size(), 2u);
  EXPECT_FALSE(frame(*broken).isNull());
}

// Frame times of the main view (not a pass/fail test; label "timing"): normal, viewer-centred
// mono and anaglyph on the demo scene, 30 frames each, medians printed.
TEST(Timing, ViewerCentredFrameTimes)
{
  pg::MainWindow::Options options;
  options.UseSettings = false;
  auto window = std::make_unique<pg::MainWindow>(options); // its default size
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get(), 10000));
  window->openStartupFiles({});
  ASSERT_TRUE(window->waitUntilIdle());
  settle();
  vtkRenderWindow* rw = window->view().renderWindow();
  // 30 frames; the median (of a sorted copy) in milliseconds.
  auto measure = [&](std::vector<double>& all)
  {
    for (int i = 0; i < 3; ++i)
    {
      rw->Render();
    }
    rw->WaitForCompletion();
    std::vector<double> ms;
    for (int i = 0; i < 30; ++i)
    {
      const auto t0 = std::chrono::steady_clock::now();
      rw->Render();
      rw->WaitForCompletion();
      ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    all.insert(all.end(), ms.begin(), ms.end());
    std::sort(ms.begin(), ms.end());
    return (ms[14] + ms[15]) / 2.0;
  };
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
  };
  auto viewport = [&]()
  {
    const int* size = rw->GetSize();
    const double* vp = window->view().renderer()->GetViewport();
    return QString("%1x%2")
      .arg(std::lround((vp[2] - vp[0]) * size[0]))
      .arg(std::lround((vp[3] - vp[1]) * size[1]))
      .toStdString();
  };
  std::vector<double> normal, mono, anaglyph;
  const double n = measure(normal);
  std::printf("frame-ms normal   round 0: %.2f (viewport %s)\n", n, viewport().c_str());
  window->setViewerCentred(true);
  pg::DisplayPanel* panel = window->displayPanel();
  // Alternating rounds, so that load on the machine hits both modes alike.
  for (int round = 1; round <= 3; ++round)
  {
    panel->setStereoMode(px::StereoMode::Mono);
    settle();
    const double m = measure(mono);
    panel->setStereoMode(px::StereoMode::AnaglyphRedCyan);
    settle();
    const double a = measure(anaglyph);
    std::printf("frame-ms round %d: mono %.2f, anaglyph %.2f (viewport %s)\n",
      round,
      m,
      a,
      viewport().c_str());
  }
  std::printf("frame-ms median of all frames: normal %.2f (30), mono %.2f (90), anaglyph %.2f "
              "(90); window %dx%d\n",
    median(normal),
    median(mono),
    median(anaglyph),
    rw->GetSize()[0],
    rw->GetSize()[1]);
  EXPECT_EQ(window->viewerCentred().pass()->GetEffectiveMode(), px::StereoMode::AnaglyphRedCyan);
}
