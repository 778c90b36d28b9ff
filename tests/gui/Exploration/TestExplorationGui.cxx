// SPDX-License-Identifier: GPL-3.0-or-later
// The exploration docks under Xvfb: colouring as an undoable, saved scene property; a volume
// rendered with an edited transfer function, a slice moved with the mouse, a value picked
// (checked against the file read independently) and the edits undone; the line probe chart,
// statistics and the geo import.
#include "../pxGuiTestUtilities.h"
#include "extensions/Exploration/pxColorPanel.h"
#include "extensions/Exploration/pxGeoImport.h"
#include "extensions/Exploration/pxPlotWidget.h"
#include "extensions/Exploration/pxProbePanel.h"
#include "extensions/Exploration/pxTransferFunctionEditor.h"
#include "extensions/Exploration/pxVolumePanel.h"
#include "pxColorMap.h"
#include "pxExplorationSection.h"
#include "pxMainWindow.h"
#include "pxMeasure.h"
#include "pxMeasureWidgets.h"
#include "pxProbe.h"
#include "pxRenderView.h"
#include "pxSceneFile.h"
#include "pxSceneRenderer.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPlainTextEdit>
#include <QSlider>
#include <QSpinBox>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageResliceMapper.h>
#include <vtkImageSlice.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkMetaImageReader.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp3D.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarsToColors.h>
#include <vtkVolume.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace parallax;
using namespace parallax::gui;

namespace
{
const QString Data = QStringLiteral(PARALLAX_TEST_DATA_DIR "/Exploration/");

ExplorationSection sectionOf(MainWindow& window, NodeId id)
{
  return ExplorationSection::of(window.document().scene().at(id));
}

/** The display position (VTK's) of a world point. */
std::array<int, 2> toDisplay(vtkRenderer* renderer, double x, double y, double z)
{
  renderer->SetWorldPoint(x, y, z, 1.0);
  renderer->WorldToDisplay();
  const double* d = renderer->GetDisplayPoint();
  return { static_cast<int>(std::lround(d[0])), static_cast<int>(std::lround(d[1])) };
}

/**
 * The slices among the node's decorations, in section order: vtkImageSlice for axis slices
 * (vtkImageResliceMapper), vtkActor (cut polygons) for oblique ones.
 */
std::vector<vtkProp3D*> sliceActors(MainWindow& window, NodeId id)
{
  std::vector<vtkProp3D*> out;
  for (vtkProp* p : window.sceneRenderer().decorations(id))
  {
    if (vtkActor::SafeDownCast(p) || vtkImageSlice::SafeDownCast(p))
    {
      out.push_back(vtkProp3D::SafeDownCast(p));
    }
  }
  return out;
}

/** Where an axis slice along z is drawn: its reslice plane's origin (or the cut's bounds). */
double sliceZ(vtkProp3D* slice)
{
  if (auto* image = vtkImageSlice::SafeDownCast(slice))
  {
    auto* mapper = vtkImageResliceMapper::SafeDownCast(image->GetMapper());
    EXPECT_NE(mapper, nullptr);
    EXPECT_DOUBLE_EQ(std::abs(mapper->GetSlicePlane()->GetNormal()[2]), 1.0);
    return mapper->GetSlicePlane()->GetOrigin()[2];
  }
  return vtkActor::SafeDownCast(slice)->GetMapper()->GetInput()->GetBounds()[4];
}

vtkScalarsToColors* sliceTable(vtkProp3D* slice)
{
  if (auto* image = vtkImageSlice::SafeDownCast(slice))
  {
    return image->GetProperty()->GetLookupTable();
  }
  return vtkActor::SafeDownCast(slice)->GetMapper()->GetLookupTable();
}

/** Open the Colour dock for the selected node and choose an array; fails the test (nullptr) when
 * the dock or the array is missing. */
ColorPanel* colorPanelWithArray(MainWindow& window, const QString& array)
{
  window.action("actionExplorationColor")->trigger();
  auto* panel = window.findChild<ColorPanel*>("ExplorationColorPanel");
  if (!panel)
  {
    ADD_FAILURE() << "no Colour dock";
    return nullptr;
  }
  const int index = panel->arrayBox()->findText(array);
  if (index < 0)
  {
    ADD_FAILURE() << "the Colour dock lists no array " << array.toStdString();
    return nullptr;
  }
  panel->arrayBox()->setCurrentIndex(index);
  return panel;
}

vtkSmartPointer<vtkImageData> readIndependently(const QString& path)
{
  vtkNew<vtkMetaImageReader> reader;
  reader->SetFileName(path.toStdString().c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader->GetOutput());
  return image;
}
} // namespace

