// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxAudioPanel.h"

#include "extensions/Mocap/pxMocapPanel.h"
#include "pxAudioOutput.h"
#include "pxDisplayPanel.h"
#include "pxExtensionEditCommand.h"
#include "pxHeadTrial.h"
#include "pxHrtfSet.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxReporter.h"
#include "pxSceneDocument.h"
#include "pxSoundFile.h"
#include "pxSoundScene.h"
#include "pxStreamingRenderer.h"
#include "vtkPxHrtfDirectionsSource.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMetaObject>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <QWidget>

#include <nlohmann/json.hpp>

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace parallax
{
namespace gui
{
namespace
{
using nlohmann::json;

/** Progress of the worker, forwarded to the panel's bar on the GUI thread. */
class BarReporter : public Reporter
{
public:
  explicit BarReporter(QProgressBar* bar)
    : Bar(bar)
  {
  }
  void message(Severity, const std::string&) override {}
  void progress(double fraction, const std::string&) override
  {
    QPointer<QProgressBar> bar = this->Bar;
    const int value = static_cast<int>(std::lround(fraction * 100));
    QMetaObject::invokeMethod(
      bar.data(),
      [bar, value]
      {
        if (bar)
        {
          bar->setValue(value);
        }
      },
      Qt::QueuedConnection);
  }
  bool cancelled() const override { return this->Cancelled.load(); }
  std::atomic<bool> Cancelled{ false };

private:
  QPointer<QProgressBar> Bar;
};
} // namespace

struct AudioPanel::Job
{
  SoundScene Sounds;
  std::map<std::string, Vec3> Nodes;
  bool Ctc = false;
  double Gain = 1;
  std::string Path;
  std::unique_ptr<BarReporter> Reporter;
  std::string Error;

  bool run()
  {
    try
    {
      SoundBuffer out = this->Sounds.render(
        this->Ctc,
        [this](const std::string& name) -> std::optional<Vec3>
        {
          const auto it = this->Nodes.find(name);
          return it == this->Nodes.end() ? std::nullopt : std::optional<Vec3>(it->second);
        },
        this->Reporter.get());
      for (auto& c : out.Channels)
      {
        for (float& v : c)
        {
          v *= static_cast<float>(this->Gain);
        }
      }
      SoundFile::write(this->Path, out);
      return true;
    }
    catch (const std::exception& e)
    {
      this->Error = e.what();
      return false;
    }
  }
};

AudioPanel::AudioPanel(MainWindow& window)
  : QDockWidget(QObject::tr("Audio"), &window)
  , Window(window)
{
  this->setObjectName("AudioPanel");
  auto* body = new QWidget(this);
  auto* form = new QFormLayout;
  this->Hrtf = new QLineEdit(QString::fromStdString(HrtfSet::defaultPath()), body);
  this->Hrtf->setObjectName("audioHrtf");
  auto* browse = new QPushButton(QObject::tr("..."), body);
  auto* hrtfRow = new QHBoxLayout;
  hrtfRow->addWidget(this->Hrtf);
  hrtfRow->addWidget(browse);
  form->addRow(QObject::tr("HRTF (SOFA)"), hrtfRow);
  this->Mode = new QComboBox(body);
  this->Mode->setObjectName("audioMode");
  this->Mode->addItems(
    { QObject::tr("Headphones (binaural)"), QObject::tr("Loudspeakers (crosstalk cancellation)") });
  form->addRow(QObject::tr("Output"), this->Mode);
  this->Gain = new QDoubleSpinBox(body);
  this->Gain->setObjectName("audioGain");
  this->Gain->setRange(-60, 20);
  this->Gain->setSuffix(" dB");
  form->addRow(QObject::tr("Gain"), this->Gain);
  this->Directions = new QCheckBox(QObject::tr("Show HRTF measurement directions"), body);
  form->addRow(this->Directions);
  this->Sources = new QLabel(body);
  form->addRow(QObject::tr("Sounds"), this->Sources);
  auto* attachFile = new QPushButton(QObject::tr("Attach sound file to selection..."), body);
  auto* attachTone = new QPushButton(QObject::tr("Attach tone to selection"), body);
  form->addRow(attachFile);
  form->addRow(attachTone);
  this->Render = new QPushButton(QObject::tr("Render to file..."), body);
  this->Render->setObjectName("audioRender");
  this->Cancel = new QPushButton(QObject::tr("Cancel"), body);
  this->Cancel->setEnabled(false);
  auto* renderRow = new QHBoxLayout;
  renderRow->addWidget(this->Render);
  renderRow->addWidget(this->Cancel);
  form->addRow(renderRow);
  this->Progress = new QProgressBar(body);
  this->Progress->setRange(0, 100);
  this->Progress->setValue(0);
  form->addRow(this->Progress);
  this->FollowHead = new QCheckBox(QObject::tr("Listener follows the head pose"), body);
  this->FollowHead->setObjectName("audioFollowHead");
  this->FollowHead->setToolTip(QObject::tr(
    "Use the Display dock's head pose (or the head trajectory it plays) as the listener"));
  form->addRow(this->FollowHead);
  this->HeadTrialFile = new QLineEdit(body);
  this->HeadTrialFile->setObjectName("audioHeadTrial");
  this->HeadTrialFile->setPlaceholderText(QObject::tr("C3D / TRC trial (optional)"));
  this->HeadTrialFile->setToolTip(QObject::tr(
    "The listener's head from a motion-capture trial: its head segment fitted in every frame"));
  auto* browseTrial = new QPushButton(QObject::tr("..."), body);
  this->TrialFromMocap = new QPushButton(QObject::tr("From Mocap dock"), body);
  this->TrialFromMocap->setObjectName("audioHeadTrialFromMocap");
  this->TrialFromMocap->setToolTip(
    QObject::tr("Use the trial open in the Motion capture dock as the head trajectory"));
  auto* trialRow = new QHBoxLayout;
  trialRow->addWidget(this->HeadTrialFile);
  trialRow->addWidget(browseTrial);
  trialRow->addWidget(this->TrialFromMocap);
  form->addRow(QObject::tr("Head trial"), trialRow);
  this->HeadSegment = new QLineEdit(QStringLiteral("markers LFHD,RFHD,LBHD,RBHD"), body);
  this->HeadSegment->setObjectName("audioHeadSegment");
  this->HeadSegment->setToolTip(
    QObject::tr("\"markers A,B,C[,...]\" or a segment-definition file (FILE or FILE:SEGMENT)"));
  form->addRow(QObject::tr("Head segment"), this->HeadSegment);
  QObject::connect(this->TrialFromMocap,
    &QPushButton::clicked,
    this,
    [this]
    {
      QString why;
      if (!this->useMocapTrial(&why))
      {
        this->Status->setText(why);
        this->Window.reporter().error(why.toStdString());
      }
    });
  QObject::connect(browseTrial,
    &QPushButton::clicked,
    this,
    [this]
    {
      const QString file = QFileDialog::getOpenFileName(this,
        QObject::tr("Head trial"),
        QString(),
        QObject::tr("Motion capture (*.c3d *.trc *.csv)"));
      if (!file.isEmpty())
      {
        this->HeadTrialFile->setText(file);
      }
    });
  this->Device = new QLineEdit(body);
  this->Device->setObjectName("audioDevice");
  this->Device->setPlaceholderText(QObject::tr("default device"));
  form->addRow(QObject::tr("Device"), this->Device);
  this->PlayButton = new QPushButton(QObject::tr("Play"), body);
  this->PlayButton->setObjectName("audioPlay");
  this->StopButton = new QPushButton(QObject::tr("Stop"), body);
  this->StopButton->setObjectName("audioStop");
  this->StopButton->setEnabled(false);
  auto* playRow = new QHBoxLayout;
  playRow->addWidget(this->PlayButton);
  playRow->addWidget(this->StopButton);
  form->addRow(QObject::tr("Sound card"), playRow);
  this->Latency = new QLabel(body);
  this->Latency->setWordWrap(true);
  form->addRow(this->Latency);
  this->Status = new QLabel(body);
  this->Status->setWordWrap(true);
  form->addRow(this->Status);
  body->setLayout(form);
  this->setWidget(body);

  QObject::connect(browse,
    &QPushButton::clicked,
    this,
    [this]
    {
      const QString f = QFileDialog::getOpenFileName(
        this, QObject::tr("HRTF file"), this->Hrtf->text(), QObject::tr("SOFA files (*.sofa)"));
      if (!f.isEmpty())
      {
        this->Hrtf->setText(f);
        if (this->Directions->isChecked())
        {
          this->showDirections(true);
        }
      }
    });
  QObject::connect(
    this->Directions, &QCheckBox::toggled, this, [this](bool on) { this->showDirections(on); });
  QObject::connect(attachFile,
    &QPushButton::clicked,
    this,
    [this]
    {
      const QString f = QFileDialog::getOpenFileName(this,
        QObject::tr("Sound file"),
        QString(),
        QObject::tr("Sound files (*.wav *.flac *.aiff *.ogg)"));
      if (!f.isEmpty())
      {
        this->attachSound(this->Window.selectedNode(), f);
      }
    });
  QObject::connect(attachTone,
    &QPushButton::clicked,
    this,
    [this] { this->attachSound(this->Window.selectedNode(), QString(), "sine"); });
  QObject::connect(this->Render,
    &QPushButton::clicked,
    this,
    [this]
    {
      const QString f = QFileDialog::getSaveFileName(this,
        QObject::tr("Render sounds to"),
        QStringLiteral("sounds.wav"),
        QObject::tr("Sound files (*.wav *.flac)"));
      if (!f.isEmpty())
      {
        this->startRender(f);
      }
    });
  QObject::connect(this->Cancel,
    &QPushButton::clicked,
    this,
    [this]
    {
      if (this->Running && this->Running->Reporter)
      {
        this->Running->Reporter->Cancelled = true;
      }
    });
  QObject::connect(this->PlayButton, &QPushButton::clicked, this, [this] { this->play(); });
  QObject::connect(this->StopButton, &QPushButton::clicked, this, [this] { this->stopPlayback(); });
  this->PlayTimer.setInterval(20);
  QObject::connect(&this->PlayTimer, &QTimer::timeout, this, [this] { this->pollPlayback(); });
  QObject::connect(this->Window.displayPanel(),
    &DisplayPanel::settingsChanged,
    this,
    [this]
    {
      if (this->Live && this->FollowHead->isChecked())
      {
        this->Live->setLiveHead(this->listenerHead());
      }
    });
  QObject::connect(this->FollowHead,
    &QCheckBox::toggled,
    this,
    [this](bool on)
    {
      if (this->Live)
      {
        if (on)
        {
          this->Live->setLiveHead(this->listenerHead());
        }
        else
        {
          this->Live->clearLiveHead();
        }
      }
    });
  QPointer<AudioPanel> self(this);
  this->Window.document().addListener(
    [self](const SceneChange&)
    {
      if (self)
      {
        self->refresh();
      }
    });
  this->refresh();
}

AudioPanel::~AudioPanel()
{
  this->stopPlayback();
  if (this->Running && this->Running->Reporter)
  {
    this->Running->Reporter->Cancelled = true;
  }
  // Qt deletes this dock after the window's view and document: touch neither here (the
  // renderer keeps its own reference to the directions actor).
  this->join();
}

void AudioPanel::join()
{
  if (this->Worker.joinable())
  {
    this->Worker.join();
  }
}

void AudioPanel::refresh()
{
  const Scene& scene = this->Window.document().scene();
  const auto it = scene.Extensions.find("sounds");
  int count = 0;
  if (it != scene.Extensions.end())
  {
    const json j = json::parse(it->second, nullptr, false);
    if (j.is_object() && j.contains("sources") && j["sources"].is_array())
    {
      count = static_cast<int>(j["sources"].size());
    }
  }
  this->Sources->setText(count == 0 ? QObject::tr("none (attach one to a scene object)")
                                    : QObject::tr("%1 source(s) in the scene").arg(count));
}

bool AudioPanel::attachSound(NodeId node, const QString& file, const QString& signal)
{
  const Scene& scene = this->Window.document().scene();
  const Node* n = scene.find(node);
  if (!n)
  {
    this->Window.reporter().warning("Audio: select a scene object to attach a sound to");
    return false;
  }
  json section = json::object();
  const auto it = scene.Extensions.find("sounds");
  if (it != scene.Extensions.end())
  {
    section = json::parse(it->second, nullptr, false);
    if (!section.is_object())
    {
      section = json::object();
    }
  }
  if (!section.contains("sources") || !section["sources"].is_array())
  {
    section["sources"] = json::array();
  }
  json src;
  src["name"] = n->Name;
  src["node"] = n->Name;
  if (!file.isEmpty())
  {
    src["file"] = file.toStdString();
    // The scene's rate must match the file's.
    try
    {
      section["sample_rate"] = SoundFile::read(file.toStdString()).SampleRate;
    }
    catch (const std::exception& e)
    {
      this->Window.reporter().error(e.what());
      return false;
    }
  }
  else
  {
    const std::string type = signal.isEmpty() ? "sine" : signal.toStdString();
    src["signal"] = { { "type", type }, { "level_db", -20 } };
    if (type == "sine")
    {
      src["signal"]["frequency"] = 440;
    }
  }
  section["sources"].push_back(src);
  ExtensionEditCommand::Sections change;
  change["sounds"] = section.dump(2);
  this->Window.document().execute(
    std::make_unique<ExtensionEditCommand>(change, "Attach sound to " + n->Name, -1));
  return true;
}

std::shared_ptr<AudioPanel::Job> AudioPanel::prepare(const QString& path, QString* why)
{
  const Scene& scene = this->Window.document().scene();
  const auto it = scene.Extensions.find("sounds");
  auto job = std::make_shared<Job>();
  try
  {
    if (it == scene.Extensions.end())
    {
      throw std::runtime_error("the scene has no sounds: attach one to a scene object first");
    }
    job->Sounds = SoundScene::parse(it->second, "scene", scene.BaseDir);
    job->Sounds.Hrtf = this->Hrtf->text().toStdString();
    if (this->FollowHead->isChecked())
    {
      // The Display dock's head as it is now: a fixed listener for the file.
      const HeadPose& head = this->Window.displayPanel()->settings().Head;
      SoundScene::Keyframe k;
      k.Position = head.Position;
      k.Yaw = head.Yaw;
      k.Pitch = head.Pitch;
      k.Roll = head.Roll;
      job->Sounds.Listener = { k };
    }
    else if (!this->HeadTrialFile->text().trimmed().isEmpty())
    {
      // The head segment of a motion-capture trial, fitted frame by frame.
      const std::string file = this->HeadTrialFile->text().trimmed().toStdString();
      HeadTrial::Options o;
      HeadTrial::parseSegmentArgument(this->HeadSegment->text().trimmed().toStdString(), o);
      const HeadTrial::Result fit = HeadTrial::fit(file, o);
      job->Sounds.Listener = fit.Keyframes;
      job->Sounds.Trajectory = file;
      this->Window.reporter().info("Audio: head from " + file + ": fitted in " +
                                   std::to_string(fit.Fitted) + " of " +
                                   std::to_string(fit.Frames) + " frames");
    }
  }
  catch (const std::exception& e)
  {
    if (why)
    {
      *why = QString::fromStdString(e.what());
    }
    return nullptr;
  }
  for (NodeId id : scene.depthFirst())
  {
    job->Nodes.emplace(scene.at(id).Name, scene.worldTransform(id).applyPoint({ 0, 0, 0 }));
  }
  job->Ctc = this->Mode->currentIndex() == 1;
  job->Gain = std::pow(10.0, this->Gain->value() / 20.0);
  job->Path = path.toStdString();
  job->Reporter = std::make_unique<BarReporter>(this->Progress);
  return job;
}

bool AudioPanel::useMocapTrial(QString* why)
{
  // The Motion capture dock, found by its object name and checked by its class name; only
  // its inline accessor is called, so the Audio dock does not link against the Mocap
  // extension (a build without it has no such dock and says so).
  auto* dock = this->Window.findChild<QDockWidget*>(QStringLiteral("MocapPanel"));
  QString reason;
  QString file;
  if (!dock ||
      QLatin1String(dock->metaObject()->className()) != QLatin1String("parallax::gui::MocapPanel"))
  {
    reason = QObject::tr("Head trial: this build has no Motion capture dock");
  }
  else if ((file = static_cast<MocapPanel*>(dock)->filePath()).isEmpty())
  {
    reason = QObject::tr("Head trial: no trial is open in the Motion capture dock");
  }
  else if (QFileInfo(file).suffix().compare(QLatin1String("bvh"), Qt::CaseInsensitive) == 0)
  {
    reason = QObject::tr("Head trial: %1 is a BVH skeleton; the head is fitted from marker "
                         "trials (C3D, TRC, marker CSV)")
               .arg(file);
  }
  if (!reason.isEmpty())
  {
    if (why)
    {
      *why = reason;
    }
    return false;
  }
  this->HeadTrialFile->setText(file);
  this->Status->setText(QObject::tr("Head trial from the Motion capture dock: %1").arg(file));
  return true;
}

bool AudioPanel::renderToFile(const QString& path, QString* why)
{
  auto job = this->prepare(path, why);
  if (!job)
  {
    return false;
  }
  const bool ok = job->run();
  if (!ok && why)
  {
    *why = QString::fromStdString(job->Error);
  }
  this->Progress->setValue(ok ? 100 : 0);
  this->Status->setText(
    ok ? QObject::tr("Wrote %1").arg(path) : QString::fromStdString(job->Error));
  return ok;
}

void AudioPanel::startRender(const QString& path)
{
  if (this->rendering())
  {
    return;
  }
  this->join();
  QString why;
  auto job = this->prepare(path, &why);
  if (!job)
  {
    this->Status->setText(why);
    this->Window.reporter().error("Audio: " + why.toStdString());
    return;
  }
  this->Running = job;
  this->Done = false;
  this->Render->setEnabled(false);
  this->Cancel->setEnabled(true);
  this->Progress->setValue(0);
  this->Status->setText(QObject::tr("Rendering..."));
  QPointer<AudioPanel> self(this);
  this->Worker = std::thread(
    [self, job, this]
    {
      const bool ok = job->run();
      this->Done = true;
      QMetaObject::invokeMethod(
        this,
        [self, job, ok]
        {
          if (!self)
          {
            return;
          }
          self->Render->setEnabled(true);
          self->Cancel->setEnabled(false);
          self->Progress->setValue(ok ? 100 : 0);
          const QString text = ok ? QObject::tr("Wrote %1").arg(QString::fromStdString(job->Path))
                                  : QString::fromStdString(job->Error);
          self->Status->setText(text);
          if (ok)
          {
            self->Window.reporter().info("Audio: " + text.toStdString());
          }
          else
          {
            self->Window.reporter().error("Audio: " + text.toStdString());
          }
        },
        Qt::QueuedConnection);
    });
}

Transform AudioPanel::listenerHead() const
{
  const HeadPose& head = this->Window.displayPanel()->settings().Head;
  return Transform::translation(head.Position) * head.orientation();
}

bool AudioPanel::playing() const
{
  return this->Output != nullptr;
}

QString AudioPanel::latencyText() const
{
  return this->Latency->text();
}

bool AudioPanel::play(QString* why)
{
  this->stopPlayback();
  QString reason;
  auto job = this->prepare(QString(), &reason);
  try
  {
    if (!job)
    {
      throw std::runtime_error(reason.toStdString());
    }
    std::shared_ptr<StreamingRenderer> renderer = job->Sounds.stream(
      job->Ctc,
      [job](const std::string& name) -> std::optional<Vec3>
      {
        const auto it = job->Nodes.find(name);
        return it == job->Nodes.end() ? std::nullopt : std::optional<Vec3>(it->second);
      },
      true);
    if (this->FollowHead->isChecked())
    {
      renderer->setLiveHead(this->listenerHead());
    }
    AudioOutput::Options o;
    o.Device = this->Device->text().trimmed().toStdString();
    o.SampleRate = renderer->sampleRate();
    o.BlockSize = renderer->blockSize();
    const std::size_t total = renderer->frames() + static_cast<std::size_t>(renderer->latency());
    const float gain = static_cast<float>(job->Gain);
    auto output = std::make_unique<AudioOutput>(o,
      [renderer, total, gain](float* left, float* right, int n)
      {
        renderer->next(left, right);
        for (int i = 0; i < n; ++i)
        {
          left[i] *= gain;
          right[i] *= gain;
        }
        return renderer->position() < total;
      });
    output->start();
    this->Latency->setText(
      QObject::tr("Playing on %1").arg(QString::fromStdString(output->info().text())));
    this->Live = renderer;
    this->Output = std::move(output);
  }
  catch (const std::exception& e)
  {
    const QString text = QString::fromStdString(e.what());
    this->Status->setText(text);
    this->Latency->setText(QObject::tr("Not playing: %1").arg(text));
    this->Window.reporter().error("Audio: " + text.toStdString());
    if (why)
    {
      *why = text;
    }
    return false;
  }
  this->PlayButton->setEnabled(false);
  this->StopButton->setEnabled(true);
  this->Status->setText(QObject::tr("Playing %1").arg(this->Sources->text()));
  this->Window.reporter().info("Audio: " + this->Latency->text().toStdString());
  this->PlayTimer.start();
  return true;
}

void AudioPanel::pollPlayback()
{
  if (!this->Output)
  {
    this->PlayTimer.stop();
    return;
  }
  if (this->Live && this->FollowHead->isChecked())
  {
    this->Live->setLiveHead(this->listenerHead());
  }
  if (!this->Output->active())
  {
    const long long blocks = this->Output->blocks(), under = this->Output->underflows();
    this->stopPlayback();
    this->Status->setText(QObject::tr("Played %1 blocks, %2 underflows").arg(blocks).arg(under));
  }
}

void AudioPanel::stopPlayback()
{
  this->PlayTimer.stop();
  if (this->Output)
  {
    this->Output->stop();
    this->Output.reset();
  }
  this->Live.reset();
  if (this->PlayButton)
  {
    this->PlayButton->setEnabled(true);
    this->StopButton->setEnabled(false);
  }
}

vtkActor* AudioPanel::directionsActor() const
{
  return this->DirectionsActor;
}

void AudioPanel::showDirections(bool on)
{
  vtkRenderer* renderer = this->Window.view().renderer();
  if (this->DirectionsActor)
  {
    renderer->RemoveActor(this->DirectionsActor);
    this->DirectionsActor = nullptr;
  }
  if (on)
  {
    vtkNew<vtkPxHrtfDirectionsSource> source;
    source->SetFileName(this->Hrtf->text().toStdString().c_str());
    source->Update();
    if (!source->ErrorText().empty())
    {
      this->Status->setText(QString::fromStdString(source->ErrorText()));
      this->Window.reporter().error(source->ErrorText());
    }
    else
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(source->GetOutputPort());
      mapper->SetScalarRange(-0.75, 0.75);
      this->DirectionsActor = vtkSmartPointer<vtkActor>::New();
      this->DirectionsActor->SetMapper(mapper);
      this->DirectionsActor->GetProperty()->SetPointSize(6);
      this->DirectionsActor->GetProperty()->SetRenderPointsAsSpheres(true);
      renderer->AddActor(this->DirectionsActor);
      this->Status->setText(QObject::tr("%1 measurement directions (colour: ITD)")
                              .arg(source->GetOutput()->GetNumberOfPoints()));
    }
  }
  this->Window.requestRender();
}
} // namespace gui
} // namespace parallax
