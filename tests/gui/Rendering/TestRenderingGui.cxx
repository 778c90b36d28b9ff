// SPDX-License-Identifier: GPL-3.0-or-later
// The Rendering extension in the desktop app: a clipping plane cuts the view (and undo brings
// the object back), the highlight term is saved with the scene, ka/kd/ks/n in the Properties
// panel are undoable, the depth precision window shows z-fighting below the analytic
// resolution and not above it, and "vertex-normals" is a registered filter.
#include "../pxGuiTestUtilities.h"
#include "extensions/Rendering/pxDepthPrecisionWindow.h"
#include "extensions/Rendering/pxShadingPanel.h"
#include "pxClipPlaneDragger.h"
#include "pxExtensionEditCommand.h"
#include "pxFilterRegistry.h"
#include "pxMainWindow.h"
#include "pxPropertiesPanel.h"
#include "pxRenderView.h"
#include "pxSceneDocument.h"
#include "pxSceneFile.h"
#include "pxShadingComparison.h"
#include "pxShadingSettings.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTableWidget>

#include <gtest/gtest.h>

#include <cmath>

#include <vtkActor.h>
#include <vtkLightCollection.h>
#include <vtkMapper.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "pxSceneRenderer.h"

namespace
{
using parallax::ShadingSettings;
using parallax::gui::DepthPrecisionWindow;
using parallax::gui::ShadingPanel;

ShadingPanel* shadingPanel(parallax::gui::MainWindow& window)
{
  return window.findChild<ShadingPanel*>("ShadingPanel");
}

TEST(RenderingGui, ClipPlaneCutsTheViewAndUndoes)
{
  auto window = parallax::gui::test::makeWindow();
  ShadingPanel* panel = shadingPanel(*window);
  ASSERT_NE(panel, nullptr) << "no Shading dock";
  ASSERT_NE(window->action("actionShadingPanel"), nullptr);
  const parallax::NodeId sphere = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  window->resetView(parallax::CameraPreset::Front);
  const QImage before = parallax::gui::test::frame(*window);
  // Keep x >= 0 of the sphere at the origin: the left half of it goes.
  ASSERT_TRUE(panel->addPlane(1, 0, 0, 0));
  EXPECT_EQ(panel->planeTable()->rowCount(), 1);
  vtkActor* actor = window->sceneRenderer().actor(sphere);
  ASSERT_NE(actor, nullptr);
  ASSERT_NE(actor->GetMapper()->GetClippingPlanes(), nullptr);
  EXPECT_EQ(actor->GetMapper()->GetClippingPlanes()->GetNumberOfItems(), 1);
  const QImage cut = parallax::gui::test::frame(*window);
  EXPECT_GT(parallax::gui::test::differingPixels(before, cut), 500) << "the cut shows nothing";
  // Flip and disable are edits too; undo goes back step by step.
  panel->flipPlane(0);
  auto s = ShadingSettings::fromScene(window->document().scene());
  ASSERT_EQ(s.ClipPlanes.size(), 1u);
  EXPECT_EQ(s.ClipPlanes[0].Normal[0], -1.0);
  panel->setPlaneEnabled(0, false);
  EXPECT_EQ(actor->GetMapper()->GetClippingPlanes()->GetNumberOfItems(), 0);
  window->document().undo();
  window->document().undo();
  window->document().undo();
  EXPECT_TRUE(ShadingSettings::fromScene(window->document().scene()).empty());
  EXPECT_EQ(panel->planeTable()->rowCount(), 0);
  vtkPlaneCollection* planes = actor->GetMapper()->GetClippingPlanes();
  EXPECT_TRUE(!planes || planes->GetNumberOfItems() == 0);
  const QImage back = parallax::gui::test::frame(*window);
  EXPECT_LT(parallax::gui::test::differingPixels(before, back), 50);
  // At most six.
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_TRUE(panel->addPlane(0, 1, 0, 10 + i));
  }
  EXPECT_FALSE(panel->addPlane(0, 1, 0, 20));
  EXPECT_FALSE(panel->addButton()->isEnabled());
}

