// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMocapPanel.h"

#include "pxC3DFile.h"
#include "pxGuiReporter.h"
#include "pxMainWindow.h"
#include "pxMarkerTrial.h"
#include "pxMocapChart.h"
#include "pxRenderView.h"
#include "vtkPxBvhReader.h"
#include "vtkPxMarkerTrialReader.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax
{
namespace gui
{
MocapPanel::MocapPanel(MainWindow& window)
  : QDockWidget(tr("Motion capture"), &window)
  , Window(window)
{
  this->setObjectName("MocapPanel");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  this->FileText = new QLabel(tr("No trial open (Tools > Open motion-capture trial...)"), body);
  this->FileText->setWordWrap(true);
  layout->addWidget(this->FileText);

  auto* controls = new QHBoxLayout();
  auto* back = new QPushButton(tr("<"), body);
  back->setObjectName("MocapStepBack");
  back->setToolTip(tr("Previous frame"));
  this->PlayButton = new QPushButton(tr("Play"), body);
  this->PlayButton->setObjectName("MocapPlay");
  auto* forward = new QPushButton(tr(">"), body);
  forward->setObjectName("MocapStepForward");
  forward->setToolTip(tr("Next frame"));
  this->Speed = new QDoubleSpinBox(body);
  this->Speed->setObjectName("MocapSpeed");
  this->Speed->setRange(0.05, 8.0);
  this->Speed->setSingleStep(0.25);
  this->Speed->setValue(1.0);
  this->Speed->setSuffix(QStringLiteral("x"));
  this->Speed->setToolTip(tr("Playback speed"));
  this->Loop = new QCheckBox(tr("Loop"), body);
  this->Loop->setObjectName("MocapLoop");
  this->Loop->setChecked(true);
  controls->addWidget(back);
  controls->addWidget(this->PlayButton);
  controls->addWidget(forward);
  controls->addWidget(this->Speed);
  controls->addWidget(this->Loop);
  layout->addLayout(controls);

  this->Slider = new QSlider(Qt::Horizontal, body);
  this->Slider->setObjectName("MocapTimeline");
  this->Slider->setEnabled(false);
  layout->addWidget(this->Slider);
  this->FrameText = new QLabel(body);
  this->FrameText->setObjectName("MocapFrameLabel");
  layout->addWidget(this->FrameText);

  this->Table = new QTableWidget(0, 5, body);
  this->Table->setObjectName("MocapMarkerTable");
  this->Table->setHorizontalHeaderLabels({ tr("Label"), tr("Valid"), tr("X"), tr("Y"), tr("Z") });
  this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  this->Table->verticalHeader()->setVisible(false);
  this->Table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  this->Table->setMinimumHeight(60);

  auto* choices = new QHBoxLayout();
  // Several markers / channels at once (Ctrl- or Shift-click), charted together.
  this->MarkerChoice = new QListWidget(body);
  this->MarkerChoice->setObjectName("MocapChartMarker");
  this->MarkerChoice->setSelectionMode(QAbstractItemView::ExtendedSelection);
  this->MarkerChoice->setToolTip(
    tr("The markers whose coordinates and residuals are charted (Ctrl/Shift: several)"));
  this->AnalogChoice = new QListWidget(body);
  this->AnalogChoice->setObjectName("MocapChartAnalog");
  this->AnalogChoice->setSelectionMode(QAbstractItemView::ExtendedSelection);
  this->AnalogChoice->setToolTip(tr("The analog channels that are charted (Ctrl/Shift: several)"));
  for (QListWidget* list : { this->MarkerChoice, this->AnalogChoice })
  {
    list->setMaximumWidth(160);
    list->setMinimumHeight(60);
  }
  choices->addWidget(new QLabel(tr("Trail"), body));
  this->TrailFrames = new QSpinBox(body);
  this->TrailFrames->setObjectName("MocapTrailFrames");
  this->TrailFrames->setRange(0, 100000);
  this->TrailFrames->setValue(30);
  this->TrailFrames->setSuffix(tr(" frames"));
  this->TrailFrames->setToolTip(tr("Marker trails: the last N frames as lines (0: off)"));
  choices->addWidget(this->TrailFrames);
  this->ShowLabels = new QCheckBox(tr("Labels"), body);
  this->ShowLabels->setObjectName("MocapLabels");
  this->ShowLabels->setChecked(true);
  this->ShowLabels->setToolTip(tr("Marker labels in the 3D view"));
  choices->addWidget(this->ShowLabels);
  layout->addLayout(choices);

  this->Charts = new QTabWidget(body);
  this->Charts->setObjectName("MocapCharts");
  this->CoordinateChart = new MocapChart(this->Charts);
  this->CoordinateChart->setObjectName("MocapCoordinateChart");
  this->ResidualChart = new MocapChart(this->Charts);
  this->ResidualChart->setObjectName("MocapResidualChart");
  this->AnalogChart = new MocapChart(this->Charts);
  this->AnalogChart->setObjectName("MocapAnalogChart");
  this->Charts->addTab(this->CoordinateChart, tr("Coordinates"));
  this->Charts->addTab(this->ResidualChart, tr("Residual"));
  this->Charts->addTab(this->AnalogChart, tr("Analog"));
  for (MocapChart* chart : { this->CoordinateChart, this->ResidualChart, this->AnalogChart })
  {
    chart->setToolTip(tr("Wheel: zoom time (Ctrl: values); drag: pan; double click: reset"));
  }
  auto* lists = new QWidget(body);
  auto* listLayout = new QVBoxLayout(lists);
  listLayout->setContentsMargins(0, 0, 0, 0);
  listLayout->addWidget(new QLabel(tr("Markers"), lists));
  listLayout->addWidget(this->MarkerChoice, 2);
  listLayout->addWidget(new QLabel(tr("Analog"), lists));
  listLayout->addWidget(this->AnalogChoice, 1);
  auto* split = new QSplitter(Qt::Horizontal, body);
  split->addWidget(this->Table);
  split->addWidget(lists);
  split->addWidget(this->Charts);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 0);
  split->setStretchFactor(2, 2);
  layout->addWidget(split, 1);
  this->setWidget(body);

  this->Timer = new QTimer(this);
  connect(this->Timer, &QTimer::timeout, this, [this] { this->advance(); });
  connect(this->PlayButton,
    &QPushButton::clicked,
    this,
    [this] { this->isPlaying() ? this->pause() : this->play(); });
  connect(back, &QPushButton::clicked, this, [this] { this->step(-1); });
  connect(this->MarkerChoice,
    &QListWidget::itemSelectionChanged,
    this,
    [this] { this->updateMarkerCharts(); });
  connect(this->AnalogChoice,
    &QListWidget::itemSelectionChanged,
    this,
    [this] { this->updateAnalogChart(); });
  connect(this->TrailFrames,
    QOverload<int>::of(&QSpinBox::valueChanged),
    this,
    [this](int)
    {
      this->updateTrails();
      this->Window.requestRender();
    });
  connect(this->ShowLabels,
    &QCheckBox::toggled,
    this,
    [this](bool)
    {
      this->updateLabels(this->Reader->GetOutput());
      this->Window.requestRender();
    });
  connect(this->Table,
    &QTableWidget::cellClicked,
    this,
    [this](int row, int) { this->selectMarker(row); });
  connect(forward, &QPushButton::clicked, this, [this] { this->step(1); });
  connect(this->Slider,
    &QSlider::valueChanged,
    this,
    [this](int value)
    {
      if (value != this->Frame)
      {
        this->setFrame(value);
      }
    });
  connect(this->Speed,
    QOverload<double>::of(&QDoubleSpinBox::valueChanged),
    this,
    [this](double)
    {
      if (this->isPlaying())
      {
        this->play(); // new interval
      }
    });

  this->Reader = vtkSmartPointer<vtkPxMarkerTrialReader>::New();
  this->Reader->ReadTablesOff();
  this->Mapper->SetInputConnection(this->Reader->GetOutputPort(0));
  this->Mapper->ScalarVisibilityOff();
  this->Actor->SetMapper(this->Mapper);
  this->Actor->GetProperty()->SetRepresentationToPoints();
  this->Actor->GetProperty()->SetPointSize(8.0f);
  this->Actor->GetProperty()->RenderPointsAsSpheresOn();
  this->Actor->GetProperty()->SetColor(1.0, 0.75, 0.2);
  this->Actor->VisibilityOff();
  this->SkeletonMapper->SetInputConnection(this->Skeleton->GetOutputPort());
  this->SkeletonMapper->ScalarVisibilityOff();
  this->SkeletonActor->SetMapper(this->SkeletonMapper);
  this->SkeletonActor->GetProperty()->SetLineWidth(3.0f);
  this->SkeletonActor->GetProperty()->SetColor(0.4, 0.8, 1.0);
  this->SkeletonActor->VisibilityOff();
  this->TrailMapper->SetInputData(this->Trails);
  this->TrailMapper->ScalarVisibilityOff();
  this->TrailActor->SetMapper(this->TrailMapper);
  this->TrailActor->GetProperty()->SetLineWidth(2.0f);
  this->TrailActor->GetProperty()->SetColor(0.95, 0.55, 0.15);
  this->TrailActor->GetProperty()->LightingOff();
  this->TrailActor->SetPickable(false);
  this->TrailActor->VisibilityOff();
  this->RotationMapper->SetInputData(this->RotationAxes);
  this->RotationMapper->SetScalarModeToUseCellData();
  this->RotationActor->SetMapper(this->RotationMapper);
  this->RotationActor->GetProperty()->SetLineWidth(3.0f);
  this->RotationActor->GetProperty()->LightingOff();
  this->RotationActor->SetPickable(false);
  this->RotationActor->VisibilityOff();
}

MocapPanel::~MocapPanel()
{
  // The view may be gone already (the window destroys its children in any order); the
  // renderer is kept alive by the smart pointer.
  if (this->Renderer)
  {
    this->Renderer->RemoveActor(this->Actor);
    this->Renderer->RemoveActor(this->SkeletonActor);
    this->Renderer->RemoveActor(this->TrailActor);
    this->Renderer->RemoveActor(this->RotationActor);
    for (const auto& label : this->Labels)
    {
      this->Renderer->RemoveActor(label);
    }
  }
}

vtkPxMarkerTrialReader* MocapPanel::reader() const
{
  return this->Reader;
}

const MarkerTrial* MocapPanel::trial() const
{
  return this->HasTrial ? &this->Reader->GetFile().Points : nullptr;
}

bool MocapPanel::openTrial(const QString& path)
{
  this->pause();
  this->show();
  this->raise();
  // The one parse of the file: the reader keeps it, the charts, trails and table use its
  // samples (GetFile()); a file that fails leaves the open trial as it is.
  auto reader = vtkSmartPointer<vtkPxMarkerTrialReader>::New();
  reader->SetFileName(path.toStdString().c_str());
  reader->ReadTablesOff();
  const int warnings = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  reader->UpdateInformation();
  vtkObject::SetGlobalWarningDisplay(warnings);
  if (!reader->GetLastError().empty())
  {
    this->Window.reporter().error(reader->GetLastError());
    this->FileText->setText(QString::fromStdString(reader->GetLastError()));
    return false;
  }
  const C3DFile& file = reader->GetFile();
  if (file.Points.Frames == 0 && file.Rotations.Samples == 0)
  {
    this->Window.reporter().error(path.toStdString() + ": the trial has no frames");
    this->FileText->setText(tr("%1: the trial has no frames").arg(path));
    return false;
  }
  this->Reader = reader;
  this->Mapper->SetInputConnection(this->Reader->GetOutputPort(0));
  this->HasTrial = true;
  this->Path = path;
  for (const auto& w : this->Reader->GetWarnings())
  {
    this->Window.reporter().warning(path.toStdString() + ": " + w);
  }
  vtkInformation* info = this->Reader->GetOutputInformation(0);
  this->Times.clear();
  if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const int n = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* steps = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    this->Times.assign(steps, steps + n);
  }
  this->Frames = static_cast<int>(this->Reader->GetNumberOfFrames());
  this->Rate = this->Times.size() > 1 && this->Times[1] > this->Times[0]
                 ? 1.0 / (this->Times[1] - this->Times[0])
                 : 0.0;
  QString summary = tr("%1: %2 markers, %3 frames at %4 Hz")
                      .arg(QFileInfo(path).fileName())
                      .arg(this->Reader->GetNumberOfMarkers())
                      .arg(this->Frames)
                      .arg(this->Rate);
  if (!file.Rotations.empty())
  {
    summary += tr(", %1 rotations").arg(file.Rotations.count());
  }
  this->FileText->setText(summary);
  this->Slider->setEnabled(this->Frames > 0);
  this->Slider->setRange(0, std::max(0, this->Frames - 1));
  if (!this->Renderer)
  {
    this->Renderer = this->Window.view().renderer();
    this->Renderer->AddActor(this->Actor);
    this->Renderer->AddActor(this->SkeletonActor);
    this->Renderer->AddActor(this->TrailActor);
    this->Renderer->AddActor(this->RotationActor);
  }
  this->Actor->VisibilityOn();
  for (const auto& label : this->Labels)
  {
    this->Renderer->RemoveActor(label);
  }
  this->Labels.clear();
  for (const std::string& name : file.Points.Labels)
  {
    vtkNew<vtkBillboardTextActor3D> label;
    label->SetInput(name.c_str());
    label->GetTextProperty()->SetFontSize(12);
    label->GetTextProperty()->SetColor(1.0, 0.9, 0.6);
    label->SetDisplayOffset(6, 6);
    label->SetPickable(false);
    label->VisibilityOff();
    this->Renderer->AddActor(label);
    this->Labels.emplace_back(label.GetPointer());
  }
  {
    const QSignalBlocker blockMarkers(this->MarkerChoice);
    const QSignalBlocker blockAnalog(this->AnalogChoice);
    this->MarkerChoice->clear();
    for (const std::string& label : file.Points.Labels)
    {
      this->MarkerChoice->addItem(QString::fromStdString(label));
    }
    if (this->MarkerChoice->count() > 0)
    {
      this->MarkerChoice->item(0)->setSelected(true);
    }
    this->AnalogChoice->clear();
    for (const std::string& label : file.AnalogLabels)
    {
      this->AnalogChoice->addItem(QString::fromStdString(label));
    }
    if (this->AnalogChoice->count() > 0)
    {
      this->AnalogChoice->item(0)->setSelected(true);
    }
    this->AnalogChoice->setEnabled(!file.AnalogLabels.empty());
  }
  for (MocapChart* chart : { this->CoordinateChart, this->ResidualChart, this->AnalogChart })
  {
    chart->resetView();
  }
  this->updateMarkerCharts();
  this->updateAnalogChart();
  this->IsBvh = QFileInfo(path).suffix().toLower() == QLatin1String("bvh");
  if (this->IsBvh)
  {
    this->Skeleton->SetFileName(path.toStdString().c_str());
  }
  this->SkeletonActor->SetVisibility(this->IsBvh);
  this->Frame = -1;
  this->setFrame(0);
  this->Renderer->ResetCamera();
  this->Window.requestRender();
  return true;
}