TEST(ExplorationGui, ColorDockColoursSelectedObject)
{
  auto window = test::makeWindow();
  const NodeId id = test::openAndSelect(*window, Data + "simple.las");
  ASSERT_NE(id, NoNode);

  QAction* open = window->action("actionExplorationColor");
  ASSERT_NE(open, nullptr);
  open->trigger();
  auto* panel = window->findChild<ColorPanel*>("ExplorationColorPanel");
  ASSERT_NE(panel, nullptr);
  EXPECT_TRUE(panel->isVisible());
  const QImage material = test::frame(*window);
  const int intensity = panel->arrayBox()->findText("point:Intensity");
  ASSERT_GE(intensity, 0);
  EXPECT_GE(panel->arrayBox()->findText("point:RGB:magnitude"), 0);
  panel->arrayBox()->setCurrentIndex(intensity);
  panel->mapBox()->setCurrentText("plasma");
  panel->customRangeBox()->setChecked(true);
  panel->minimumBox()->setValue(10);
  panel->maximumBox()->setValue(200);
  const std::size_t before = window->document().undoCount();
  ASSERT_TRUE(panel->apply()) << panel->statusLabel()->text().toStdString();
  EXPECT_EQ(window->document().undoCount(), before + 1);

  // A scene property: in the node's section, drawn by the scene renderer.
  const ExplorationSection section = sectionOf(*window, id);
  EXPECT_EQ(section.ColorBy, "point:Intensity");
  EXPECT_EQ(section.ColorMap, "plasma");
  ASSERT_TRUE(section.Range);
  EXPECT_EQ((*section.Range)[1], 200.0);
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
  EXPECT_GT(test::differingPixels(coloured, material), 50);

  // Undo: the material colour and no bar; redo: coloured again.
  window->document().undo();
  EXPECT_TRUE(window->document().scene().at(id).Sections.empty());
  mapper = vtkPolyDataMapper::SafeDownCast(window->sceneRenderer().actor(id)->GetMapper());
  EXPECT_EQ(mapper->GetScalarMode(), VTK_SCALAR_MODE_DEFAULT);
  EXPECT_EQ(panel->scalarBar(), nullptr);
  // The pixels are compared where the view kept its size: the main window may re-lay out
  // its docks and status bar after an undo (a view 2 pixels taller shifts every pixel); the
  // mapper and the bar are checked above either way.
  const QImage undone = test::frame(*window);
  if (undone.size() == material.size())
  {
    EXPECT_LT(test::differingPixels(undone, material), 20);
  }
  else
  {
    std::cout << "note: the view changed size on undo (" << material.width() << "x"
              << material.height() << " -> " << undone.width() << "x" << undone.height()
              << "); pixels not compared\n";
  }
  window->document().redo();
  EXPECT_NE(panel->scalarBar(), nullptr);
  mapper = vtkPolyDataMapper::SafeDownCast(window->sceneRenderer().actor(id)->GetMapper());
  EXPECT_EQ(mapper->GetScalarMode(), VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  const QImage redone = test::frame(*window);
  if (redone.size() == coloured.size())
  {
    EXPECT_LT(test::differingPixels(redone, coloured), 20);
  }

  // Saved in the scene file.
  const QString path = test::outputDir() + "/exploration-colour.parallax.json";
  ASSERT_TRUE(window->saveTo(path));
  const Scene saved = SceneFile::load(path.toStdString());
  const NodeId savedId = test::findNode(saved, "simple.las");
  ASSERT_NE(savedId, NoNode);
  EXPECT_TRUE(ExplorationSection::of(saved.at(savedId)) == section);

  panel->clear();
  EXPECT_EQ(panel->scalarBar(), nullptr);
  mapper = vtkPolyDataMapper::SafeDownCast(window->sceneRenderer().actor(id)->GetMapper());
  EXPECT_EQ(mapper->GetScalarMode(), VTK_SCALAR_MODE_DEFAULT);
  EXPECT_TRUE(window->document().scene().at(id).Sections.empty());

  // An unknown array is reported, not applied.
  panel->arrayBox()->addItem("point:NoSuchArray");
  panel->arrayBox()->setCurrentText("point:NoSuchArray");
  const std::size_t count = window->document().undoCount();
  EXPECT_FALSE(panel->apply());
  EXPECT_FALSE(panel->statusLabel()->text().isEmpty());
  EXPECT_EQ(window->document().undoCount(), count);
}

// The test: load a volume, volume-render it, move a slice, pick a value, undo.
TEST(ExplorationGui, VolumeSliceDragPickUndo)
{
  auto window = test::makeWindow();
  const QString file = Data + "HeadMRVolume.mhd";
  const NodeId id = test::openAndSelect(*window, file);
  ASSERT_NE(id, NoNode);
  window->action("actionExplorationVolume")->trigger();
  auto* panel = window->findChild<VolumePanel*>("ExplorationVolumePanel");
  ASSERT_NE(panel, nullptr);
  ASSERT_NE(panel->image(), nullptr) << panel->statusLabel()->text().toStdString();
  const QImage surface = test::frame(*window);

  // Volume rendering with the MR preset, then an edited transfer function.
  panel->applyPreset("mr");
  ExplorationSection s = sectionOf(*window, id);
  EXPECT_TRUE(s.Volume);
  ASSERT_TRUE(s.Transfer);
  EXPECT_EQ(s.Transfer->Opacities.size(), 4u);
  EXPECT_NEAR(s.Transfer->Opacities[1][0], 25.5, 1e-9); // 10 % of 0..255
  auto props = window->sceneRenderer().decorations(id);
  ASSERT_FALSE(props.empty());
  EXPECT_NE(vtkVolume::SafeDownCast(props[0]), nullptr);
  const QImage volume = test::frame(*window);
  EXPECT_GT(test::differingPixels(volume, surface), 500);
  panel->editor()->addOpacityPoint(200.0, 0.05);
  s = sectionOf(*window, id);
  ASSERT_EQ(s.Transfer->Opacities.size(), 5u);
  EXPECT_DOUBLE_EQ(s.Transfer->Opacities[3][0], 200.0);
  EXPECT_GT(test::differingPixels(test::frame(*window), volume), 20);

  // A z slice at a quarter of the height: 0 + 0.25 * 164 = 41 mm.
  panel->sliceBox(2)->setChecked(true);
  panel->sliceSlider(2)->setValue(250);
  s = sectionOf(*window, id);
  ASSERT_EQ(s.Slices.size(), 1u);
  EXPECT_EQ(s.Slices[0].Axis, 2);
  EXPECT_DOUBLE_EQ(s.Slices[0].Position, 41.0);
  std::vector<vtkProp3D*> slices = sliceActors(*window, id);
  ASSERT_EQ(slices.size(), 1u);
  EXPECT_DOUBLE_EQ(sliceZ(slices[0]), 41.0);

  // Drag it with the mouse through the interactor (the camera must not turn).
  panel->mouseBox()->setChecked(true);
  test::frame(*window);
  vtkRenderer* renderer = window->view().renderer();
  vtkRenderWindowInteractor* interactor = window->view().interactor();
  double camera[3];
  renderer->GetActiveCamera()->GetPosition(camera);
  const auto from = toDisplay(renderer, 94, 122, 41);
  const auto up = toDisplay(renderer, 94, 122, 81);
  const std::size_t beforeDrag = window->document().undoCount();
  interactor->SetEventInformation(from[0], from[1]);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  for (int step = 1; step <= 4; ++step)
  {
    interactor->SetEventInformation(
      from[0] + (up[0] - from[0]) * step / 4, from[1] + (up[1] - from[1]) * step / 4);
    interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  }
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  EXPECT_EQ(window->document().undoCount(), beforeDrag + 1); // one drag, one undo step
  double cameraAfter[3];
  renderer->GetActiveCamera()->GetPosition(cameraAfter);
  EXPECT_DOUBLE_EQ(camera[0], cameraAfter[0]);
  EXPECT_DOUBLE_EQ(camera[2], cameraAfter[2]);
  s = sectionOf(*window, id);
  ASSERT_EQ(s.Slices.size(), 1u);
  // Dragged by the screen image of 40 mm along z (to 5 %: the drag direction is linearised
  // at the grab point, the view is a perspective one).
  EXPECT_NEAR(s.Slices[0].Position, 81.0, 2.0);
  slices = sliceActors(*window, id);
  ASSERT_EQ(slices.size(), 1u);
  // (The cut's points are floats.)
  EXPECT_NEAR(sliceZ(slices[0]), s.Slices[0].Position, 1e-4);
  panel->mouseBox()->setChecked(false);

  // Pick: with the volume shown, then on the slice alone; the voxel value is the file's.
  const vtkSmartPointer<vtkImageData> independent = readIndependently(file);
  window->action("actionExplorationProbe")->trigger();
  auto* probe = window->findChild<ProbePanel*>("ExplorationProbePanel");
  ASSERT_NE(probe, nullptr);
  test::frame(*window);
  const double z = s.Slices[0].Position;
  const auto at = toDisplay(renderer, 100, 130, z);
  PickResult picked = probe->pickAt(at[0], at[1]);
  ASSERT_TRUE(picked.Hit);
  EXPECT_EQ(picked.Node, id);
  ASSERT_TRUE(picked.Voxel);
  EXPECT_EQ(picked.VoxelValue,
    independent->GetScalarComponentAsDouble(picked.Ijk[0], picked.Ijk[1], picked.Ijk[2], 0));
  EXPECT_NE(probe->pickText()->toPlainText().indexOf("Voxel (i, j, k)"), -1);

  panel->volumeBox()->setChecked(false);
  EXPECT_FALSE(sectionOf(*window, id).Volume);
  test::frame(*window);
  picked = probe->pickAt(at[0], at[1]);
  ASSERT_TRUE(picked.Hit);
  ASSERT_TRUE(picked.Voxel);
  EXPECT_NEAR(picked.World[2], z, 1e-3); // on the slice
  EXPECT_EQ(picked.Ijk[2], static_cast<int>(std::lround(z / 4.0)));
  EXPECT_NEAR(picked.World[0], 100.0, 4.0);
  EXPECT_NEAR(picked.World[1], 130.0, 4.0);
  const double voxel =
    independent->GetScalarComponentAsDouble(picked.Ijk[0], picked.Ijk[1], picked.Ijk[2], 0);
  EXPECT_EQ(picked.VoxelValue, voxel);
  // The interpolated value there is the probe's (trilinear) at the same position.
  ASSERT_FALSE(picked.Values.empty());
  const ProbeResult direct = ProbeResult::atPoint(independent, picked.Local);
  ASSERT_TRUE(direct.Samples.at(0).Valid);
  EXPECT_NEAR(picked.Values[0].second.at(0), direct.Samples[0].Values.at(0).at(0), 1e-6);

  // Undo: the volume comes back, then the slice returns to 41 mm.
  window->document().undo();
  EXPECT_TRUE(sectionOf(*window, id).Volume);
  EXPECT_TRUE(panel->volumeBox()->isChecked());
  window->document().undo();
  s = sectionOf(*window, id);
  ASSERT_EQ(s.Slices.size(), 1u);
  EXPECT_DOUBLE_EQ(s.Slices[0].Position, 41.0);
  slices = sliceActors(*window, id);
  ASSERT_EQ(slices.size(), 1u);
  EXPECT_DOUBLE_EQ(sliceZ(slices[0]), 41.0);
  EXPECT_EQ(panel->sliceSlider(2)->value(), 250);

  // Oblique slice and window/level are edits too; all of it is saved.
  panel->obliqueOrigin(0)->setValue(94);
  panel->obliqueNormal(0)->setValue(1);
  panel->obliqueNormal(2)->setValue(1);
  panel->obliqueBox()->setChecked(true);
  panel->windowLevelBox()->setChecked(true);
  panel->windowBox()->setValue(60);
  panel->levelBox()->setValue(50);
  s = sectionOf(*window, id);
  ASSERT_EQ(s.Slices.size(), 2u);
  EXPECT_TRUE(s.Slices[1].Oblique);
  ASSERT_TRUE(s.WindowLevel);
  EXPECT_EQ((*s.WindowLevel)[0], 60.0);
  slices = sliceActors(*window, id);
  ASSERT_EQ(slices.size(), 2u);
  auto* table = sliceTable(slices[0]);
  EXPECT_NE(vtkImageSlice::SafeDownCast(slices[0]), nullptr); // axis: VTK's image slice
  EXPECT_NE(vtkActor::SafeDownCast(slices[1]), nullptr);      // oblique: the cut polygons
  ASSERT_NE(table, nullptr);
  EXPECT_DOUBLE_EQ(table->GetRange()[0], 20.0);
  EXPECT_DOUBLE_EQ(table->GetRange()[1], 80.0);
  // Window/level with the right mouse button: 40 pixels to the right widen the window by
  // 40 / 400 of the data range (255).
  panel->mouseBox()->setChecked(true);
  const auto centre = toDisplay(renderer, 94, 122, 82);
  interactor->SetEventInformation(centre[0], centre[1]);
  interactor->InvokeEvent(vtkCommand::RightButtonPressEvent);
  interactor->SetEventInformation(centre[0] + 40, centre[1]);
  interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  interactor->InvokeEvent(vtkCommand::RightButtonReleaseEvent);
  panel->mouseBox()->setChecked(false);
  s = sectionOf(*window, id);
  ASSERT_TRUE(s.WindowLevel);
  EXPECT_NEAR((*s.WindowLevel)[0], 60.0 + 40.0 * 255.0 / 400.0, 1e-3);
  EXPECT_NEAR((*s.WindowLevel)[1], 50.0, 1e-3);

  // A colour point of the transfer function gets a new colour (the dialog's result).
  panel->editor()->setColorPoint(0, 0.2, 0.4, 0.6);
  s = sectionOf(*window, id);
  ASSERT_TRUE(s.Transfer);
  EXPECT_DOUBLE_EQ(s.Transfer->Colors[0][2], 0.4);

  const QString path = test::outputDir() + "/exploration-volume.parallax.json";
  ASSERT_TRUE(window->saveTo(path));
  const Scene saved = SceneFile::load(path.toStdString());
  EXPECT_TRUE(ExplorationSection::of(saved.at(test::findNode(saved, "HeadMRVolume.mhd"))) == s);
}

TEST(ExplorationGui, LineProbeChartAndStatistics)
{
  auto window = test::makeWindow();
  const QString file = Data + "HeadMRVolume.mhd";
  const NodeId id = test::openAndSelect(*window, file);
  ASSERT_NE(id, NoNode);
  window->action("actionExplorationProbe")->trigger();
  auto* probe = window->findChild<ProbePanel*>("ExplorationProbePanel");
  ASSERT_NE(probe, nullptr);
  const double a[3] = { 0, 122, 82 }, b[3] = { 188, 122, 82 };
  for (int k = 0; k < 3; ++k)
  {
    probe->lineEnd(0, k)->setValue(a[k]);
    probe->lineEnd(1, k)->setValue(b[k]);
  }
  probe->samplesBox()->setValue(48);
  ASSERT_TRUE(probe->probeLine()) << probe->statusLabel()->text().toStdString();
  const auto& x = probe->lineChart()->xValues();
  const auto& y = probe->lineChart()->yValues();
  ASSERT_EQ(y.size(), 48u);
  EXPECT_DOUBLE_EQ(x.back(), 188.0);
  // Every sample is the image's trilinear value there (the file read on its own).
  const vtkSmartPointer<vtkImageData> image = readIndependently(file);
  const ProbeResult direct = ProbeResult::alongLine(image, { 0, 122, 82 }, { 188, 122, 82 }, 48);
  for (std::size_t i = 0; i < y.size(); ++i)
  {
    EXPECT_NEAR(y[i], direct.Samples[i].Values.at(0).at(0), 1e-9) << i;
  }
  // At a grid point (x = 0, y = 122 is between j = 30 and 31, z = 82 between k = 20 and 21)
  // the trilinear value is the mean of the four voxels around the line.
  const double mean4 = 0.25 * (image->GetScalarComponentAsDouble(0, 30, 20, 0) +
                                image->GetScalarComponentAsDouble(0, 31, 20, 0) +
                                image->GetScalarComponentAsDouble(0, 30, 21, 0) +
                                image->GetScalarComponentAsDouble(0, 31, 21, 0));
  EXPECT_NEAR(y[0], mean4, 1e-9);

  ASSERT_GT(probe->statsArrayBox()->count(), 0);
  probe->binsBox()->setValue(8);
  ASSERT_TRUE(probe->computeStatistics()) << probe->statsText()->toPlainText().toStdString();
  EXPECT_NE(probe->statsText()->toPlainText().indexOf("Count 124992"), -1);
  EXPECT_NE(probe->statsText()->toPlainText().indexOf("range [0, 255]"), -1);
  EXPECT_TRUE(probe->histogram()->isBars());
  double total = 0;
  for (double v : probe->histogram()->yValues())
  {
    total += v;
  }
  EXPECT_EQ(total, 124992.0);
}

TEST(ExplorationGui, GeoImportInLocalFrame)
{
  auto window = test::makeWindow();
  const QString input = test::outputDir() + "/exploration-geo.csv";
  test::writeBytes(input, "lat,lon,h\n46.43,13.74,1615\n46.44,13.74,1615\n46.43,13.75,1700\n");
  const QString output = test::outputDir() + "/exploration-geo.enu.vtp";
  QString why;
  ASSERT_TRUE(GeoImport::import(*window, input, "46.43,13.74,1615", output, &why))
    << why.toStdString();
  ASSERT_TRUE(window->waitUntilIdle());
  EXPECT_NE(test::findNode(window->document().scene(), "exploration-geo.enu.vtp"), NoNode);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(output.toStdString().c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 3);
  double p[3];
  poly->GetPoint(0, p);
  EXPECT_NEAR(std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]), 0.0, 1e-6); // the origin
  poly->GetPoint(1, p);
  // 0.01 degrees of latitude at 46.43 N: 1111.8 m north (GeographicLib; see TestGeo).
  EXPECT_NEAR(p[0], 0.0, 1e-3);
  EXPECT_NEAR(p[1], 1111.8, 1.0);
  poly->GetPoint(2, p);
  EXPECT_NEAR(p[0], 767.0, 5.0); // 0.01 degrees of longitude: 1111.8 * cos(46.43) m east
  EXPECT_GT(p[2], 84.0);         // 85 m higher, less the earth's curvature
  EXPECT_FALSE(GeoImport::import(*window, input, "north,east", output, &why));
  EXPECT_NE(why.indexOf("origin"), -1) << why.toStdString();
}