TEST(RenderingGui, HighlightTermIsSaved)
{
  auto window = parallax::gui::test::makeWindow();
  ShadingPanel* panel = shadingPanel(*window);
  ASSERT_NE(panel, nullptr);
  window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  QComboBox* combo = panel->highlightCombo();
  combo->setCurrentIndex(1);
  emit combo->activated(1);
  EXPECT_EQ(ShadingSettings::fromScene(window->document().scene()).highlight(),
    parallax::PhongReflection::Highlight::HalfVector);
  const QString path = QDir::temp().filePath("px-rendering-gui-highlight.parallax.json");
  ASSERT_TRUE(window->saveTo(path));
  const parallax::Scene loaded = parallax::SceneFile::load(path.toStdString());
  EXPECT_EQ(ShadingSettings::fromScene(loaded).highlight(),
    parallax::PhongReflection::Highlight::HalfVector);
  QFile::remove(path);
}

TEST(RenderingGui, ReflectionCoefficientsInThePropertiesPanel)
{
  auto window = parallax::gui::test::makeWindow();
  const parallax::NodeId sphere = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  window->selectNode(sphere);
  parallax::gui::PropertiesPanel* props = window->propertiesPanel();
  ASSERT_NE(props, nullptr);
  ASSERT_NE(props->reflectionBox(0), nullptr);
  EXPECT_EQ(props->reflectionBox(0)->value(), 0.0); // VTK's default ka
  EXPECT_EQ(props->reflectionBox(1)->value(), 1.0); // and kd
  const std::string name = window->document().scene().at(sphere).Name;
  props->reflectionBox(0)->setValue(0.25);
  props->reflectionBox(1)->setValue(0.5);
  props->reflectionBox(2)->setValue(0.8);
  props->reflectionBox(3)->setValue(60);
  const auto s = ShadingSettings::fromScene(window->document().scene());
  ASSERT_NE(s.object(name), nullptr);
  EXPECT_EQ(*s.object(name)->Look.Ambient, 0.25);
  EXPECT_EQ(*s.object(name)->Look.Diffuse, 0.5);
  EXPECT_EQ(window->document().scene().at(sphere).Look.Specular, 0.8);
  EXPECT_EQ(window->document().scene().at(sphere).Look.SpecularPower, 60.0);
  // The view's actor has them.
  vtkActor* actor = window->sceneRenderer().actor(sphere);
  ASSERT_NE(actor, nullptr);
  EXPECT_DOUBLE_EQ(actor->GetProperty()->GetAmbient(), 0.25);
  EXPECT_DOUBLE_EQ(actor->GetProperty()->GetDiffuse(), 0.5);
  EXPECT_DOUBLE_EQ(actor->GetProperty()->GetSpecular(), 0.8);
  // Undo n and ks (the material), then kd (the shading section): the boxes follow.
  window->document().undo();
  window->document().undo();
  EXPECT_EQ(props->reflectionBox(3)->value(), 30.0);
  EXPECT_EQ(props->reflectionBox(2)->value(), 0.3);
  window->document().undo();
  EXPECT_EQ(props->reflectionBox(1)->value(), 1.0);
  EXPECT_EQ(props->reflectionBox(0)->value(), 0.25);
}

TEST(RenderingGui, DepthPrecisionWindowShowsFightingAndTheChart)
{
  auto window = parallax::gui::test::makeWindow();
  QAction* action = window->action("actionDepthPrecision");
  ASSERT_NE(action, nullptr);
  action->trigger();
  auto* dialog = window->findChild<DepthPrecisionWindow*>("DepthPrecisionWindow");
  ASSERT_NE(dialog, nullptr);
  dialog->formatCombo()->setCurrentIndex(0); // 16 bit
  dialog->nearBox()->setValue(0.1);
  dialog->farBox()->setValue(100.0);
  dialog->distanceBox()->setValue(2.0);
  const double dz = dialog->analyticResolution();
  EXPECT_NEAR(dz, 4.0 * 99.9 / (100.0 * 0.1 * 65536.0), 1e-12);
  // Far below the resolution the back square fights through; far above it does not.
  dialog->separationBox()->setValue(0.05 * dz);
  EXPECT_GT(dialog->backFraction(), 0.05);
  EXPECT_FALSE(dialog->image().isNull());
  dialog->separationBox()->setValue(20.0 * dz);
  EXPECT_LT(dialog->backFraction(), 0.01);
  // The measured threshold agrees with the analysis (as in the render test) and is marked.
  dialog->measure();
  EXPECT_GT(dialog->measuredThreshold() / dz, 0.7);
  EXPECT_LT(dialog->measuredThreshold() / dz, 1.5);
  // The chart's curve is the formula from near to far.
  const auto& samples = dialog->chart()->samples();
  ASSERT_GT(samples.size(), 10u);
  EXPECT_NEAR(samples.front().first, 0.1, 1e-12);
  EXPECT_NEAR(samples.back().first, 100.0, 1e-9);
  const double z = samples[20].first;
  EXPECT_NEAR(samples[20].second, z * z * 99.9 / (100.0 * 0.1 * 65536.0), 1e-12);
}