void MocapPanel::setFrame(int frame)
{
  if (this->Frames <= 0)
  {
    return;
  }
  frame = std::clamp(frame, 0, this->Frames - 1);
  if (frame == this->Frame)
  {
    return;
  }
  this->Frame = frame;
  this->showFrame();
}

void MocapPanel::showFrame()
{
  const double t = this->Frame < static_cast<int>(this->Times.size())
                     ? this->Times[static_cast<std::size_t>(this->Frame)]
                     : 0.0;
  this->Reader->UpdateTimeStep(t);
  if (this->IsBvh)
  {
    this->Skeleton->UpdateTimeStep(t);
  }
  vtkPolyData* markers = this->Reader->GetOutput();
  const vtkIdType n = markers->GetNumberOfPoints();
  auto* labels = vtkStringArray::SafeDownCast(markers->GetPointData()->GetAbstractArray("Label"));
  vtkDataArray* valid = markers->GetPointData()->GetArray("Valid");
  vtkDataArray* fileFrame = markers->GetFieldData()->GetArray("Frame");
  this->Table->setRowCount(static_cast<int>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const bool ok = valid && valid->GetTuple1(i) > 0.5;
    double p[3];
    markers->GetPoint(i, p);
    const int row = static_cast<int>(i);
    auto set = [&](int column, const QString& text)
    {
      QTableWidgetItem* item = this->Table->item(row, column);
      if (!item)
      {
        item = new QTableWidgetItem();
        this->Table->setItem(row, column, item);
      }
      item->setText(text);
    };
    set(0, labels ? QString::fromStdString(labels->GetValue(i)) : QString::number(i + 1));
    set(1, ok ? tr("yes") : tr("no"));
    for (int k = 0; k < 3; ++k)
    {
      set(2 + k, ok ? QString::number(p[k], 'f', 2) : QString());
    }
  }
  this->FrameText->setText(tr("Frame %1 (%2 of %3), t = %4 s")
                             .arg(fileFrame ? static_cast<long long>(fileFrame->GetTuple1(0))
                                            : static_cast<long long>(this->Frame + 1))
                             .arg(this->Frame + 1)
                             .arg(this->Frames)
                             .arg(t, 0, 'f', 3));
  {
    const QSignalBlocker block(this->Slider);
    this->Slider->setValue(this->Frame);
  }
  for (MocapChart* chart : { this->CoordinateChart, this->ResidualChart, this->AnalogChart })
  {
    chart->setCursorTime(t);
  }
  this->updateTrails();
  this->updateLabels(markers);
  this->updateRotations();
  this->Window.requestRender();
  Q_EMIT this->frameChanged(this->Frame, t);
}

