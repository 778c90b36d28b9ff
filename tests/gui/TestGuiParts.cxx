// SPDX-License-Identifier: GPL-3.0-or-later
// The rest of the shell: menus, tree drag and drop, picking, navigation, settings, options.

#include "pxGuiTestUtilities.h"

#include "pxAboutDialog.h"
#include "pxCommandLineOptions.h"
#include "pxGeometryCache.h"
#include "pxGuiReporter.h"
#include "pxLogPanel.h"
#include "pxMainWindow.h"
#include "pxProceduralSources.h"
#include "pxPropertiesPanel.h"
#include "pxRecentFiles.h"
#include "pxRenderView.h"
#include "pxResources.h"
#include "pxSceneFile.h"
#include "pxSceneLoader.h"
#include "pxSceneTreeModel.h"
#include "pxSceneTreeView.h"
#include "pxSelectionHighlight.h"
#include "pxShortcutsDialog.h"

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QDropEvent>
#include <QFileInfo>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleFlight.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObject.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

namespace px = parallax;
namespace pg = parallax::gui;
using namespace parallax::gui::test;

// Edit > Add creates every procedural source; Delete and undo.
TEST(MainWindow, AddSourcesDeleteAndNew)
{
  auto window = makeWindow();
  ASSERT_TRUE(window->newScene());
  EXPECT_TRUE(window->document().scene().empty());
  for (const auto& source : px::ProceduralSources::all())
  {
    QAction* add = window->action(QString::fromStdString("actionAdd_" + source.Name));
    ASSERT_NE(add, nullptr) << source.Name;
    add->trigger();
  }
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
  const px::Scene& scene = window->document().scene();
  ASSERT_EQ(scene.size(), px::ProceduralSources::all().size());
  for (px::NodeId id : scene.depthFirst())
  {
    EXPECT_NE(window->sceneRenderer().actor(id), nullptr) << scene.at(id).Name;
  }
  // A second sphere gets a name of its own.
  window->selectNode(px::NoNode);
  const px::NodeId second = window->addSource("sphere");
  EXPECT_EQ(scene.at(second).Name, "sphere 2");

  window->selectNode(second);
  window->action("actionDelete")->trigger();
  EXPECT_EQ(scene.find(second), nullptr);
  EXPECT_EQ(window->selectedNode(), px::NoNode);
  EXPECT_FALSE(window->action("actionDelete")->isEnabled());
  window->action("actionUndo")->trigger();
  ASSERT_NE(scene.find(second), nullptr);
  EXPECT_NE(window->sceneRenderer().actor(second), nullptr);

  // Add Group puts new nodes under the selected group.
  const px::NodeId group = window->addGroup();
  window->selectNode(group);
  const px::NodeId child = window->addSource("cone");
  EXPECT_EQ(scene.at(child).Parent, group);

  const QImage image = frame(*window);
  EXPECT_GT(differingPixels(image, backgroundFrame(*window)), image.width() * image.height() / 50);

  // New (unsaved changes are discarded without asking in non-interactive mode).
  EXPECT_TRUE(window->document().isModified());
  window->action("actionNew")->trigger();
  EXPECT_TRUE(window->document().scene().empty());
  EXPECT_FALSE(window->document().isModified());
  EXPECT_FALSE(window->action("actionUndo")->isEnabled());
}