TEST(RenderingGui, VertexNormalsFilterIsInTheRegistry)
{
  auto window = parallax::gui::test::makeWindow();
  const parallax::FilterEntry* entry = parallax::FilterRegistry::instance().find("vertex-normals");
  ASSERT_NE(entry, nullptr);
  EXPECT_NE(entry->property("weighting"), nullptr);
  EXPECT_NE(entry->property("feature_angle"), nullptr);
  const parallax::NodeId sphere = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  parallax::FilterParameters p;
  p.Strings["weighting"] = "area";
  const parallax::NodeId filtered = window->applyFilter("vertex-normals", p, sphere);
  ASSERT_NE(filtered, parallax::NoNode);
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_NE(window->sceneRenderer().actor(filtered), nullptr);
}

TEST(RenderingGui, ObjectClipPlaneCutsOnlyThatObject)
{
  auto window = parallax::gui::test::makeWindow();
  ShadingPanel* panel = shadingPanel(*window);
  ASSERT_NE(panel, nullptr);
  const parallax::NodeId a = window->addSource("sphere");
  const parallax::NodeId b = window->addSource("cube");
  ASSERT_TRUE(window->waitUntilIdle());
  const std::string nameA = window->document().scene().at(a).Name;
  ASSERT_NE(nameA, window->document().scene().at(b).Name);
  EXPECT_FALSE(panel->setTarget("no such object"));
  ASSERT_TRUE(panel->setTarget(nameA));
  EXPECT_EQ(panel->target(), nameA);
  EXPECT_GE(panel->targetCombo()->count(), 3); // whole scene + the two objects
  ASSERT_TRUE(panel->addPlane(1, 0, 0, 0));
  auto s = ShadingSettings::fromScene(window->document().scene());
  EXPECT_TRUE(s.ClipPlanes.empty());
  ASSERT_NE(s.object(nameA), nullptr);
  ASSERT_EQ(s.object(nameA)->ClipPlanes.size(), 1u);
  auto count = [&](parallax::NodeId id)
  {
    vtkPlaneCollection* planes =
      window->sceneRenderer().actor(id)->GetMapper()->GetClippingPlanes();
    return planes ? planes->GetNumberOfItems() : 0;
  };
  EXPECT_EQ(count(a), 1);
  EXPECT_EQ(count(b), 0);
  // A scene plane adds to both; the object takes 6 in all, the scene's included.
  ASSERT_TRUE(panel->setTarget(""));
  EXPECT_EQ(panel->planeTable()->rowCount(), 0);
  ASSERT_TRUE(panel->addPlane(0, 1, 0, 5));
  EXPECT_EQ(count(a), 2);
  EXPECT_EQ(count(b), 1);
  ASSERT_TRUE(panel->setTarget(nameA));
  EXPECT_EQ(panel->planeTable()->rowCount(), 1);
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_TRUE(panel->addPlane(0, 0, 1, 10 + i));
  }
  EXPECT_FALSE(panel->addPlane(0, 0, 1, 20));
  // Undo takes them away again, one by one; the object's entry goes with its last plane.
  for (int i = 0; i < 5; ++i)
  {
    window->document().undo();
  }
  EXPECT_EQ(count(a), 1);
  window->document().undo();
  s = ShadingSettings::fromScene(window->document().scene());
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(count(a), 0);
  // Saved with the scene.
  window->document().redo();
  const QString path = QDir::temp().filePath("px-rendering-gui-object-plane.parallax.json");
  ASSERT_TRUE(window->saveTo(path));
  const auto loaded = ShadingSettings::fromScene(parallax::SceneFile::load(path.toStdString()));
  ASSERT_NE(loaded.object(nameA), nullptr);
  EXPECT_EQ(loaded.object(nameA)->ClipPlanes.size(), 1u);
  QFile::remove(path);
}