namespace
{
void selectRows(QListWidget* list, const std::vector<int>& rows)
{
  {
    const QSignalBlocker block(list);
    list->clearSelection();
    for (int r : rows)
    {
      if (r >= 0 && r < list->count())
      {
        list->item(r)->setSelected(true);
      }
    }
  }
  Q_EMIT list->itemSelectionChanged();
}

std::vector<int> selectedRows(const QListWidget* list)
{
  std::vector<int> rows;
  for (int r = 0; r < list->count(); ++r)
  {
    if (list->item(r)->isSelected())
    {
      rows.push_back(r);
    }
  }
  return rows;
}
} // namespace

void MocapPanel::selectMarker(int marker)
{
  if (marker >= 0 && marker < this->MarkerChoice->count())
  {
    selectRows(this->MarkerChoice, { marker });
  }
}

void MocapPanel::selectMarkers(const std::vector<int>& markers)
{
  selectRows(this->MarkerChoice, markers);
}

int MocapPanel::selectedMarker() const
{
  const std::vector<int> rows = selectedRows(this->MarkerChoice);
  return rows.empty() ? -1 : rows.front();
}

std::vector<int> MocapPanel::selectedMarkers() const
{
  return selectedRows(this->MarkerChoice);
}

void MocapPanel::selectAnalogChannel(int channel)
{
  if (channel >= 0 && channel < this->AnalogChoice->count())
  {
    selectRows(this->AnalogChoice, { channel });
  }
}

