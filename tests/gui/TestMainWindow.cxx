// SPDX-License-Identifier: GPL-3.0-or-later
// The main window driven the way the menus drive it: open, edit, undo, save, errors.

#include "pxGuiTestUtilities.h"

#include "pxLogPanel.h"
#include "pxMainWindow.h"
#include "pxPropertiesPanel.h"
#include "pxRecentFiles.h"
#include "pxRenderView.h"
#include "pxResources.h"
#include "pxSceneFile.h"
#include "pxSceneTreeModel.h"
#include "pxSceneTreeView.h"
#include "pxSelectionHighlight.h"
#include "pxUserPrompts.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLineEdit>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

namespace px = parallax;
namespace pg = parallax::gui;
using namespace parallax::gui::test;

namespace
{
std::vector<std::string> namesAndParents(const px::Scene& scene)
{
  std::vector<std::string> out;
  for (px::NodeId id : scene.depthFirst())
  {
    const px::Node& n = scene.at(id);
    out.push_back(n.Name + " <- " + (n.Parent == px::NoNode ? "" : scene.at(n.Parent).Name));
  }
  return out;
}

QString dataFile(const char* name)
{
#ifdef PARALLAX_TEST_DATA_DIR
  QString path = QString::fromUtf8(PARALLAX_TEST_DATA_DIR) + "/" + name;
  if (QFileInfo::exists(path))
  {
    return path;
  }
#endif
  (void)name;
  return {};
}
} // namespace

// 1. The real main window on the demo scene renders a frame that is not blank.
TEST(MainWindow, DemoSceneRendersNonBlank)
{
  auto window = makeDemoWindow();
  const px::Scene& scene = window->document().scene();
  EXPECT_NE(findNode(scene, "Spot"), px::NoNode);
  EXPECT_FALSE(window->document().isModified());
  EXPECT_FALSE(window->windowTitle().contains('*')) << window->windowTitle().toStdString();
  EXPECT_TRUE(window->windowTitle().contains("demo.parallax.json"))
    << window->windowTitle().toStdString();

  const QImage image = frame(*window);
  ASSERT_FALSE(image.isNull()) << "the 3D view returned no frame";
  ASSERT_GT(image.width(), 100);
  ASSERT_GT(image.height(), 100);
  const QImage background = backgroundFrame(*window);
  const double covered = static_cast<double>(differingPixels(image, background)) /
                         (static_cast<double>(image.width()) * image.height());
  EXPECT_GT(covered, 0.10) << "only " << covered * 100 << "% of the view shows objects";
  EXPECT_GT(distinctColors(image), 500);

  // Kept for people: the whole window and the view.
  window->grab().save(outputDir() + "/main-window-demo.png");
  image.save(outputDir() + "/view-demo.png");
}

// 2. Opening a data file adds a node to the current scene, and the frame changes.
TEST(MainWindow, OpenDataFileAddsNode)
{
  auto window = makeDemoWindow();
  const std::size_t before = window->document().scene().size();
  const QImage first = frame(*window);

  // A sphere between the camera and the focal point, so it is surely in view.
  const px::CameraSpec cam = window->sceneRenderer().currentCamera();
  px::Vec3 center;
  for (int i = 0; i < 3; ++i)
  {
    center[i] = cam.FocalPoint[i] + 0.4 * (cam.Position[i] - cam.FocalPoint[i]);
  }
  const double distance =
    std::sqrt(vtkMath::Distance2BetweenPoints(cam.Position.data(), cam.FocalPoint.data()));
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString sphere = dir.filePath("probe sphere.vtp");
  writeSphere(sphere, center, 0.06 * distance);

  window->openFiles({ sphere });
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
  const px::Scene& scene = window->document().scene();
  ASSERT_EQ(scene.size(), before + 1);
  const px::NodeId added = findNode(scene, "probe sphere.vtp");
  ASSERT_NE(added, px::NoNode);
  EXPECT_EQ(scene.at(added).Object.Type, px::ObjectSpec::Kind::File);
  EXPECT_NE(window->sceneRenderer().actor(added), nullptr);
  EXPECT_EQ(window->selectedNode(), added);
  EXPECT_TRUE(window->highlight().isShown());
  EXPECT_TRUE(window->document().isModified());
  EXPECT_TRUE(window->windowTitle().contains('*'));
  EXPECT_EQ(window->document().undoText(), "Add probe sphere.vtp");

  const QImage second = frame(*window);
  const double changed = static_cast<double>(differingPixels(first, second)) /
                         (static_cast<double>(first.width()) * first.height());
  EXPECT_GT(changed, 0.01) << "the new sphere changed only " << changed * 100 << "% of pixels";

  // A file from the test data, if the checkout has it.
  const QString cube = dataFile("cube1.off");
  if (!cube.isEmpty())
  {
    window->openFiles({ cube });
    ASSERT_TRUE(window->waitUntilIdle());
    EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
    EXPECT_EQ(window->document().scene().size(), before + 2);
  }

  // Undo removes the node and its actor again.
  window->action("actionUndo")->trigger();
  if (!cube.isEmpty())
  {
    window->action("actionUndo")->trigger();
  }
  EXPECT_EQ(window->document().scene().size(), before);
  EXPECT_EQ(window->sceneRenderer().actor(added), nullptr);
}

