// SPDX-License-Identifier: GPL-3.0-or-later
// The Motion capture dock: load a trial, play, the frame changes; step and scrub; bad files.
#include "../pxGuiTestUtilities.h"
#include "extensions/Mocap/pxMocapChart.h"
#include "extensions/Mocap/pxMocapPanel.h"
#include "pxC3DFile.h"
#include "pxMainWindow.h"
#include "vtkPxMarkerTrialReader.h"

#include <QApplication>
#include <QColor>
#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QPixmap>
#include <QTableWidget>
#include <QTest>
#include <QWheelEvent>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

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

// The charts plot the trial's own samples: every value of the selected marker's x, y, z and
// residual and of the selected analog channel equals the file's (read independently here), and
// the first sample is PROVENANCE.md's (py-c3d and ezc3d agree: 248.5833, 226.8333, 37.4167,
// residual 1.3333). The cursor follows the timeline; trails are the last N frames.
TEST(MocapGui, ChartsAndTrailsShowTheTrialsValues)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<MocapPanel*>("MocapPanel");
  ASSERT_NE(panel, nullptr);
  ASSERT_TRUE(panel->openTrial(trial("Eb015pi.c3d")));
  const parallax::C3DFile file = parallax::readC3D(trial("Eb015pi.c3d").toStdString());
  const parallax::MarkerTrial& points = file.Points;
  ASSERT_EQ(points.Frames, 450u);

  parallax::gui::MocapChart* xyz = panel->coordinateChart();
  ASSERT_EQ(xyz->seriesCount(), 3);
  EXPECT_NEAR(xyz->series(0).Y[0], 248.5833, 1e-3);
  EXPECT_NEAR(xyz->series(1).Y[0], 226.8333, 1e-3);
  EXPECT_NEAR(xyz->series(2).Y[0], 37.4167, 1e-3);
  EXPECT_NEAR(panel->residualChart()->series(0).Y[0], 1.3333, 1e-3);
  int gaps = 0;
  auto sameAsFile = [&](int marker)
  {
    const auto m = static_cast<std::size_t>(marker);
    gaps = 0;
    for (int k = 0; k < 3; ++k)
    {
      const auto& series = xyz->series(k);
      ASSERT_EQ(series.Y.size(), points.Frames);
      for (std::size_t f = 0; f < points.Frames; ++f)
      {
        ASSERT_DOUBLE_EQ(series.X[f], static_cast<double>(f) / 50.0);
        if (!points.valid(f, m))
        {
          ASSERT_TRUE(std::isnan(series.Y[f])) << "invalid sample not a gap at frame " << f;
          gaps += k == 0 ? 1 : 0;
        }
        else
        {
          ASSERT_EQ(series.Y[f], static_cast<double>(points.position(f, m)[k])) << f;
        }
      }
    }
    const auto& residual = panel->residualChart()->series(0);
    for (std::size_t f = 0; f < points.Frames; ++f)
    {
      const float r = points.Residuals[f * points.markerCount() + m];
      if (r < 0.0f)
      {
        ASSERT_TRUE(std::isnan(residual.Y[f]));
      }
      else
      {
        ASSERT_EQ(residual.Y[f], static_cast<double>(r));
      }
    }
  };
  EXPECT_EQ(panel->selectedMarker(), 0);
  sameAsFile(0);
  // A marker with gaps: the gaps stay gaps in the chart (never zeros).
  int withGaps = -1;
  for (std::size_t m = 0; m < points.markerCount() && withGaps < 0; ++m)
  {
    for (std::size_t f = 0; f < points.Frames; ++f)
    {
      if (!points.valid(f, m))
      {
        withGaps = static_cast<int>(m);
        break;
      }
    }
  }
  ASSERT_GE(withGaps, 0) << "PROVENANCE: 226 invalid samples";
  panel->selectMarker(withGaps);
  EXPECT_TRUE(xyz->title().startsWith(
    QString::fromStdString(points.Labels[static_cast<std::size_t>(withGaps)])));
  sameAsFile(withGaps);
  EXPECT_GT(gaps, 0);
  {
    // Drawn (Qt Charts): one QLineSeries per run of valid samples, no point at an invalid
    // sample's time (a gap, not a zero). The chart's first series is the cursor line.
    xyz->resize(480, 200);
    (void)xyz->grab(); // the lines follow the data at the next paint
    auto* view = xyz->findChild<QtCharts::QChartView*>();
    ASSERT_NE(view, nullptr);
    std::vector<double> invalid;
    for (std::size_t f = 0; f < points.Frames; ++f)
    {
      if (!points.valid(f, static_cast<std::size_t>(withGaps)))
      {
        invalid.push_back(xyz->series(0).X[f]);
      }
    }
    const auto all = view->chart()->series();
    int runs = 0;
    std::size_t drawn = 0;
    for (int i = 1; i < all.size(); ++i)
    {
      const auto* line = qobject_cast<QtCharts::QLineSeries*>(all[i]);
      ASSERT_NE(line, nullptr);
      runs += line->count() > 0 ? 1 : 0;
      for (const QPointF& p : line->pointsVector())
      {
        ++drawn;
        ASSERT_TRUE(std::isfinite(p.y()));
        ASSERT_FALSE(std::binary_search(invalid.begin(), invalid.end(), p.x())) << p.x();
      }
    }
    EXPECT_GE(runs, 3);
    EXPECT_EQ(drawn, 3 * (points.Frames - invalid.size())) << "a short trial: every sample";
  }

  // Analog: 16 channels x 1800 samples at 200 Hz.
  ASSERT_EQ(panel->analogChannelCount(), 16);
  panel->selectAnalogChannel(3);
  const auto& analog = panel->analogChart()->series(0);
  ASSERT_EQ(analog.Y.size(), 1800u);
  for (std::size_t s = 0; s < analog.Y.size(); ++s)
  {
    ASSERT_EQ(analog.Y[s], static_cast<double>(file.Analog[s * 16 + 3])) << s;
  }
  EXPECT_DOUBLE_EQ(analog.X[1799], 1799.0 / 200.0);

  // The chart draws its series: pixels in the x series' red, the cursor's red line.
  panel->selectMarker(0);
  xyz->resize(480, 200);
  xyz->setCursorTime(std::numeric_limits<double>::quiet_NaN()); // only the series in red
  const QImage drawn = xyz->grab().toImage();
  drawn.save(QString(PARALLAX_GUI_TEST_OUTPUT_DIR) + "/mocap-chart.png");
  long long red = 0;
  for (int y = 0; y < drawn.height(); ++y)
  {
    for (int x = 0; x < drawn.width(); ++x)
    {
      const QColor c = drawn.pixelColor(x, y);
      red += std::abs(c.red() - 214) < 30 && c.green() < 90 && c.blue() < 90 ? 1 : 0;
    }
  }
  EXPECT_GT(red, 300) << "the x series is not drawn";

  // The cursor follows the timeline.
  panel->setFrame(100);
  EXPECT_DOUBLE_EQ(xyz->cursorTime(), 2.0);
  EXPECT_DOUBLE_EQ(panel->analogChart()->cursorTime(), 2.0);
  EXPECT_EQ(xyz->valueAtCursor(0), static_cast<double>(points.position(100, 0)[0]));
  panel->step(1);
  EXPECT_DOUBLE_EQ(panel->residualChart()->cursorTime(), 2.02);

  // Trails: the last 10 frames (92..101) of every marker, broken at gaps.
  panel->setTrailLength(10);
  vtkPolyData* trails = panel->trails();
  vtkIdType expectedLines = 0;
  for (std::size_t m = 0; m < points.markerCount(); ++m)
  {
    int run = 0;
    for (std::size_t f = 92; f <= 102; ++f)
    {
      if (f <= 101 && points.valid(f, m))
      {
        ++run;
        continue;
      }
      expectedLines += run >= 2 ? 1 : 0;
      run = 0;
    }
  }
  EXPECT_EQ(trails->GetNumberOfLines(), expectedLines);
  for (std::size_t f = 92; f <= 101; ++f)
  {
    ASSERT_TRUE(points.valid(f, 0)) << "marker 0 has a gap at frame " << f;
  }
  vtkNew<vtkIdList> first;
  trails->GetLines()->GetCellAtId(0, first);
  ASSERT_EQ(first->GetNumberOfIds(), 10);
  double end[3];
  trails->GetPoint(first->GetId(9), end);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_FLOAT_EQ(static_cast<float>(end[k]), points.position(101, 0)[k]);
  }
  EXPECT_TRUE(panel->trailActor()->GetVisibility());
  const QImage withTrails = parallax::gui::test::frame(*window);
  panel->setTrailLength(0);
  EXPECT_FALSE(panel->trailActor()->GetVisibility());
  EXPECT_EQ(panel->trails()->GetNumberOfLines(), 0);
  const QImage without = parallax::gui::test::frame(*window);
  EXPECT_GT(parallax::gui::test::differingPixels(withTrails, without), 0);

  // Labels: one per marker at its position in the current frame, hidden where invalid.
  ASSERT_EQ(panel->labelCount(), 26);
  EXPECT_STREQ(panel->labelActor(0)->GetInput(), "RFT1");
  const std::size_t frame = static_cast<std::size_t>(panel->currentFrame());
  double at[3];
  panel->labelActor(0)->GetPosition(at);
  EXPECT_FLOAT_EQ(static_cast<float>(at[0]), points.position(frame, 0)[0]);
  for (int m = 0; m < 26; ++m)
  {
    EXPECT_EQ(
      panel->labelActor(m)->GetVisibility() != 0, points.valid(frame, static_cast<std::size_t>(m)))
      << m;
  }
  const QImage withLabels = parallax::gui::test::frame(*window);
  panel->setLabelsVisible(false);
  EXPECT_FALSE(panel->labelActor(0)->GetVisibility());
  const QImage noLabels = parallax::gui::test::frame(*window);
  EXPECT_GT(parallax::gui::test::differingPixels(withLabels, noLabels), 20);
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