void MocapPanel::selectAnalogChannels(const std::vector<int>& channels)
{
  selectRows(this->AnalogChoice, channels);
}

int MocapPanel::selectedAnalogChannel() const
{
  const std::vector<int> rows = selectedRows(this->AnalogChoice);
  return rows.empty() ? -1 : rows.front();
}

std::vector<int> MocapPanel::selectedAnalogChannels() const
{
  return selectedRows(this->AnalogChoice);
}

int MocapPanel::analogChannelCount() const
{
  return this->HasTrial ? static_cast<int>(this->Reader->GetFile().AnalogLabels.size()) : 0;
}

void MocapPanel::setRotationAxisLength(double length)
{
  this->AxisLength = length;
  this->updateRotations();
  this->Window.requestRender();
}

void MocapPanel::updateRotations()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  vtkPolyData* poses = this->HasTrial ? this->Reader->GetRotationsOutput() : nullptr;
  vtkDataArray* valid = poses ? poses->GetPointData()->GetArray("Valid") : nullptr;
  vtkDataArray* axes[3] = { nullptr, nullptr, nullptr };
  if (poses)
  {
    axes[0] = poses->GetPointData()->GetArray("AxisX");
    axes[1] = poses->GetPointData()->GetArray("AxisY");
    axes[2] = poses->GetPointData()->GetArray("AxisZ");
  }
  const std::string units = this->HasTrial ? this->Reader->GetFile().Points.Units : "mm";
  const double length = this->AxisLength > 0.0 ? this->AxisLength : (units == "m" ? 0.1 : 100.0);
  const unsigned char rgb[3][3] = { { 230, 40, 40 }, { 40, 200, 40 }, { 50, 90, 240 } };
  if (valid && axes[0] && axes[1] && axes[2])
  {
    for (vtkIdType r = 0; r < poses->GetNumberOfPoints(); ++r)
    {
      if (valid->GetTuple1(r) < 0.5)
      {
        continue;
      }
      double origin[3];
      poses->GetPoint(r, origin);
      const vtkIdType o = points->InsertNextPoint(origin);
      for (int a = 0; a < 3; ++a)
      {
        const double* d = axes[a]->GetTuple3(r);
        const vtkIdType tip = points->InsertNextPoint(
          origin[0] + length * d[0], origin[1] + length * d[1], origin[2] + length * d[2]);
        const vtkIdType ids[2] = { o, tip };
        lines->InsertNextCell(2, ids);
        colors->InsertNextTypedTuple(rgb[a]);
      }
    }
  }
  this->RotationAxes->SetPoints(points);
  this->RotationAxes->SetLines(lines);
  this->RotationAxes->GetCellData()->SetScalars(colors);
  this->RotationAxes->Modified();
  this->RotationActor->SetVisibility(lines->GetNumberOfCells() > 0);
}