// 3. A corrupt or missing file: one error naming the file; the window and scene carry on.
TEST(MainWindow, CorruptFileReportsError)
{
  auto window = makeDemoWindow();
  const px::Scene copy = window->document().scene();
  const std::vector<std::string> names = namesAndParents(copy);
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString ply = dir.filePath("broken.ply");
  writeBytes(ply,
    QByteArray("ply\nformat binary_little_endian 1.0\nelement vertex 99999999\n"
               "property float x\nend_header\n") +
      QByteArray(37, '\x7f'));
  const QString vtp = dir.filePath("garbage.vtp");
  writeBytes(vtp, QByteArray("<VTKFile type=\"PolyData\"><<<< this is not XML \x01\x02\x03"));
  const QString missing = dir.filePath("no-such-file.stl");

  pg::UserPrompts::clearRecordedErrors();
  for (const QString& bad : { ply, vtp, missing })
  {
    window->clearErrors();
    window->openFiles({ bad });
    ASSERT_TRUE(window->waitUntilIdle());
    ASSERT_EQ(window->errors().size(), 1) << window->errors().join("\n").toStdString();
    const QString error = window->errors().first();
    EXPECT_TRUE(error.contains(QFileInfo(bad).fileName())) << error.toStdString();
    EXPECT_TRUE(window->logPanel()->plainText().contains(QFileInfo(bad).fileName()));
    EXPECT_TRUE(pg::UserPrompts::recordedErrors().contains(error));
    EXPECT_TRUE(window->isVisible());
    EXPECT_EQ(namesAndParents(window->document().scene()), names);
    EXPECT_FALSE(window->document().isModified());
  }
  // A broken scene file leaves the open document alone too.
  const QString scene = dir.filePath("broken.parallax.json");
  writeBytes(
    scene, "{ \"format\": \"parallax-scene\", \"version\": 1, \"nodes\": [ { \"name\": 7 } ] }");
  window->clearErrors();
  window->openFiles({ scene });
  ASSERT_TRUE(window->waitUntilIdle());
  ASSERT_EQ(window->errors().size(), 1);
  EXPECT_TRUE(window->errors().first().contains("broken.parallax.json"))
    << window->errors().first().toStdString();
  EXPECT_EQ(namesAndParents(window->document().scene()), names);
  EXPECT_FALSE(frame(*window).isNull());
}