// Several markers and analog channels at once, zoom (wheel), pan (drag) and reset (double
// click); the charts use the samples the 3-D view's reader parsed (the file is read once).
TEST(MocapGui, SeveralSeriesZoomAndPan)
{
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<MocapPanel*>("MocapPanel");
  ASSERT_NE(panel, nullptr);
  ASSERT_TRUE(panel->openTrial(trial("Eb015pi.c3d")));
  EXPECT_EQ(panel->trial(), &panel->reader()->GetFile().Points) << "a second copy of the trial";
  const parallax::C3DFile file = parallax::readC3D(trial("Eb015pi.c3d").toStdString());
  panel->selectMarkers({ 0, 3 });
  ASSERT_EQ(panel->selectedMarkers(), (std::vector<int>{ 0, 3 }));
  auto* xyz = panel->coordinateChart();
  ASSERT_EQ(xyz->seriesCount(), 6);
  EXPECT_EQ(xyz->series(3).Name.toStdString(), file.Points.Labels[3] + " x");
  for (std::size_t f = 0; f < file.Points.Frames; f += 37)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double v = xyz->series(3 + k).Y[f];
      if (file.Points.valid(f, 3))
      {
        EXPECT_FLOAT_EQ(static_cast<float>(v), file.Points.position(f, 3)[k]);
      }
      else
      {
        EXPECT_TRUE(std::isnan(v));
      }
    }
  }
  EXPECT_EQ(panel->residualChart()->seriesCount(), 2);
  panel->selectAnalogChannels({ 1, 2, 5 });
  auto* analog = panel->analogChart();
  ASSERT_EQ(analog->seriesCount(), 3);
  EXPECT_FLOAT_EQ(static_cast<float>(analog->series(2).Y[9]), file.Analog[9 * 16 + 5]);

  // Zoom and pan through the API, then with the mouse.
  xyz->resize(600, 240);
  xyz->show();
  double x0, x1, y0, y1, d0, d1, e0, e1;
  xyz->dataRanges(d0, d1, e0, e1);
  xyz->ranges(x0, x1, y0, y1);
  EXPECT_DOUBLE_EQ(x0, d0);
  EXPECT_DOUBLE_EQ(x1, d1);
  xyz->zoom(2.0, 4.0);
  xyz->ranges(x0, x1, y0, y1);
  EXPECT_NEAR(x1 - x0, 0.5 * (d1 - d0), 1e-9);
  {
    // The chart's time axis shows the zoomed view once drawn.
    (void)xyz->grab();
    auto* view = xyz->findChild<QtCharts::QChartView*>();
    ASSERT_NE(view, nullptr);
    const auto axes = view->chart()->axes(Qt::Horizontal);
    ASSERT_EQ(axes.size(), 1);
    const auto* time = qobject_cast<QtCharts::QValueAxis*>(axes.front());
    ASSERT_NE(time, nullptr);
    EXPECT_DOUBLE_EQ(time->min(), x0);
    EXPECT_DOUBLE_EQ(time->max(), x1);
  }
  EXPECT_NEAR((4.0 - x0) / (x1 - x0), (4.0 - d0) / (d1 - d0), 1e-9); // 4 s stays in place
  xyz->pan(1.0, 0.0);
  double p0, p1;
  xyz->ranges(p0, p1, y0, y1);
  EXPECT_NEAR(p0, x0 + 1.0, 1e-9);
  xyz->resetView();
  EXPECT_FALSE(xyz->isZoomed());
  const QRectF plot = xyz->plotArea();
  const QPointF centre = plot.center();
  QWheelEvent wheel(centre,
    QPointF(xyz->mapToGlobal(centre.toPoint())),
    QPoint(),
    QPoint(0, 240),
    Qt::NoButton,
    Qt::NoModifier,
    Qt::NoScrollPhase,
    false);
  QApplication::sendEvent(xyz, &wheel);
  xyz->ranges(x0, x1, y0, y1);
  EXPECT_TRUE(xyz->isZoomed());
  EXPECT_NEAR(x1 - x0, (d1 - d0) / (1.25 * 1.25), 1e-9);
  // Dragging right by a tenth of the plot shows earlier times by a tenth of the span.
  const QPointF to = centre + QPointF(plot.width() / 10.0, 0.0);
  QMouseEvent press(
    QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(xyz, &press);
  QMouseEvent move(QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(xyz, &move);
  QMouseEvent release(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(xyz, &release);
  xyz->ranges(p0, p1, y0, y1);
  EXPECT_NEAR(p0 - x0, -(x1 - x0) / 10.0, 1e-6);
  QTest::mouseDClick(xyz, Qt::LeftButton, Qt::NoModifier, centre.toPoint());
  xyz->ranges(x0, x1, y0, y1);
  EXPECT_FALSE(xyz->isZoomed());
  EXPECT_DOUBLE_EQ(x0, d0);
  EXPECT_DOUBLE_EQ(x1, d1);
  // A zoomed chart stays zoomed when the chosen markers change.
  xyz->zoom(4.0, 2.0);
  panel->selectMarker(1);
  EXPECT_TRUE(xyz->isZoomed());
  EXPECT_EQ(xyz->seriesCount(), 3);
}

// Long series (a 100 MB trial): 10 series x 50000 samples with gaps fill and draw quickly;
// the QLineSeries hold at most four samples per pixel column, the gaps stay gaps. Prints the
// times (docs/benchmarks/Mocap.md).
TEST(MocapGui, LongSeriesFillQuickly)
{
  parallax::gui::MocapChart chart;
  chart.resize(800, 300);
  chart.show();
  std::vector<parallax::gui::MocapChart::Series> data;
  for (int s = 0; s < 10; ++s)
  {
    parallax::gui::MocapChart::Series series{
      QStringLiteral("s%1").arg(s), QColor::fromHsv(36 * s, 200, 200), {}, {}
    };
    for (int k = 0; k < 50000; ++k)
    {
      series.X.push_back(k / 200.0);
      series.Y.push_back(k % 5000 < 20 && k > 0 ? std::nan("") : std::sin(k * 0.001 + s) * 100.0);
    }
    data.push_back(std::move(series));
  }
  QElapsedTimer timer;
  timer.start();
  for (auto& s : data)
  {
    chart.addSeries(s);
  }
  const qint64 fill = timer.elapsed();
  (void)chart.grab();
  const qint64 paint = timer.elapsed() - fill;
  std::printf("[ timing   ] fill %lld ms, first paint %lld ms\n",
    static_cast<long long>(fill),
    static_cast<long long>(paint));
  EXPECT_LT(fill + paint, 5000) << "the chart is slow to fill";
  auto* view = chart.findChild<QtCharts::QChartView*>();
  ASSERT_NE(view, nullptr);
  const auto all = view->chart()->series();
  std::size_t points = 0;
  int runs = 0;
  for (int i = 1; i < all.size(); ++i)
  {
    const auto* line = qobject_cast<QtCharts::QLineSeries*>(all[i]);
    ASSERT_NE(line, nullptr);
    points += static_cast<std::size_t>(line->count());
    runs += line->count() > 0 ? 1 : 0;
    for (const QPointF& p : line->pointsVector())
    {
      ASSERT_TRUE(std::isfinite(p.y()));
    }
  }
  EXPECT_EQ(runs, 10 * 11) << "10 gaps: 11 runs per series";
  EXPECT_LE(points, 10u * 4u * 800u) << "at most 4 samples per pixel column";
  EXPECT_GT(points, 10u * 800u);
}

// The C3D ROTATION group in the 3-D view: three axis lines per valid pose at the frame; the
// pelvis at sample 100 (ezc3d 1.7.2's matrix, TestC3DReader) at its translation, its x axis
// along the matrix's first column.
TEST(MocapGui, RotationsAreDrawnAsAxes)
{
  const std::string path =
    std::string(PARALLAX_MOCAP_SHARED_DIR) + "/mocap/ezc3d-testFiles/C3DRotationExample.c3d";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << "shared data file absent: " << path;
  }
  auto window = parallax::gui::test::makeWindow();
  auto* panel = window->findChild<MocapPanel*>("MocapPanel");
  ASSERT_NE(panel, nullptr);
  ASSERT_TRUE(panel->openTrial(QString::fromStdString(path)));
  EXPECT_EQ(panel->frameCount(), 340);
  panel->setRotationAxisLength(100.0);
  panel->setFrame(100);
  EXPECT_TRUE(panel->rotationActor()->GetVisibility());
  const parallax::C3DRotations& r = panel->reader()->GetFile().Rotations;
  std::size_t valid = 0;
  for (std::size_t k = 0; k < r.count(); ++k)
  {
    valid += r.valid(100, k) ? 1 : 0;
  }
  vtkPolyData* axes = panel->rotationAxes();
  EXPECT_EQ(axes->GetNumberOfLines(), static_cast<vtkIdType>(3 * valid));
  const double origin[3] = { -273.2303162, 693.9060059, 922.7565918 };
  const double xAxis[3] = { 0.9988728, -0.0474468, 0.0014194 };
  bool found = false;
  vtkNew<vtkIdList> ids;
  axes->GetLines()->InitTraversal();
  while (axes->GetLines()->GetNextCell(ids))
  {
    double a[3], b[3];
    axes->GetPoint(ids->GetId(0), a);
    axes->GetPoint(ids->GetId(1), b);
    if (std::abs(a[0] - origin[0]) < 1e-2 && std::abs(a[1] - origin[1]) < 1e-2 &&
        std::abs(b[0] - a[0] - 100.0 * xAxis[0]) < 1e-2 &&
        std::abs(b[1] - a[1] - 100.0 * xAxis[1]) < 1e-2 &&
        std::abs(b[2] - a[2] - 100.0 * xAxis[2]) < 1e-2)
    {
      found = true;
    }
  }
  EXPECT_TRUE(found) << "no pelvis x axis at frame 101";
  // A marker trial has no rotations: the axes are hidden.
  ASSERT_TRUE(panel->openTrial(trial("MyCube.c3d")));
  EXPECT_FALSE(panel->rotationActor()->GetVisibility());
}
} // namespace