void MocapPanel::setTrailLength(int frames)
{
  this->TrailFrames->setValue(frames);
  this->updateTrails();
}

int MocapPanel::trailLength() const
{
  return this->TrailFrames->value();
}

void MocapPanel::setLabelsVisible(bool visible)
{
  this->ShowLabels->setChecked(visible);
  this->updateLabels(this->Reader->GetOutput());
}

vtkBillboardTextActor3D* MocapPanel::labelActor(int i) const
{
  return i >= 0 && i < this->labelCount() ? this->Labels[static_cast<std::size_t>(i)].Get()
                                          : nullptr;
}

void MocapPanel::updateLabels(vtkPolyData* markers)
{
  vtkDataArray* valid = markers ? markers->GetPointData()->GetArray("Valid") : nullptr;
  const bool show = this->ShowLabels->isChecked();
  for (std::size_t i = 0; i < this->Labels.size(); ++i)
  {
    const auto id = static_cast<vtkIdType>(i);
    const bool ok =
      show && valid && id < markers->GetNumberOfPoints() && valid->GetTuple1(id) > 0.5;
    if (ok)
    {
      double p[3];
      markers->GetPoint(id, p);
      this->Labels[i]->SetPosition(p);
    }
    this->Labels[i]->SetVisibility(ok);
  }
}