// 4. Edits through the properties panel and the tree are undoable; modified flag and title.
TEST(MainWindow, PropertiesEditsUndoRedo)
{
  auto window = makeDemoWindow();
  px::SceneDocument& doc = window->document();
  const px::NodeId sun = findNode(doc.scene(), "Sun");
  ASSERT_NE(sun, px::NoNode);
  window->selectNode(sun);
  pg::PropertiesPanel* panel = window->propertiesPanel();
  ASSERT_EQ(panel->node(), sun);
  EXPECT_TRUE(window->highlight().isShown());
  QApplication::processEvents();
  frame(*window);
  window->grab().save(outputDir() + "/main-window-selected.png");
  const px::Node original = doc.scene().at(sun);
  const std::size_t base = doc.undoCount();
  EXPECT_FALSE(window->windowTitle().contains('*'));

  panel->translateBox(0)->setValue(original.Xform.Translate[0] + 1.25);
  EXPECT_DOUBLE_EQ(doc.scene().at(sun).Xform.Translate[0], original.Xform.Translate[0] + 1.25);
  EXPECT_TRUE(doc.isModified());
  EXPECT_TRUE(window->windowTitle().contains('*')) << window->windowTitle().toStdString();
  EXPECT_EQ(doc.undoText(), "Move Sun");
  EXPECT_TRUE(window->action("actionUndo")->text().contains("Move Sun"));

  // One slider drag is one undo step.
  QSlider* opacity = panel->opacitySlider();
  opacity->setSliderDown(true);
  for (int v : { 90, 75, 60, 40 })
  {
    opacity->setValue(v);
  }
  opacity->setSliderDown(false);
  EXPECT_DOUBLE_EQ(doc.scene().at(sun).Look.Opacity, 0.40);
  EXPECT_EQ(doc.undoCount(), base + 2);
  vtkActor* actor = window->sceneRenderer().actor(sun);
  ASSERT_NE(actor, nullptr);
  EXPECT_DOUBLE_EQ(actor->GetProperty()->GetOpacity(), 0.40);

  panel->setColor(QColor(255, 0, 0));
  EXPECT_EQ(doc.scene().at(sun).Look.Color, (std::array<double, 3>{ 1.0, 0.0, 0.0 }));
  EXPECT_EQ(doc.undoCount(), base + 3); // a separate gesture: not merged into the drag

  const int points =
    panel->representationCombo()->findData(static_cast<int>(px::Representation::Points));
  ASSERT_GE(points, 0);
  panel->representationCombo()->setCurrentIndex(points);
  emit panel->representationCombo()->activated(points);
  EXPECT_EQ(doc.scene().at(sun).Look.Style, px::Representation::Points);

  panel->nameEdit()->setText("Sol");
  emit panel->nameEdit()->editingFinished();
  EXPECT_EQ(doc.scene().at(sun).Name, "Sol");

  pg::SceneTreeModel* model = window->sceneModel();
  ASSERT_TRUE(model->setData(model->indexOf(sun), Qt::Unchecked, Qt::CheckStateRole));
  EXPECT_FALSE(doc.scene().at(sun).Visible);
  EXPECT_FALSE(panel->visibleCheck()->isChecked());
  EXPECT_EQ(window->sceneRenderer().actor(sun)->GetVisibility(), 0);
  EXPECT_EQ(doc.undoCount(), base + 6);

  // Undo everything, checking each value comes back (in the document and in the panel).
  doc.undo();
  EXPECT_TRUE(doc.scene().at(sun).Visible);
  EXPECT_TRUE(panel->visibleCheck()->isChecked());
  window->action("actionUndo")->trigger();
  EXPECT_EQ(doc.scene().at(sun).Name, "Sun");
  EXPECT_EQ(panel->nameEdit()->text(), "Sun");
  doc.undo();
  EXPECT_EQ(doc.scene().at(sun).Look.Style, original.Look.Style);
  doc.undo();
  EXPECT_EQ(doc.scene().at(sun).Look.Color, original.Look.Color);
  doc.undo();
  EXPECT_DOUBLE_EQ(doc.scene().at(sun).Look.Opacity, original.Look.Opacity);
  EXPECT_EQ(opacity->value(), static_cast<int>(std::lround(original.Look.Opacity * 100)));
  doc.undo();
  EXPECT_EQ(doc.scene().at(sun).Xform, original.Xform);
  EXPECT_NEAR(panel->translateBox(0)->value(), original.Xform.Translate[0], 1e-4);
  EXPECT_EQ(doc.undoCount(), base);
  EXPECT_FALSE(doc.isModified());
  EXPECT_FALSE(window->windowTitle().contains('*')) << window->windowTitle().toStdString();
  EXPECT_FALSE(window->action("actionUndo")->isEnabled());

  // Redo all of it.
  for (int i = 0; i < 6; ++i)
  {
    window->action("actionRedo")->trigger();
  }
  EXPECT_DOUBLE_EQ(doc.scene().at(sun).Look.Opacity, 0.40);
  EXPECT_EQ(opacity->value(), 40);
  EXPECT_EQ(doc.scene().at(sun).Name, "Sol");
  EXPECT_FALSE(doc.scene().at(sun).Visible);
  EXPECT_TRUE(doc.isModified());
  EXPECT_TRUE(window->windowTitle().contains('*'));
  EXPECT_FALSE(window->action("actionRedo")->isEnabled())
    << doc.undoCount() - base << " redone, next: " << doc.redoText();
}