// Reparenting in the tree (what a drop does), cycles refused, undo.
TEST(MainWindow, TreeReparentAndDrop)
{
  auto window = makeDemoWindow();
  px::SceneDocument& doc = window->document();
  pg::SceneTreeModel* model = window->sceneModel();
  const px::NodeId moon = findNode(doc.scene(), "Moon");
  const px::NodeId planet = findNode(doc.scene(), "Planet");
  const px::NodeId orbit = findNode(doc.scene(), "Orbit");
  ASSERT_NE(moon, px::NoNode);
  ASSERT_EQ(doc.scene().at(moon).Parent, planet);
  const px::Transform world = doc.scene().worldTransform(moon);

  // The tree shows the hierarchy.
  const QModelIndex moonIndex = model->indexOf(moon);
  ASSERT_TRUE(moonIndex.isValid());
  EXPECT_EQ(model->nodeId(moonIndex.parent()), planet);
  EXPECT_EQ(model->data(moonIndex).toString(), "Moon");
  EXPECT_EQ(
    model->data(model->indexOf(moon, pg::SceneTreeModel::ObjectColumn)).toString(), "sphere");

  // Drop Moon on the empty area: it becomes a top-level node (the drop is applied just after).
  std::unique_ptr<QMimeData> mime(model->mimeData({ moonIndex }));
  ASSERT_NE(mime, nullptr);
  ASSERT_TRUE(model->canDropMimeData(mime.get(), Qt::MoveAction, -1, 0, QModelIndex()));
  ASSERT_TRUE(model->dropMimeData(mime.get(), Qt::MoveAction, -1, 0, QModelIndex()));
  QApplication::processEvents();
  EXPECT_EQ(doc.scene().at(moon).Parent, px::NoNode);
  EXPECT_EQ(doc.scene().roots().back(), moon);
  EXPECT_EQ(doc.undoText(), "Move Moon");
  EXPECT_FALSE(model->indexOf(moon).parent().isValid());
  // Its actor follows the new world transform.
  EXPECT_FALSE(doc.scene().worldTransform(moon).isApprox(world, 1e-9));
  doc.undo();
  EXPECT_EQ(doc.scene().at(moon).Parent, planet);
  EXPECT_TRUE(doc.scene().worldTransform(moon).isApprox(world, 1e-12));

  // Orbit under its own grandchild: refused by canDrop, and by moveNode with a reason.
  std::unique_ptr<QMimeData> orbitMime(model->mimeData({ model->indexOf(orbit) }));
  EXPECT_FALSE(
    model->canDropMimeData(orbitMime.get(), Qt::MoveAction, -1, 0, model->indexOf(moon)));
  QString why;
  EXPECT_FALSE(model->moveNode(orbit, moon, -1, &why));
  EXPECT_FALSE(why.isEmpty());
  EXPECT_EQ(doc.scene().at(orbit).Parent, findNode(doc.scene(), "Orrery"));

  // Reorder among siblings: move the first root to the end.
  const px::NodeId first = doc.scene().roots().front();
  ASSERT_TRUE(model->moveNode(first, px::NoNode, static_cast<int>(doc.scene().roots().size())));
  EXPECT_EQ(doc.scene().roots().back(), first);

  // Renaming through the tree.
  ASSERT_TRUE(model->setData(model->indexOf(moon), "Luna", Qt::EditRole));
  EXPECT_EQ(doc.scene().at(moon).Name, "Luna");
  EXPECT_FALSE(model->setData(model->indexOf(moon), "   ", Qt::EditRole));
}

// Dropping files on the window opens them; files dropped on the tree too.
TEST(MainWindow, DropFilesOnWindow)
{
  auto window = makeDemoWindow();
  const std::size_t before = window->document().scene().size();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString a = dir.filePath("a.vtp");
  const QString b = dir.filePath("b.vtp");
  writeSphere(a, { 0, 0, 0 }, 0.3);
  writeSphere(b, { 1, 0, 0 }, 0.2);

  QMimeData mime;
  mime.setUrls({ QUrl::fromLocalFile(a) });
  const QPoint centre = window->rect().center();
  QDragEnterEvent enter(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(window.get(), &drop);
  QApplication::processEvents();
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_EQ(window->document().scene().size(), before + 1);

  QMimeData treeMime;
  treeMime.setUrls({ QUrl::fromLocalFile(b) });
  ASSERT_TRUE(window->sceneModel()->dropMimeData(&treeMime, Qt::CopyAction, -1, 0, QModelIndex()));
  QApplication::processEvents();
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_EQ(window->document().scene().size(), before + 2);
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
}

// Clicking an object in the 3D view selects its node; clicking the background clears it.
TEST(MainWindow, ClickSelectsNode)
{
  auto window = makeWindow();
  ASSERT_TRUE(window->newScene());
  const px::NodeId sphere = window->addSource("sphere");
  window->selectNode(px::NoNode);
  window->resetView(px::CameraPreset::Front);
  frame(*window);

  QWidget* widget = window->view().widget();
  const QPoint centre(widget->width() / 2, widget->height() / 2);
  QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, centre);
  QApplication::processEvents();
  EXPECT_EQ(window->selectedNode(), sphere);
  EXPECT_TRUE(window->highlight().isShown());

  QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, QPoint(3, 3));
  QApplication::processEvents();
  EXPECT_EQ(window->selectedNode(), px::NoNode);
  EXPECT_FALSE(window->highlight().isShown());
}