// Closing the window with the mouse modes on must not touch the interactor after it is gone.
TEST(ExplorationGui, MouseModesOnAtClose)
{
  auto window = test::makeWindow();
  ASSERT_NE(test::openAndSelect(*window, Data + "HeadMRVolume.mhd"), NoNode);
  window->action("actionExplorationVolume")->trigger();
  window->action("actionExplorationProbe")->trigger();
  auto* panel = window->findChild<VolumePanel*>("ExplorationVolumePanel");
  auto* probe = window->findChild<ProbePanel*>("ExplorationProbePanel");
  ASSERT_NE(panel, nullptr);
  ASSERT_NE(probe, nullptr);
  panel->mouseBox()->setChecked(true);
  probe->pickBox()->setChecked(true);
  // A click without a slice under it is left to the camera; the probe picks the outline.
  vtkRenderWindowInteractor* interactor = window->view().interactor();
  interactor->SetEventInformation(5, 5);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  EXPECT_FALSE(probe->lastPick().Hit); // a corner of the view: nothing there
  window.reset(); // the interactor goes with the window; the docks' observers must not
}

// Colour dock: "Range over all time steps" of a .pvd collection: the range of every step,
// computed here from the formula the test series was written with.
TEST(ExplorationGui, ColorRangeOverTime)
{
  auto window = test::makeWindow();
  const NodeId id = test::openAndSelect(*window, Data + "timeseries/wave.pvd");
  ASSERT_NE(id, NoNode);
  ColorPanel* panel = colorPanelWithArray(*window, "point:height");
  ASSERT_NE(panel, nullptr);
  panel->customRangeBox()->setChecked(true);
  panel->overTimeBox()->setChecked(true);
  EXPECT_FALSE(panel->customRangeBox()->isChecked()); // one of data / custom / over time
  const std::size_t before = window->document().undoCount();
  ASSERT_TRUE(panel->apply()) << panel->statusLabel()->text().toStdString();
  EXPECT_EQ(window->document().undoCount(), before + 1);
  const ExplorationSection section = sectionOf(*window, id);
  EXPECT_TRUE(section.RangeOverTime);
  double lo = 1e300, hi = -1e300;
  for (double t : { 0.0, 0.5, 1.5 })
  {
    for (int x = 0; x <= 4; ++x) // height = (1 + t) sin(x + t)
    {
      lo = std::min(lo, (1 + t) * std::sin(x + t));
      hi = std::max(hi, (1 + t) * std::sin(x + t));
    }
  }
  auto* mapper = vtkPolyDataMapper::SafeDownCast(window->sceneRenderer().actor(id)->GetMapper());
  ASSERT_NE(mapper, nullptr);
  auto* lut = vtkLookupTable::SafeDownCast(mapper->GetLookupTable());
  ASSERT_NE(lut, nullptr);
  EXPECT_NEAR(lut->GetRange()[0], lo, 1e-9);
  EXPECT_NEAR(lut->GetRange()[1], hi, 1e-9);
  EXPECT_NE(panel->statusLabel()->text().indexOf("3 time step"), -1)
    << panel->statusLabel()->text().toStdString();
  // Saved as "range": "over_time".
  const QString path = test::outputDir() + "/exploration-over-time.parallax.json";
  ASSERT_TRUE(window->saveTo(path));
  const Scene saved = SceneFile::load(path.toStdString());
  EXPECT_TRUE(ExplorationSection::of(saved.at(test::findNode(saved, "wave.pvd"))).RangeOverTime);
}

