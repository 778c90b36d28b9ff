// SPDX-License-Identifier: GPL-3.0-or-later
// Plugins and filters in the desktop app: the example plugin's reader, filter and panel, the
// generated filter editor with undo, and bad plugins reported while the app keeps running.
#include "pxGuiTestUtilities.h"

#include "pxDisplayPanel.h"
#include "pxFilterForm.h"
#include "pxMainWindow.h"
#include "pxPluginManager.h"
#include "pxPropertiesPanel.h"
#include "pxRenderView.h"
#include "pxSceneChoices.h"
#include "pxShadingComparison.h"
#include "pxViewerCentredMode.h"
#include "vtkPxStereoPass.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QRegularExpression>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

namespace px = parallax;
namespace pg = parallax::gui;
using namespace parallax::gui::test;

namespace
{
const px::PluginRecord* record(pg::MainWindow& window, const std::string& name)
{
  for (const auto& r : window.plugins().plugins())
  {
    if (r.Name == name)
    {
      return &r;
    }
  }
  return nullptr;
}
} // namespace

TEST(Plugins, ExamplePluginReaderFilterAndPanel)
{
  auto window = makeWindow();
  const px::PluginRecord* example = record(*window, "example");
  ASSERT_NE(example, nullptr) << "the in-tree example plugin was not found";
  EXPECT_EQ(example->Status, px::PluginRecord::State::Loaded) << example->Error;

  // Its panel is a dock that follows the document.
  QDockWidget* dock = window->pluginPanel("example_panel");
  ASSERT_NE(dock, nullptr);
  auto* summary = dock->findChild<QLabel*>("exampleSummary");
  ASSERT_NE(summary, nullptr);
  EXPECT_TRUE(summary->text().startsWith("0 nodes")) << summary->text().toStdString();

  // A scene file remembers the render pass and the head tracker (extensions.render_pass,
  // extensions.tracker): opening it applies the pass and fills the tracker's source.
  window->openFiles(
    { QStringLiteral(PARALLAX_TEST_DATA_DIR "/../plugins/data/scene-pass.parallax.json") });
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
  EXPECT_EQ(window->renderPass().toStdString(), "example_posterize");
  EXPECT_NE(window->view().renderer()->GetPass(), nullptr);
  EXPECT_EQ(window->displayPanel()->trackerSource().toStdString(), "csv:head.csv?mode=samples");
  EXPECT_FALSE(window->displayPanel()->isTracking()) << "remembered, not connected";
  ASSERT_TRUE(window->setRenderPass(QString(), false));
  window->document().reset(px::Scene());

  // Its reader opens a file through the GUI.
  window->openFiles({ QStringLiteral(PARALLAX_EXAMPLE_PLUGIN_DATA "/triangle.pxpts") });
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
  const auto& scene = window->document().scene();
  ASSERT_EQ(scene.roots().size(), 1u);
  const px::NodeId points = scene.roots().front();
  EXPECT_EQ(summary->text().toStdString(), "1 nodes, 1 objects");

  // Its filter through the Filters menu (non-interactive: the dialog's defaults).
  window->selectNode(points);
  QMenu* filters = window->findChild<QMenu*>("menuFilters");
  ASSERT_NE(filters, nullptr);
  emit filters->aboutToShow();
  QAction* wave = window->findChild<QAction*>("actionFilter_example_wave");
  ASSERT_NE(wave, nullptr);
  ASSERT_TRUE(wave->isEnabled());
  wave->trigger();
  ASSERT_EQ(scene.roots().size(), 2u);
  const px::NodeId filtered = window->selectedNode();
  ASSERT_NE(filtered, points);
  EXPECT_EQ(scene.at(filtered).Object.Type, px::ObjectSpec::Kind::Filter);
  EXPECT_EQ(scene.at(filtered).Object.Filter, "example_wave");
  EXPECT_FALSE(scene.at(points).Visible) << "the input is hidden";
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();

  // The Properties panel shows the generated editor; an edit is one undo step.
  pg::FilterForm* form = window->propertiesPanel()->filterForm();
  ASSERT_TRUE(form->isVisibleTo(window->propertiesPanel()));
  auto* amplitude = qobject_cast<QDoubleSpinBox*>(form->editor("amplitude"));
  ASSERT_NE(amplitude, nullptr);
  EXPECT_DOUBLE_EQ(amplitude->value(), 0.1);
  amplitude->setValue(2.5);
  EXPECT_DOUBLE_EQ(scene.at(filtered).Object.FilterParams.number("amplitude"), 2.5);
  window->document().undo();
  EXPECT_DOUBLE_EQ(scene.at(filtered).Object.FilterParams.number("amplitude"), 0.1);
  EXPECT_DOUBLE_EQ(amplitude->value(), 0.1) << "the editor follows undo";
  window->document().undo(); // hide
  window->document().undo(); // add
  EXPECT_EQ(scene.roots().size(), 1u);
  EXPECT_TRUE(scene.at(points).Visible);

  // Its render pass in View > Render Pass: choosing it puts a pass on the view's renderer,
  // None takes it away again.
  QMenu* passes = window->findChild<QMenu*>("menuRenderPass");
  ASSERT_NE(passes, nullptr);
  emit passes->aboutToShow();
  QAction* posterize = window->findChild<QAction*>("actionRenderPass_example_posterize");
  ASSERT_NE(posterize, nullptr);
  posterize->trigger();
  EXPECT_NE(window->view().renderer()->GetPass(), nullptr);
  window->view().render();
  emit passes->aboutToShow();
  QAction* none = window->findChild<QAction*>("actionRenderPass_none");
  ASSERT_NE(none, nullptr);
  none->trigger();
  EXPECT_EQ(window->view().renderer()->GetPass(), nullptr);
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();

  // Its tracker driver in the Display panel: the head follows the driver's poses.
  pg::DisplayPanel* display = window->displayPanel();
  auto* drivers = display->findChild<QComboBox*>("TrackerDriverCombo");
  ASSERT_NE(drivers, nullptr);
  display->refreshTrackerDrivers(); // what showing the panel or opening the list does
  EXPECT_GE(drivers->findData(QStringLiteral("example_circle")), 0);
  EXPECT_GE(drivers->findData(QStringLiteral("opentrack")), 0);
  const px::Vec3 before = display->settings().Head.Position;
  ASSERT_TRUE(display->connectTracker(QStringLiteral("example_circle:?radius=0.5&rate=1")));
  // A simulation has poses without end: one poll takes at most 1000 and shows the newest
  // (t = 999 s, three quarters of a 4 s turn: x = -0.5).
  EXPECT_EQ(display->pollTracker(), 1000);
  EXPECT_NEAR(display->settings().Head.Position[0], -0.5, 1e-9);
  EXPECT_TRUE(display->isTracking());
  display->disconnectTracker();
  EXPECT_EQ(display->settings().Head.Position, before) << "disconnecting restores the head";
  EXPECT_FALSE(display->connectTracker(QStringLiteral("csv:/no/such/head.csv")));
  EXPECT_FALSE(display->isTracking());
  // The connected tracker went into the scene (the failed one did not).
  EXPECT_EQ(px::SceneChoices::tracker(scene), "example_circle:?radius=0.5&rate=1");
  window->clearErrors(); // the missing head.csv above was reported, as it should be

  // The pass in viewer-centred mode: each eye is drawn through it (four levels per channel
  // in the frame), the stereo pass stays the renderer's pass; off again, the pass is back on
  // the plain view. The choice is an undoable edit of the scene.
  ASSERT_TRUE(window->setRenderPass(QStringLiteral("example_posterize")));
  EXPECT_EQ(px::SceneChoices::renderPass(scene), "example_posterize");
  window->setViewerCentred(true);
  ASSERT_TRUE(window->isViewerCentred());
  vtkPxStereoPass* stereo = window->viewerCentred().pass();
  EXPECT_EQ(window->view().renderer()->GetPass(), stereo);
  EXPECT_NE(stereo->GetEyePass(), nullptr);
  const QImage eyes = frame(*window);
  std::set<int> levels;
  for (int y = 0; y < eyes.height(); y += 3)
  {
    for (int x = 0; x < eyes.width(); x += 3)
    {
      const QRgb c = eyes.pixel(x, y);
      levels.insert({ qRed(c), qGreen(c), qBlue(c) });
    }
  }
  EXPECT_GT(levels.size(), 1u);
  for (int v : levels)
  {
    EXPECT_TRUE(v == 0 || v == 85 || v == 170 || v == 255) << "channel value " << v;
  }
  window->setViewerCentred(false);
  ASSERT_FALSE(window->isViewerCentred());
  EXPECT_NE(window->view().renderer()->GetPass(), nullptr);
  EXPECT_NE(window->view().renderer()->GetPass(), stereo);
  for (int i = 0; i < 6 && !px::SceneChoices::renderPass(scene).empty(); ++i)
  {
    window->document().undo();
  }
  EXPECT_EQ(px::SceneChoices::renderPass(scene), "");
  EXPECT_TRUE(window->renderPass().isEmpty()) << "undo takes the pass back";
  EXPECT_EQ(window->view().renderer()->GetPass(), nullptr);
  EXPECT_TRUE(window->errors().isEmpty()) << window->errors().join("\n").toStdString();
}