// View menu: camera presets, reset view, navigation modes (remembered in the settings).
TEST(MainWindow, ViewMenu)
{
  auto window = makeDemoWindow();
  vtkCamera* camera = window->view().renderer()->GetActiveCamera();
  window->action("actionViewTop")->trigger();
  double d[3];
  camera->GetDirectionOfProjection(d);
  EXPECT_NEAR(d[1], -1.0, 1e-6) << "Top looks down -Y";
  window->action("actionViewFront")->trigger();
  camera->GetDirectionOfProjection(d);
  EXPECT_NEAR(d[2], -1.0, 1e-6) << "Front looks down -Z";
  const QImage front = frame(*window);
  window->action("actionViewIsometric")->trigger();
  EXPECT_GT(differingPixels(front, frame(*window)), 1000);
  window->action("actionResetView")->trigger();
  EXPECT_FALSE(frame(*window).isNull());

  window->action("actionFly")->trigger();
  EXPECT_EQ(window->navigationMode(), pg::ViewNavigation::Mode::Fly);
  EXPECT_TRUE(
    vtkInteractorStyleFlight::SafeDownCast(window->view().interactor()->GetInteractorStyle()));
  EXPECT_EQ(QSettings("Parallax", "Parallax").value("navigation/mode").toString(), "fly");
  window->action("actionTrackball")->trigger();
  EXPECT_TRUE(vtkInteractorStyleTrackballCamera::SafeDownCast(
    window->view().interactor()->GetInteractorStyle()));

  // Panels can be hidden and shown.
  QAction* log = window->action("actionToggleLogDock");
  ASSERT_NE(log, nullptr);
  log->trigger();
  EXPECT_FALSE(window->logPanel()->isVisible());
  log->trigger();
  EXPECT_TRUE(window->logPanel()->isVisible());

  // VTK's keys that would bypass the undo stack are swallowed ('w' = all wireframe).
  vtkRenderWindowInteractor* iren = window->view().interactor();
  iren->SetKeyCode('w');
  iren->InvokeEvent(vtkCommand::CharEvent);
  const px::NodeId spot = findNode(window->document().scene(), "Spot");
  EXPECT_EQ(window->sceneRenderer().actor(spot)->GetProperty()->GetRepresentation(), VTK_SURFACE);

  // Export Screenshot writes the view.
  QTemporaryDir dir;
  const QString png = dir.filePath("shot.png");
  ASSERT_TRUE(window->exportScreenshot(png));
  QImage written(png);
  EXPECT_EQ(written.size(), window->view().widget()->size() * window->devicePixelRatioF());
}

// VTK's warnings and errors reach the log panel through vtkPxOutputWindow.
TEST(MainWindow, VtkMessagesReachLog)
{
  auto window = makeWindow();
  vtkGenericWarningMacro("probe warning for the log panel");
  QApplication::processEvents();
  EXPECT_TRUE(window->logPanel()->plainText().contains("probe warning for the log panel"))
    << window->logPanel()->plainText().toStdString();
  EXPECT_TRUE(window->reporter().history().join("\n").contains("warning: VTK:"));
}

// Settings: geometry and dock state survive a close; recent files keep 10, newest first.
TEST(MainWindow, SettingsAndRecentFiles)
{
  {
    QSettings settings("Parallax", "Parallax");
    EXPECT_TRUE(settings.fileName().startsWith(QString::fromLocal8Bit(qgetenv("XDG_CONFIG_HOME"))))
      << "tests must not use the user's settings: " << settings.fileName().toStdString();
  }
  QSize closedSize;
  {
    auto window = makeWindow();
    window->resize(777, 555);
    QApplication::processEvents();
    closedSize = window->size();
    window->close();
  }
  QSettings settings("Parallax", "Parallax");
  EXPECT_FALSE(settings.value("window/geometry").toByteArray().isEmpty());
  EXPECT_FALSE(settings.value("window/state").toByteArray().isEmpty());
  {
    pg::MainWindow restored;
    EXPECT_EQ(restored.size(), closedSize);
    EXPECT_EQ(closedSize, QSize(777, 555)) << "the window cannot be made that small";
  }

  pg::RecentFiles::clear();
  for (int i = 0; i < 12; ++i)
  {
    pg::RecentFiles::add(QString("/tmp/file%1.ply").arg(i));
  }
  pg::RecentFiles::add("/tmp/file5.ply");
  const QStringList recent = pg::RecentFiles::list();
  ASSERT_EQ(recent.size(), pg::RecentFiles::MaxCount);
  EXPECT_EQ(recent.first(), "/tmp/file5.ply");
  EXPECT_EQ(recent.count("/tmp/file5.ply"), 1);
  EXPECT_FALSE(recent.contains("/tmp/file0.ply"));
  pg::RecentFiles::clear();
  EXPECT_TRUE(pg::RecentFiles::list().isEmpty());
}