TEST(RenderingGui, DraggingAPlaneInTheViewIsOneUndoStep)
{
  auto window = parallax::gui::test::makeWindow();
  ShadingPanel* panel = shadingPanel(*window);
  ASSERT_NE(panel, nullptr);
  const parallax::NodeId sphere = window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  window->resetView(parallax::CameraPreset::Front);
  ASSERT_TRUE(panel->addPlane(1, 0, 0, 0));
  EXPECT_FALSE(panel->setDragged(3));
  ASSERT_TRUE(panel->setDragged(0));
  EXPECT_TRUE(panel->dragger().visible());
  // The widget starts on the stored plane.
  const parallax::ClipPlane start = panel->dragger().plane();
  EXPECT_NEAR(start.Normal[0], 1.0, 1e-12);
  EXPECT_NEAR(start.D, 0.0, 1e-12);
  const QImage before = parallax::gui::test::frame(*window);
  // Drag: the plane through (0.2, 0, 0) turned to the normal (1, 1, 0).
  panel->dragger().dragTo({ 0.2, 0, 0 }, { 1, 1, 0 });
  auto s = ShadingSettings::fromScene(window->document().scene());
  ASSERT_EQ(s.ClipPlanes.size(), 1u);
  const double r = std::sqrt(0.5);
  EXPECT_NEAR(s.ClipPlanes[0].Normal[0], r, 1e-9);
  EXPECT_NEAR(s.ClipPlanes[0].Normal[1], r, 1e-9);
  EXPECT_NEAR(s.ClipPlanes[0].D, -0.2 * r, 1e-9);
  EXPECT_NEAR(s.ClipPlanes[0].value({ 0.2, 0, 0 }), 0.0, 1e-12);
  vtkPlaneCollection* planes =
    window->sceneRenderer().actor(sphere)->GetMapper()->GetClippingPlanes();
  ASSERT_NE(planes, nullptr);
  ASSERT_EQ(planes->GetNumberOfItems(), 1);
  double n[3];
  planes->GetItem(0)->GetNormal(n);
  EXPECT_NEAR(n[1], r, 1e-9);
  const QImage after = parallax::gui::test::frame(*window);
  EXPECT_GT(parallax::gui::test::differingPixels(before, after), 200) << "the drag shows nothing";
  // The spin boxes follow, and one undo brings the plane back (the widget with it).
  auto* ny = qobject_cast<QDoubleSpinBox*>(panel->planeTable()->cellWidget(0, 2));
  ASSERT_NE(ny, nullptr);
  EXPECT_NEAR(ny->value(), r, 1e-3);
  window->document().undo();
  s = ShadingSettings::fromScene(window->document().scene());
  ASSERT_EQ(s.ClipPlanes.size(), 1u);
  EXPECT_EQ(s.ClipPlanes[0].Normal, (parallax::Vec3{ 1, 0, 0 }));
  EXPECT_NEAR(panel->dragger().plane().Normal[1], 0.0, 1e-12);
  // Removing the plane takes the widget away.
  panel->removePlane(0);
  EXPECT_FALSE(panel->dragger().visible());
  EXPECT_EQ(panel->dragged(), -1);
}

TEST(RenderingGui, ComparisonViewportsUseTheSectionLights)
{
  auto window = parallax::gui::test::makeWindow();
  window->addSource("sphere");
  ASSERT_TRUE(window->waitUntilIdle());
  // Without a section: VTK's light kit (5 lights) in every viewport.
  parallax::gui::ShadingComparison* plain = window->showShadingComparison();
  ASSERT_NE(plain, nullptr);
  EXPECT_EQ(plain->renderer(parallax::ShadingModel::Phong)->GetLights()->GetNumberOfItems(), 5);
  plain->close();
  QApplication::processEvents();
  // With one: its two lights, in all four.
  const ShadingSettings s = ShadingSettings::fromJson(R"({ "specular": "blinn", "lights": [
    { "type": "directional", "direction": [1, 1, 1] },
    { "type": "point", "position": [0, 2, 2], "intensity": 0.5 } ] })",
    "test");
  window->document().execute(std::make_unique<parallax::gui::ExtensionEditCommand>(
    parallax::gui::ExtensionEditCommand::Sections{
      { "extensions", s.extensionsSection(window->document().scene()) } },
    "lights",
    1));
  parallax::gui::ShadingComparison* lit = window->showShadingComparison();
  ASSERT_NE(lit, nullptr);
  for (parallax::ShadingModel m : { parallax::ShadingModel::Flat,
         parallax::ShadingModel::Gouraud,
         parallax::ShadingModel::Phong,
         parallax::ShadingModel::Hybrid })
  {
    EXPECT_EQ(lit->renderer(m)->GetLights()->GetNumberOfItems(), 2)
      << parallax::shadingModelName(m);
  }
}
} // namespace