void MocapPanel::updateTrails()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const int length = this->TrailFrames->value();
  if (this->trial() && length > 0 && this->Frame >= 0 &&
      static_cast<std::size_t>(this->Frame) < this->trial()->Frames)
  {
    const MarkerTrial& trial = *this->trial();
    const auto last = static_cast<std::size_t>(this->Frame);
    const std::size_t first = last + 1 >= static_cast<std::size_t>(length)
                                ? last + 1 - static_cast<std::size_t>(length)
                                : 0;
    std::vector<vtkIdType> run;
    auto flush = [&]
    {
      if (run.size() >= 2)
      {
        lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
      }
      run.clear();
    };
    for (std::size_t m = 0; m < trial.markerCount(); ++m)
    {
      for (std::size_t f = first; f <= last; ++f)
      {
        if (!trial.valid(f, m))
        {
          flush(); // a gap breaks the trail
          continue;
        }
        const float* p = trial.position(f, m);
        run.push_back(points->InsertNextPoint(p[0], p[1], p[2]));
      }
      flush();
    }
  }
  this->Trails->SetPoints(points);
  this->Trails->SetLines(lines);
  this->Trails->Modified();
  this->TrailActor->SetVisibility(this->HasTrial && length > 0 && lines->GetNumberOfCells() > 0);
}