// Help menu contents.
TEST(MainWindow, HelpDialogs)
{
  auto window = makeWindow();
  pg::ShortcutsDialog shortcuts(window->menuBar(), window.get());
  const QString rows = shortcuts.rows().join("\n");
  EXPECT_TRUE(rows.contains("Save\tCtrl+S")) << rows.toStdString();
  EXPECT_TRUE(rows.contains("Ctrl+Shift+Z")) << rows.toStdString();
  EXPECT_TRUE(rows.contains("Reset View\tR")) << rows.toStdString();
  EXPECT_TRUE(rows.contains("Fly")) << rows.toStdString();
  const QString credits = pg::AboutDialog::creditsText();
  EXPECT_FALSE(credits.isEmpty());
  EXPECT_FALSE(credits.contains("not available")) << credits.toStdString();
}

// The command line (no window needed).
TEST(CommandLine, Options)
{
  using pg::CommandLineOptions;
  CommandLineOptions o = CommandLineOptions::parse(
    { "parallax-gui", "--screenshot", "x.png", "--size", "640x480", "--timing", "a.ply", "b.vtp" });
  EXPECT_TRUE(o.Error.isEmpty()) << o.Error.toStdString();
  EXPECT_EQ(o.Screenshot, "x.png");
  EXPECT_EQ(o.Size, QSize(640, 480));
  EXPECT_TRUE(o.Timing);
  EXPECT_EQ(o.Files, (QStringList{ "a.ply", "b.vtp" }));
  EXPECT_FALSE(CommandLineOptions::parse({ "parallax-gui", "--size", "big" }).Error.isEmpty());
  EXPECT_FALSE(CommandLineOptions::parse({ "parallax-gui", "--size", "0x10" }).Error.isEmpty());
  EXPECT_FALSE(CommandLineOptions::parse({ "parallax-gui", "--bogus" }).Error.isEmpty());
  EXPECT_FALSE(CommandLineOptions::parse({ "parallax-gui", "--screenshot" }).Error.isEmpty());
  EXPECT_TRUE(CommandLineOptions::parse({ "parallax-gui", "-h" }).Help);
  EXPECT_TRUE(CommandLineOptions::parse({ "parallax-gui", "--version" }).Version);
  EXPECT_TRUE(CommandLineOptions::helpText().contains("--screenshot PNG"));
  EXPECT_TRUE(CommandLineOptions::helpText().contains(".ply"));
}

// A scene whose data file is missing still opens; the error names the node and the file.
TEST(MainWindow, SceneWithMissingObject)
{
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString scene = dir.filePath("partial.parallax.json");
  writeBytes(scene, R"({ "format": "parallax-scene", "version": 1, "name": "Partial",
    "nodes": [ { "name": "Ghost", "object": { "file": "gone.ply" } },
               { "name": "Ball", "object": { "source": "sphere" } } ] })");
  auto window = makeWindow();
  window->openFiles({ scene });
  ASSERT_TRUE(window->waitUntilIdle());
  ASSERT_EQ(window->document().scene().size(), 2u);
  ASSERT_EQ(window->errors().size(), 1) << window->errors().join("\n").toStdString();
  EXPECT_TRUE(window->errors().first().contains("Ghost")) << window->errors().first().toStdString();
  EXPECT_TRUE(window->errors().first().contains("gone.ply"));
  EXPECT_NE(window->sceneRenderer().actor(findNode(window->document().scene(), "Ball")), nullptr);
  EXPECT_TRUE(window->windowTitle().startsWith("Partial")) << window->windowTitle().toStdString();
}

// The loader's worker gives up on a cancelled request without reporting errors.
TEST(SceneLoader, CancelledRequest)
{
  px::GeometryCache cache;
  pg::GuiReporter reporter;
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString sphere = dir.filePath("s.vtp");
  writeSphere(sphere, { 0, 0, 0 }, 1.0);
  pg::LoadRequest request;
  request.What = pg::LoadRequest::Kind::AddData;
  request.Paths = QStringList{ sphere, dir.filePath("missing.ply") };

  reporter.cancel();
  pg::LoadOutcome cancelled = pg::SceneLoader::run(request, cache, reporter);
  EXPECT_TRUE(cancelled.Cancelled);
  EXPECT_TRUE(cancelled.Errors.isEmpty());
  EXPECT_TRUE(cancelled.Files.isEmpty());

  reporter.resetCancel();
  pg::LoadOutcome done = pg::SceneLoader::run(request, cache, reporter);
  EXPECT_FALSE(done.Cancelled);
  EXPECT_EQ(done.Files, QStringList{ QFileInfo(sphere).absoluteFilePath() });
  ASSERT_EQ(done.Errors.size(), 1);
  EXPECT_TRUE(done.Errors.first().contains("missing.ply"));
  EXPECT_TRUE(cache.contains(QFileInfo(sphere).absoluteFilePath().toStdString()));
}

