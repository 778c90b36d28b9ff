// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMocapPanel.h"

#include "pxGuiReporter.h"
#include "pxMainWindow.h"
#include "pxMarkerTrial.h"
#include "pxRenderView.h"
#include "vtkPxBvhReader.h"
#include "vtkPxMarkerTrialReader.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>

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
  layout->addWidget(this->Table, 1);
  this->setWidget(body);

  this->Timer = new QTimer(this);
  connect(this->Timer, &QTimer::timeout, this, [this] { this->advance(); });
  connect(this->PlayButton,
    &QPushButton::clicked,
    this,
    [this] { this->isPlaying() ? this->pause() : this->play(); });
  connect(back, &QPushButton::clicked, this, [this] { this->step(-1); });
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
}

MocapPanel::~MocapPanel()
{
  // The view may be gone already (the window destroys its children in any order); the
  // renderer is kept alive by the smart pointer.
  if (this->Renderer)
  {
    this->Renderer->RemoveActor(this->Actor);
    this->Renderer->RemoveActor(this->SkeletonActor);
  }
}

bool MocapPanel::openTrial(const QString& path)
{
  this->pause();
  this->show();
  this->raise();
  vtkNew<vtkPxMarkerTrialReader> probe;
  probe->SetFileName(path.toStdString().c_str());
  probe->ReadTablesOff();
  const int warnings = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  probe->UpdateInformation();
  vtkObject::SetGlobalWarningDisplay(warnings);
  if (probe->GetNumberOfFrames() == 0 && probe->GetNumberOfMarkers() == 0)
  {
    // Read again through the plain reader for the error text.
    try
    {
      std::vector<std::string> ignored;
      parallax::readMarkerTrial(path.toStdString(), &ignored);
      this->Window.reporter().error(path.toStdString() + ": the trial has no frames");
      this->FileText->setText(tr("%1: the trial has no frames").arg(path));
    }
    catch (const std::exception& e)
    {
      this->Window.reporter().error(e.what());
      this->FileText->setText(QString::fromStdString(e.what()));
    }
    return false;
  }
  this->Reader->SetFileName(path.toStdString().c_str());
  this->Reader->UpdateInformation();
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
  this->FileText->setText(tr("%1: %2 markers, %3 frames at %4 Hz")
                            .arg(QFileInfo(path).fileName())
                            .arg(this->Reader->GetNumberOfMarkers())
                            .arg(this->Frames)
                            .arg(this->Rate));
  this->Slider->setEnabled(this->Frames > 0);
  this->Slider->setRange(0, std::max(0, this->Frames - 1));
  if (!this->Renderer)
  {
    this->Renderer = this->Window.view().renderer();
    this->Renderer->AddActor(this->Actor);
    this->Renderer->AddActor(this->SkeletonActor);
  }
  this->Actor->VisibilityOn();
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
  this->Window.requestRender();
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