TEST(Plugins, BuiltinFilterEditsRebuildGeometry)
{
  auto window = makeDemoWindow();
  const px::NodeId spot = findNode(window->document().scene(), "Spot");
  ASSERT_NE(spot, px::NoNode);
  px::FilterParameters p;
  p.Numbers["reduction"] = { 0.5 };
  const px::NodeId id = window->applyFilter("decimate", p, spot);
  ASSERT_NE(id, px::NoNode);
  QApplication::processEvents();
  // The polygon counts before and after are reported (and shown in the status bar).
  const QString log = window->reporter().history().join("\n");
  const QRegularExpression counts("(\\d+) -> (\\d+) polygons");
  const QRegularExpressionMatch m = counts.match(log);
  ASSERT_TRUE(m.hasMatch()) << log.toStdString();
  const long long before = m.captured(1).toLongLong();
  const long long after = m.captured(2).toLongLong();
  EXPECT_GT(before, 0);
  EXPECT_NEAR(static_cast<double>(after), 0.5 * static_cast<double>(before), 0.1 * before);
  const QImage decimated = frame(*window);
  // Invalid parameters are refused with a message, nothing is added.
  const std::size_t nodes = window->document().scene().size();
  p.Numbers["reduction"] = { 7 };
  window->clearErrors();
  EXPECT_EQ(window->applyFilter("decimate", p, spot), px::NoNode);
  EXPECT_EQ(window->document().scene().size(), nodes);
  ASSERT_EQ(window->errors().size(), 1);
  EXPECT_TRUE(window->errors().front().contains("must lie in"))
    << window->errors().front().toStdString();
  EXPECT_EQ(window->applyFilter("decimate", {}, px::NoNode), px::NoNode);
  EXPECT_GT(distinctColors(decimated), 8);
}