// Distance and angle widgets (vtkDistanceWidget, vtkAngleWidget) in the view: the values they
// show are the analytic ones; a drag of a handle through the interactor changes the distance
// to the handles' new separation.
TEST(ExplorationGui, MeasureWidgetsShowDistanceAndAngle)
{
  auto window = test::makeWindow();
  window->openFiles({ Data + "timeseries/wave_000.vtp" });
  ASSERT_TRUE(window->waitUntilIdle());
  window->action("actionExplorationProbe")->trigger();
  auto* probe = window->findChild<ProbePanel*>("ExplorationProbePanel");
  ASSERT_NE(probe, nullptr);
  test::frame(*window);
  ASSERT_TRUE(probe->showDistanceWidget());
  MeasureWidgets& widgets = probe->measureWidgets();
  ASSERT_TRUE(widgets.hasDistance());
  EXPECT_EQ(widgets.interactor(), window->view().interactor());
  // Placed across the plane's bounds (no picks yet): x 0 .. 4.
  EXPECT_NEAR(widgets.distance(), 4.0, 1e-9);
  widgets.setDistancePoints({ 0, 0, 0 }, { 3, 4, 12 });
  EXPECT_NEAR(widgets.distance(), 13.0, 1e-9);
  EXPECT_NE(probe->widgetLabel()->text().indexOf("Distance widget: 13 "), -1)
    << probe->widgetLabel()->text().toStdString();
  ASSERT_TRUE(probe->showAngleWidget());
  widgets.setAnglePoints({ 4, 0, 0 }, { 0, 0, 0 }, { 4, 3, 0 });
  EXPECT_NEAR(widgets.angleDegrees(), vtkMath::DegreesFromRadians(std::atan2(3.0, 4.0)), 1e-9);
  EXPECT_NEAR(
    widgets.angleDegrees(), Measure::angleDegrees({ 4, 0, 0 }, { 0, 0, 0 }, { 4, 3, 0 }), 1e-9);
  EXPECT_NE(probe->widgetLabel()->text().indexOf("Angle widget: 36.8699 degrees"), -1)
    << probe->widgetLabel()->text().toStdString();

  // Drag the distance widget's second handle with the mouse.
  widgets.setDistancePoints({ 0, 0, 0 }, { 4, 3, 0 });
  const QImage before = test::frame(*window);
  vtkRenderer* renderer = window->view().renderer();
  vtkRenderWindowInteractor* interactor = window->view().interactor();
  const auto from = toDisplay(renderer, 4, 3, 0);
  const auto to = toDisplay(renderer, 2, 3, 0);
  interactor->SetEventInformation(from[0], from[1]);
  interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  for (int step = 1; step <= 4; ++step)
  {
    interactor->SetEventInformation(
      from[0] + (to[0] - from[0]) * step / 4, from[1] + (to[1] - from[1]) * step / 4);
    interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  }
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  // The second handle followed the mouse (vtkPointHandleRepresentation2D places it at the
  // focal plane's depth, so its world position is not on the data plane); the first stays;
  // the shown distance is the handles' new separation.
  const auto moved = widgets.distancePoints();
  EXPECT_NEAR(moved[0][0], 0.0, 1e-9);
  EXPECT_NEAR(moved[0][1], 0.0, 1e-9);
  EXPECT_GT(Measure::distance(moved[1], { 4, 3, 0 }), 0.5);
  EXPECT_NEAR(widgets.distance(), Measure::distance(moved[0], moved[1]), 1e-9);
  EXPECT_GT(std::abs(widgets.distance() - 5.0), 0.1);
  EXPECT_NE(probe->widgetLabel()->text().indexOf(QString::number(widgets.distance(), 'g', 7)), -1)
    << probe->widgetLabel()->text().toStdString();
  EXPECT_GT(test::differingPixels(test::frame(*window), before), 20);
  probe->removeWidgets();
  EXPECT_FALSE(widgets.hasDistance());
  EXPECT_FALSE(widgets.hasAngle());
}