// Closing or destroying the window while files load neither crashes nor hangs.
TEST(MainWindow, CloseWhileLoading)
{
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QStringList files;
  for (int i = 0; i < 4; ++i)
  {
    files << dir.filePath(QString("s%1.vtp").arg(i));
    writeSphere(files.last(), { double(i), 0, 0 }, 0.4);
  }
  {
    auto window = makeWindow();
    window->openFiles(files);
    EXPECT_TRUE(window->isBusy());
    window->close(); // cancels, waits for the worker, then closes
    EXPECT_FALSE(window->isBusy());
    EXPECT_FALSE(window->isVisible());
  }
  {
    auto window = makeWindow();
    window->openFiles(files);
    window->openStartupFiles({});
  } // destroyed with loads queued and running
  auto window = makeWindow();
  window->openFiles(files);
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_EQ(window->document().scene().size(), 4u);
  EXPECT_TRUE(window->newScene());
  EXPECT_TRUE(window->document().scene().empty());
}

// Single-key view shortcuts do not steal keys from text fields; in the view they work.
TEST(MainWindow, ShortcutsAndFocus)
{
  auto window = makeDemoWindow();
  window->resize(1280, 800);
  window->activateWindow(); // window shortcuts only fire in the active window
  ASSERT_TRUE(QTest::qWaitForWindowActive(window.get(), 5000));
  vtkCamera* camera = window->view().renderer()->GetActiveCamera();
  window->selectNode(findNode(window->document().scene(), "Sun"));
  frame(*window);
  window->grab().save(outputDir() + "/main-window-1280.png");
  // At the default size the Properties dock needs no horizontal scroll bar.
  EXPECT_LE(window->propertiesPanel()->minimumSizeHint().width(),
    window->propertiesPanel()->parentWidget()->width());
  QDoubleSpinBox* box = window->propertiesPanel()->translateBox(1);
  box->setFocus();
  QApplication::processEvents();
  double before[3];
  camera->GetPosition(before);
  QTest::keyClick(box, Qt::Key_7); // typed into the field, not "Camera > Top"
  double after[3];
  camera->GetPosition(after);
  EXPECT_DOUBLE_EQ(before[0], after[0]);
  EXPECT_DOUBLE_EQ(before[1], after[1]);
  EXPECT_TRUE(box->text().contains('7')) << box->text().toStdString();

  QWidget* view = window->view().widget();
  view->setFocus();
  QApplication::processEvents();
  QTest::keyClick(view, Qt::Key_7);
  double d[3];
  camera->GetDirectionOfProjection(d);
  EXPECT_NEAR(d[1], -1.0, 1e-6) << "7 in the view is Camera > Top";
  QTest::keyClick(view, Qt::Key_R);
  camera->GetDirectionOfProjection(d);
  EXPECT_GT(std::abs(d[1] + 1.0), 1e-3) << "R resets the view";
}

// The command line's "scene file plus data files": the data is added to that scene.
TEST(MainWindow, StartupSceneAndData)
{
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString extra = dir.filePath("extra.vtp");
  writeSphere(extra, { 0, 3, 0 }, 0.5);
  const QString demo = QString::fromStdString(px::demoScenePath());
  px::Scene reference = px::SceneFile::load(demo.toStdString());

  auto window = makeWindow();
  window->openStartupFiles({ extra, demo });
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
  EXPECT_EQ(window->document().scene().size(), reference.size() + 1);
  EXPECT_NE(findNode(window->document().scene(), "extra.vtp"), px::NoNode);
  EXPECT_EQ(QString::fromStdString(window->document().path()), QFileInfo(demo).absoluteFilePath());

  // Data files alone: a new scene, not modified.
  auto other = makeWindow();
  other->openStartupFiles({ extra });
  ASSERT_TRUE(other->waitUntilIdle());
  EXPECT_EQ(other->document().scene().size(), 1u);
  EXPECT_FALSE(other->document().isModified());
  EXPECT_EQ(other->document().scene().Name, "extra.vtp");
}