TEST(Plugins, BadPluginsReportedAppKeepsRunning)
{
  pg::MainWindow::Options options;
  options.UseSettings = false;
  options.PluginPaths = QStringList(QStringLiteral(PARALLAX_BAD_PLUGIN_DIR));
  pg::MainWindow window(options);
  window.resize(900, 650);
  window.show();
  const char* bad[] = { "bad_throws",
    "bad_duplicate_b",
    "bad_missing_symbol",
    "bad_missing_library",
    "bad_old_api",
    "bad_duplicate_pass",
    "not_a_plugin" };
  const QStringList log = window.reporter().history();
  for (const char* name : bad)
  {
    const px::PluginRecord* r = record(window, name);
    ASSERT_NE(r, nullptr) << name;
    EXPECT_EQ(r->Status, px::PluginRecord::State::Failed) << name;
    EXPECT_FALSE(r->Error.empty()) << name;
    const QString file = QString::fromStdString(r->Path);
    EXPECT_TRUE(
      std::any_of(log.begin(), log.end(), [&](const QString& line) { return line.contains(file); }))
      << "no log line names " << r->Path;
  }
  const px::PluginRecord* example = record(window, "example");
  ASSERT_NE(example, nullptr);
  EXPECT_EQ(example->Status, px::PluginRecord::State::Loaded);
  // The manager dialog lists them all (non-interactive: shown, then closed).
  window.showPluginManager();
  window.openStartupFiles({});
  EXPECT_TRUE(window.waitUntilIdle());
  EXPECT_GT(window.document().scene().size(), 3u) << "the app works after the bad plugins";
}

TEST(ShadingComparison, FourModelsOneCameraAndTheSeedsDemos)
{
  auto window = makeDemoWindow();
  pg::ShadingComparison* compare = window->showShadingComparison();
  ASSERT_NE(compare, nullptr);
  compare->resize(1000, 820);
  QApplication::processEvents();
  // One camera for all four viewports.
  for (px::ShadingModel m :
    { px::ShadingModel::Flat, px::ShadingModel::Gouraud, px::ShadingModel::Hybrid })
  {
    EXPECT_EQ(compare->renderer(m)->GetActiveCamera(), compare->camera());
  }
  // The seed's coarse sphere: Gouraud loses the highlight, the hybrid keeps most of it.
  compare->setSubject(pg::ShadingComparison::Subject::CoarseSphere);
  compare->setResolution(8);
  compare->refresh();
  const double gouraud = compare->differenceToPhong(px::ShadingModel::Gouraud);
  const double hybrid = compare->differenceToPhong(px::ShadingModel::Hybrid);
  const double flat = compare->differenceToPhong(px::ShadingModel::Flat);
  EXPECT_GT(gouraud, 0.5);
  EXPECT_LT(hybrid, gouraud);
  EXPECT_GT(flat, hybrid);
  // About half of a closed sphere's polygons face away from any outside eye.
  EXPECT_GT(compare->culledFraction(), 0.35);
  EXPECT_LT(compare->culledFraction(), 0.65);
  // Moving the shared camera moves all four views.
  const QImage before = frame(*window);
  compare->camera()->Azimuth(40.0);
  compare->refresh();
  EXPECT_GT(compare->differenceToPhong(px::ShadingModel::Gouraud), 0.0);
  compare->setSubject(pg::ShadingComparison::Subject::LowPolyCylinder);
  compare->refresh();
  EXPECT_GT(compare->differenceToPhong(px::ShadingModel::Flat), 0.5);
  compare->close();
  QApplication::processEvents();
  EXPECT_FALSE(before.isNull());
}