// The mouse modes and the widgets follow the main window's view swap (QVTKOpenGLStereoWidget).
TEST(ExplorationGui, MouseModesFollowTheViewSwap)
{
  auto window = test::makeWindow();
  const NodeId id = test::openAndSelect(*window, Data + "HeadMRVolume.mhd");
  ASSERT_NE(id, NoNode);
  window->action("actionExplorationProbe")->trigger();
  auto* probe = window->findChild<ProbePanel*>("ExplorationProbePanel");
  ASSERT_NE(probe, nullptr);
  probe->pickBox()->setChecked(true);
  ASSERT_TRUE(probe->showDistanceWidget());
  test::frame(*window);
  vtkRenderWindowInteractor* old = window->view().interactor();
  window->action("actionExplorationVolume")->trigger();
  auto* panel = window->findChild<VolumePanel*>("ExplorationVolumePanel");
  ASSERT_NE(panel, nullptr);
  panel->mouseBox()->setChecked(true);
  EXPECT_EQ(panel->observedInteractor(), old);
  EXPECT_EQ(probe->observedInteractor(), old);
  ASSERT_TRUE(window->setStereoView(true));
  test::frame(*window); // the first frame of the new view re-attaches (just after it)
  test::frame(*window);
  vtkRenderWindowInteractor* now = window->view().interactor();
  ASSERT_NE(now, old);
  EXPECT_EQ(probe->observedInteractor(), now);
  EXPECT_EQ(panel->observedInteractor(), now);
  EXPECT_EQ(probe->measureWidgets().interactor(), now);
  EXPECT_TRUE(probe->measureWidgets().hasDistance());
  ASSERT_TRUE(window->setStereoView(false));
  test::frame(*window);
  test::frame(*window);
  EXPECT_EQ(probe->observedInteractor(), window->view().interactor());
  EXPECT_EQ(panel->observedInteractor(), window->view().interactor());
  EXPECT_EQ(probe->measureWidgets().interactor(), window->view().interactor());
}

