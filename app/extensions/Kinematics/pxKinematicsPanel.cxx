// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxKinematicsPanel.h"

#include "extensions/Mocap/pxMocapChart.h"
#include "extensions/Mocap/pxMocapPanel.h"
#include "pxError.h"
#include "pxGuiReporter.h"
#include "pxMainWindow.h"
#include "pxMarkerTrial.h"
#include "pxRenderView.h"
#include "pxSegmentDefinition.h"
#include "pxSegmentFitter.h"
#include "vtkPxSegmentAxesSource.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace parallax
{
namespace gui
{
struct KinematicsPanel::Result
{
  MarkerTrial Trial;
  SegmentSet Set;
  std::vector<SegmentTrajectory> Fits;
};

KinematicsPanel::KinematicsPanel(MainWindow& window)
  : QDockWidget(tr("Segments"), &window)
  , Window(window)
{
  this->setObjectName("KinematicsPanel");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* fitButton = new QPushButton(tr("Fit segments..."), body);
  fitButton->setObjectName("fitSegmentsButton");
  fitButton->setToolTip(tr("Choose a static trial, a dynamic trial and a segment file"));
  layout->addWidget(fitButton);
  this->Status = new QLabel(tr("No fit yet"), body);
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);
  auto* frameRow = new QHBoxLayout();
  frameRow->addWidget(new QLabel(tr("Frame"), body));
  this->Frame = new QSpinBox(body);
  this->Frame->setObjectName("segmentFrame");
  this->Frame->setEnabled(false);
  frameRow->addWidget(this->Frame, 1);
  layout->addLayout(frameRow);
  this->Table = new QTableWidget(0, 6, body);
  this->Table->setObjectName("segmentTable");
  this->Table->setHorizontalHeaderLabels({ tr("Segment"),
    tr("Markers"),
    tr("Valid"),
    tr("Degenerate"),
    tr("Mean RMS"),
    tr("RMS (frame)") });
  this->Table->horizontalHeader()->setStretchLastSection(true);
  this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(this->Table, 1);
  this->Chart = new MocapChart(body);
  this->Chart->setObjectName("segmentResidualChart");
  this->Chart->setTitle(tr("Segment residuals"));
  layout->addWidget(this->Chart, 1);
  this->setWidget(body);

  auto* mapper = vtkPolyDataMapper::New();
  mapper->SetInputConnection(this->Axes->GetOutputPort());
  this->Actor->SetMapper(mapper);
  mapper->Delete();
  this->Actor->GetProperty()->SetLineWidth(3.0f);
  this->Actor->GetProperty()->LightingOff();
  this->Actor->SetVisibility(false);
  this->Actor->SetPickable(false);
  this->Renderer = window.view().renderer();
  this->Renderer->AddActor(this->Actor);

  connect(fitButton, &QPushButton::clicked, this, &KinematicsPanel::fitInteractively);
  connect(this->Frame,
    QOverload<int>::of(&QSpinBox::valueChanged),
    this,
    [this](int frame)
    {
      this->showFrame();
      // The Frame box moves the shared timeline too.
      if (this->Timeline && this->Timeline->currentFrame() != frame &&
          frame < this->Timeline->frameCount())
      {
        this->Timeline->setFrame(frame);
      }
    });
}

KinematicsPanel::~KinematicsPanel()
{
  if (this->Renderer)
  {
    this->Renderer->RemoveActor(this->Actor);
  }
}

void KinematicsPanel::fitInteractively()
{
  this->show();
  this->raise();
  const QString trials = tr("Marker trials (*.c3d *.C3D *.trc *.csv);;All files (*)");
  const QString still =
    QFileDialog::getOpenFileName(this, tr("Static (reference) trial"), {}, trials);
  if (still.isEmpty())
  {
    return;
  }
  const QString dynamic = QFileDialog::getOpenFileName(this, tr("Dynamic trial"), {}, trials);
  if (dynamic.isEmpty())
  {
    return;
  }
  const QString segments = QFileDialog::getOpenFileName(
    this, tr("Segment definitions"), {}, tr("Segment definitions (*.json);;All files (*)"));
  if (!segments.isEmpty())
  {
    this->fit(still, dynamic, segments);
  }
}

bool KinematicsPanel::fit(const QString& staticTrial,
  const QString& dynamicTrial,
  const QString& segments)
{
  this->show();
  this->raise();
  auto result = std::make_unique<Result>();
  try
  {
    result->Set = SegmentSet::read(segments.toStdString());
    std::vector<std::string> warnings;
    const MarkerTrial still = readMarkerTrial(staticTrial.toStdString(), &warnings);
    result->Trial = readMarkerTrial(dynamicTrial.toStdString(), &warnings);
    for (const std::string& w : warnings)
    {
      this->Window.reporter().warning(w);
    }
    for (const SegmentDefinition& def : result->Set.Segments)
    {
      const SegmentModel model =
        SegmentModel::fromStatic(still, def, {}, staticTrial.toStdString());
      result->Fits.push_back(fitSegment(result->Trial, model, {}, dynamicTrial.toStdString()));
    }
  }
  catch (const Error& e)
  {
    this->Window.reporter().error(e.what());
    this->Status->setText(tr("Fit failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  this->Fitted = std::move(result);
  const MarkerTrial& trial = this->Fitted->Trial;
  // Axes a tenth of a metre long in the trial's unit.
  this->Axes->SetAxisLength(trial.Units == "m" ? 0.1 : (trial.Units == "cm" ? 10.0 : 100.0));
  this->Table->setRowCount(static_cast<int>(this->Fitted->Fits.size()));
  for (std::size_t s = 0; s < this->Fitted->Fits.size(); ++s)
  {
    const SegmentTrajectory& t = this->Fitted->Fits[s];
    const SegmentDefinition& def = this->Fitted->Set.Segments[s];
    QStringList markers;
    for (const std::string& m : def.Markers)
    {
      markers << QString::fromStdString(m);
    }
    std::size_t degenerate = 0;
    double sum = 0.0;
    for (const RigidFit& f : t.Frames)
    {
      degenerate += f.Valid && f.Degenerate ? 1 : 0;
      sum += f.Valid ? f.Rms * f.Rms : 0.0;
    }
    const std::size_t valid = t.validFrames();
    const int row = static_cast<int>(s);
    this->Table->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(t.Segment)));
    this->Table->setItem(row, 1, new QTableWidgetItem(markers.join(", ")));
    this->Table->setItem(row, 2, new QTableWidgetItem(QString::number(valid)));
    this->Table->setItem(row, 3, new QTableWidgetItem(QString::number(degenerate)));
    this->Table->setItem(row,
      4,
      new QTableWidgetItem(valid ? QString::number(std::sqrt(sum / valid), 'f', 3) : tr("-")));
    this->Table->setItem(row, 5, new QTableWidgetItem());
  }
  this->Status->setText(tr("%1 segments fitted to %2 (%3 frames, %4)")
                          .arg(this->Fitted->Fits.size())
                          .arg(QFileInfo(dynamicTrial).fileName())
                          .arg(trial.Frames)
                          .arg(QString::fromStdString(trial.Units)));
  this->Frame->blockSignals(true);
  this->Frame->setRange(0, std::max(0, static_cast<int>(trial.Frames) - 1));
  this->Frame->setValue(0);
  this->Frame->blockSignals(false);
  this->Frame->setEnabled(trial.Frames > 0);
  this->Actor->SetVisibility(true);
  this->Chart->clear();
  const QColor colors[] = { QColor(31, 119, 180),
    QColor(255, 127, 14),
    QColor(44, 160, 44),
    QColor(214, 39, 40),
    QColor(148, 103, 189),
    QColor(140, 86, 75),
    QColor(227, 119, 194),
    QColor(127, 127, 127) };
  for (std::size_t s = 0; s < this->Fitted->Fits.size(); ++s)
  {
    const SegmentTrajectory& t = this->Fitted->Fits[s];
    MocapChart::Series series{ QString::fromStdString(t.Segment), colors[s % 8], {}, {} };
    for (std::size_t f = 0; f < t.Frames.size(); ++f)
    {
      series.X.push_back(trial.time(f));
      series.Y.push_back(
        t.Frames[f].Valid ? t.Frames[f].Rms : std::numeric_limits<double>::quiet_NaN());
    }
    this->Chart->addSeries(std::move(series));
  }
  this->Chart->setTitle(tr("Segment residuals (rms, %1)").arg(QString::fromStdString(trial.Units)));
  this->Chart->setValueLabel(QString::fromStdString(trial.Units));
  this->showFrame();
  this->followTimeline(dynamicTrial);
  this->Window.reporter().info(this->Status->text().toStdString());
  return true;
}

void KinematicsPanel::followTimeline(const QString& dynamicTrial)
{
  auto* timeline = this->Window.findChild<MocapPanel*>(QStringLiteral("MocapPanel"));
  if (!timeline)
  {
    return; // a build without the Motion capture dock: the Frame box alone
  }
  if (timeline != this->Timeline)
  {
    QObject::disconnect(this->TimelineConnection);
    this->Timeline = timeline;
    this->TimelineConnection = connect(timeline,
      &MocapPanel::frameChanged,
      this,
      [this](int frame, double)
      {
        if (this->Fitted && frame >= 0 && frame < this->frameCount())
        {
          this->setFrame(frame);
        }
      });
  }
  std::error_code ec;
  const bool same =
    !timeline->filePath().isEmpty() &&
    std::filesystem::equivalent(timeline->filePath().toStdString(), dynamicTrial.toStdString(), ec);
  if (!same && !timeline->openTrial(dynamicTrial))
  {
    return;
  }
  this->setFrame(std::min(timeline->currentFrame(), std::max(0, this->frameCount() - 1)));
}

MocapPanel* KinematicsPanel::timeline() const
{
  return this->Timeline.data();
}

bool KinematicsPanel::pose(int segment, int frame, double R[9], double p[3], double& rms) const
{
  if (!this->Fitted || segment < 0 || frame < 0 ||
      static_cast<std::size_t>(segment) >= this->Fitted->Fits.size() ||
      static_cast<std::size_t>(frame) >=
        this->Fitted->Fits[static_cast<std::size_t>(segment)].Frames.size())
  {
    return false;
  }
  const RigidFit& fit =
    this->Fitted->Fits[static_cast<std::size_t>(segment)].Frames[static_cast<std::size_t>(frame)];
  for (int i = 0; i < 9; ++i)
  {
    R[i] = fit.R[i];
  }
  for (int i = 0; i < 3; ++i)
  {
    p[i] = fit.p[i];
  }
  rms = fit.Rms;
  return fit.Valid;
}

void KinematicsPanel::setFrame(int frame)
{
  this->Frame->setValue(frame);
}

int KinematicsPanel::currentFrame() const
{
  return this->Frame->value();
}

int KinematicsPanel::frameCount() const
{
  return this->Fitted ? static_cast<int>(this->Fitted->Trial.Frames) : 0;
}

void KinematicsPanel::showFrame()
{
  if (!this->Fitted || this->Fitted->Trial.Frames == 0)
  {
    return;
  }
  const auto f = static_cast<std::size_t>(this->Frame->value());
  this->Axes->ClearPoses();
  for (std::size_t s = 0; s < this->Fitted->Fits.size(); ++s)
  {
    const RigidFit& fit = this->Fitted->Fits[s].Frames[f];
    this->Axes->AddPose(fit.R, fit.p, fit.Valid);
    if (QTableWidgetItem* item = this->Table->item(static_cast<int>(s), 5))
    {
      item->setText(
        fit.Valid ? QString::number(fit.Rms, 'f', 3) + (fit.Degenerate ? "*" : "") : tr("invalid"));
    }
  }
  this->Chart->setCursorTime(this->Fitted->Trial.time(f));
  this->Window.requestRender();
}
} // namespace gui
} // namespace parallax