namespace
{
/** Distinct colours (Tableau 10) for the series of several markers or channels. */
QColor seriesColor(std::size_t i)
{
  static const QColor colors[10] = { QColor(214, 39, 40),
    QColor(44, 160, 44),
    QColor(31, 119, 180),
    QColor(255, 127, 14),
    QColor(148, 103, 189),
    QColor(140, 86, 75),
    QColor(227, 119, 194),
    QColor(127, 127, 127),
    QColor(188, 189, 34),
    QColor(23, 190, 207) };
  return colors[i % 10];
}
} // namespace

void MocapPanel::updateMarkerCharts()
{
  this->CoordinateChart->clear();
  this->ResidualChart->clear();
  const MarkerTrial* open = this->trial();
  std::vector<std::size_t> markers;
  for (int r : this->selectedMarkers())
  {
    if (open && static_cast<std::size_t>(r) < open->markerCount())
    {
      markers.push_back(static_cast<std::size_t>(r));
    }
  }
  if (markers.empty())
  {
    this->CoordinateChart->setTitle(tr("No marker"));
    this->ResidualChart->setTitle(tr("No marker"));
    return;
  }
  const MarkerTrial& trial = *open;
  const QString units = QString::fromStdString(trial.Units);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> times(trial.Frames);
  for (std::size_t f = 0; f < trial.Frames; ++f)
  {
    times[f] = trial.time(f);
  }
  const char* axes[3] = { "x", "y", "z" };
  const bool several = markers.size() > 1;
  const bool residuals =
    trial.Residuals.size() == trial.Frames * trial.markerCount() && trial.Frames > 0;
  QStringList names;
  for (std::size_t i = 0; i < markers.size(); ++i)
  {
    const std::size_t m = markers[i];
    const QString label = QString::fromStdString(trial.Labels[m]);
    names << label;
    for (int k = 0; k < 3; ++k)
    {
      // One marker: x, y, z in red, green, blue; several: "<label> x" in their own colours.
      MocapChart::Series series{ several ? label + " " + QString::fromLatin1(axes[k])
                                         : QString::fromLatin1(axes[k]),
        seriesColor(several ? 3 * i + static_cast<std::size_t>(k) : static_cast<std::size_t>(k)),
        times,
        {} };
      series.Y.resize(trial.Frames);
      for (std::size_t f = 0; f < trial.Frames; ++f)
      {
        series.Y[f] = trial.valid(f, m) ? static_cast<double>(trial.position(f, m)[k]) : nan;
      }
      this->CoordinateChart->addSeries(std::move(series));
    }
    if (residuals)
    {
      MocapChart::Series series{ several ? label : tr("residual"),
        several ? seriesColor(i) : QColor(148, 103, 189),
        times,
        {} };
      series.Y.resize(trial.Frames);
      for (std::size_t f = 0; f < trial.Frames; ++f)
      {
        const float r = trial.Residuals[f * trial.markerCount() + m];
        series.Y[f] = r >= 0.0f ? static_cast<double>(r) : nan; // invalid: a gap
      }
      this->ResidualChart->addSeries(std::move(series));
    }
  }
  const QString title = names.join(QStringLiteral(", "));
  this->CoordinateChart->setTitle(tr("%1: position (%2)").arg(title, units));
  this->CoordinateChart->setValueLabel(units);
  this->ResidualChart->setTitle(
    residuals ? tr("%1: residual (%2; gaps are invalid samples)").arg(title, units)
              : tr("%1: the file has no residuals").arg(title));
  this->ResidualChart->setValueLabel(units);
  const double t = this->Frame >= 0 ? trial.time(static_cast<std::size_t>(this->Frame)) : nan;
  this->CoordinateChart->setCursorTime(t);
  this->ResidualChart->setCursorTime(t);
}