// Colour dock: "Custom colour map" edits the colours of a surface with the transfer-function
// editor (the section's transfer_function); each edit is one undo step.
TEST(ExplorationGui, ColorCustomColourMapEditUndo)
{
  auto window = test::makeWindow();
  const NodeId id = test::openAndSelect(*window, Data + "ramp.vtp"); // point array "ramp" 0 .. 4
  ASSERT_NE(id, NoNode);
  ColorPanel* panel = colorPanelWithArray(*window, "point:ramp");
  ASSERT_NE(panel, nullptr);
  panel->mapBox()->setCurrentText("viridis");
  ASSERT_FALSE(panel->customMapBox()->isChecked());
  EXPECT_FALSE(panel->mapEditor()->isVisible());

  // Checking the box: one edit, the preset sampled at a few points over the data's range.
  std::size_t count = window->document().undoCount();
  panel->customMapBox()->setChecked(true);
  EXPECT_EQ(window->document().undoCount(), count + 1);
  EXPECT_TRUE(panel->mapEditor()->isVisible());
  ExplorationSection section = sectionOf(*window, id);
  EXPECT_EQ(section.ColorBy, "point:ramp");
  ASSERT_TRUE(section.Transfer);
  const std::size_t sampledPoints = section.Transfer->Colors.size();
  ASSERT_GE(sampledPoints, 2u);
  EXPECT_DOUBLE_EQ(section.Transfer->Colors.front()[0], 0.0);
  EXPECT_DOUBLE_EQ(section.Transfer->Colors.back()[0], 4.0);
  EXPECT_NEAR(section.Transfer->Colors.front()[1], ColorMap::preset("viridis").at(0)[0], 1e-9);

  // A colour point through the editor's API: in the document, and in the mapper's table.
  count = window->document().undoCount();
  panel->mapEditor()->addColorPoint(1.5, 1.0, 0.0, 0.0);
  EXPECT_EQ(window->document().undoCount(), count + 1);
  auto hasRed = [](const ExplorationSection& s)
  {
    return s.Transfer && std::any_of(s.Transfer->Colors.begin(),
                           s.Transfer->Colors.end(),
                           [](const std::array<double, 4>& c) {
                             return c == std::array<double, 4>{ 1.5, 1.0, 0.0, 0.0 };
                           });
  };
  section = sectionOf(*window, id);
  EXPECT_TRUE(hasRed(section));
  EXPECT_EQ(section.Transfer->Colors.size(), sampledPoints + 1);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(window->sceneRenderer().actor(id)->GetMapper());
  ASSERT_NE(mapper, nullptr);
  double rgb[3];
  mapper->GetLookupTable()->GetColor(1.5, rgb);
  EXPECT_GT(rgb[0], 0.9);
  EXPECT_LT(rgb[1], 0.1);

  // Undo removes the point (the box stays checked: the map is still custom).
  window->document().undo();
  section = sectionOf(*window, id);
  EXPECT_FALSE(hasRed(section));
  ASSERT_TRUE(section.Transfer);
  EXPECT_EQ(section.Transfer->Colors.size(), sampledPoints);
  EXPECT_TRUE(panel->customMapBox()->isChecked());

  // Unchecking removes the transfer_function (one edit); undo brings it back.
  count = window->document().undoCount();
  panel->customMapBox()->setChecked(false);
  EXPECT_EQ(window->document().undoCount(), count + 1);
  EXPECT_FALSE(sectionOf(*window, id).Transfer);
  EXPECT_EQ(sectionOf(*window, id).ColorBy, "point:ramp");
  EXPECT_FALSE(panel->mapEditor()->isVisible());
  window->document().undo();
  EXPECT_TRUE(sectionOf(*window, id).Transfer);
  EXPECT_TRUE(panel->customMapBox()->isChecked());
}