// 5. Save (atomically) and open again: the same nodes, transforms and materials.
TEST(MainWindow, SaveAndReopen)
{
  auto window = makeDemoWindow();
  const px::NodeId cube = window->addSource("cube");
  ASSERT_NE(cube, px::NoNode);
  const px::NodeId group = window->addGroup();
  window->sceneModel()->moveNode(cube, group, -1);
  EXPECT_EQ(window->document().scene().at(cube).Parent, group);
  EXPECT_TRUE(window->document().isModified());

  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("saved scene.parallax.json");
  ASSERT_TRUE(window->saveTo(dir.filePath("saved scene"))) // the suffix is added
    << window->errors().join("\n").toStdString();
  EXPECT_TRUE(QFileInfo::exists(path));
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden),
    QStringList{ "saved scene.parallax.json" })
    << "a temporary file was left behind";
  EXPECT_FALSE(window->document().isModified());
  EXPECT_FALSE(window->windowTitle().contains('*'));
  EXPECT_TRUE(window->windowTitle().contains("saved scene.parallax.json"));
  EXPECT_EQ(QString::fromStdString(window->document().path()), QFileInfo(path).absoluteFilePath());

  auto reopened = makeWindow();
  reopened->openFiles({ path });
  ASSERT_TRUE(reopened->waitUntilIdle());
  EXPECT_TRUE(reopened->errors().isEmpty()) << reopened->errors().join("\n").toStdString();
  const px::Scene& a = window->document().scene();
  const px::Scene& b = reopened->document().scene();
  EXPECT_EQ(namesAndParents(b), namesAndParents(a));
  const std::vector<px::NodeId> ia = a.depthFirst();
  const std::vector<px::NodeId> ib = b.depthFirst();
  ASSERT_EQ(ia.size(), ib.size());
  for (std::size_t i = 0; i < ia.size(); ++i)
  {
    const px::Node& na = a.at(ia[i]);
    const px::Node& nb = b.at(ib[i]);
    EXPECT_EQ(nb.Visible, na.Visible) << na.Name;
    EXPECT_TRUE(nb.Xform.local().isApprox(na.Xform.local(), 1e-9)) << na.Name;
    EXPECT_EQ(nb.Look.Style, na.Look.Style) << na.Name;
    EXPECT_NEAR(nb.Look.Opacity, na.Look.Opacity, 1e-9) << na.Name;
    EXPECT_EQ(nb.Object.Type, na.Object.Type) << na.Name;
    if (na.Object.Type == px::ObjectSpec::Kind::File)
    {
      EXPECT_EQ(b.resolvePath(nb.Object.File), a.resolvePath(na.Object.File)) << na.Name;
    }
  }
  EXPECT_FALSE(reopened->document().isModified());
  EXPECT_EQ(pg::RecentFiles::list().value(0), QFileInfo(path).absoluteFilePath());

  // A failed save keeps the old file and the modified flag, and says why.
  window->addSource("sphere");
  window->clearErrors();
  EXPECT_FALSE(window->saveTo("/proc/parallax-no-such-dir/x.parallax.json"));
  EXPECT_EQ(window->errors().size(), 1);
  EXPECT_TRUE(window->document().isModified());
  // The bundled demo is never overwritten.
  window->clearErrors();
  EXPECT_FALSE(window->saveTo(QString::fromStdString(px::demoScenePath())));
  EXPECT_EQ(window->errors().size(), 1);
}