void MocapPanel::updateAnalogChart()
{
  this->AnalogChart->clear();
  const C3DFile* file = this->HasTrial ? &this->Reader->GetFile() : nullptr;
  const std::size_t channels = file ? file->AnalogLabels.size() : 0;
  std::vector<std::size_t> chosen;
  for (int r : this->selectedAnalogChannels())
  {
    if (static_cast<std::size_t>(r) < channels)
    {
      chosen.push_back(static_cast<std::size_t>(r));
    }
  }
  if (channels == 0 || file->AnalogRate <= 0.0)
  {
    this->AnalogChart->setTitle(tr("The trial has no analog channels"));
    return;
  }
  if (chosen.empty())
  {
    this->AnalogChart->setTitle(tr("No analog channel chosen"));
    return;
  }
  const std::size_t samples = file->Analog.size() / channels;
  std::vector<double> times(samples);
  for (std::size_t s = 0; s < samples; ++s)
  {
    times[s] = static_cast<double>(s) / file->AnalogRate;
  }
  QStringList names;
  QStringList unitList;
  for (std::size_t i = 0; i < chosen.size(); ++i)
  {
    const std::size_t c = chosen[i];
    MocapChart::Series series{ QString::fromStdString(file->AnalogLabels[c]),
      chosen.size() > 1 ? seriesColor(i) : QColor(255, 127, 14),
      times,
      {} };
    series.Y.resize(samples);
    for (std::size_t s = 0; s < samples; ++s)
    {
      series.Y[s] = static_cast<double>(file->Analog[s * channels + c]);
    }
    names << series.Name;
    const QString unit =
      c < file->AnalogUnits.size() ? QString::fromStdString(file->AnalogUnits[c]) : QString();
    if (!unitList.contains(unit))
    {
      unitList << unit;
    }
    this->AnalogChart->addSeries(std::move(series));
  }
  const QString units = unitList.join(QStringLiteral(", "));
  this->AnalogChart->setTitle(
    tr("Analog %1 (%2, %3 Hz)").arg(names.join(QStringLiteral(", ")), units).arg(file->AnalogRate));
  this->AnalogChart->setValueLabel(units);
  if (this->Frame >= 0)
  {
    this->AnalogChart->setCursorTime(file->Points.time(static_cast<std::size_t>(this->Frame)));
  }
}

void MocapPanel::play()
{
  if (this->Frames <= 1)
  {
    return;
  }
  const double rate = (this->Rate > 0.0 ? this->Rate : 30.0) * this->Speed->value();
  // Frames are skipped rather than the timer run faster than 60 Hz.
  this->Timer->start(std::max(16, static_cast<int>(std::lround(1000.0 / rate))));
  this->PlayButton->setText(tr("Pause"));
}

void MocapPanel::pause()
{
  this->Timer->stop();
  this->PlayButton->setText(tr("Play"));
}

bool MocapPanel::isPlaying() const
{
  return this->Timer->isActive();
}

void MocapPanel::step(int delta)
{
  this->pause();
  this->setFrame(this->Frame + delta);
}

void MocapPanel::advance()
{
  const double rate = (this->Rate > 0.0 ? this->Rate : 30.0) * this->Speed->value();
  const double interval = this->Timer->interval() / 1000.0;
  const int stride = std::max(1, static_cast<int>(std::lround(rate * interval)));
  int next = this->Frame + stride;
  if (next >= this->Frames)
  {
    if (!this->Loop->isChecked())
    {
      this->setFrame(this->Frames - 1);
      this->pause();
      return;
    }
    next = 0;
  }
  this->setFrame(next);
}
} // namespace gui
} // namespace parallax
