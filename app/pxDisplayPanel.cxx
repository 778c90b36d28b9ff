// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDisplayPanel.h"

#include "pxError.h"
#include "pxExtensionEditCommand.h"
#include "pxReporter.h"
#include "pxSceneChoices.h" // plugins/#9
#include "pxSceneDocument.h"
#include "pxTrackerDriverRegistry.h" // plugins/#9
#include "pxUserPrompts.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
constexpr qint64 GestureGapMs = 1000;
const char* const BundledNames[] = { "monitor", "workbench", "cave4", "cave5" };
const char* const KindBundled = "bundled";
const char* const KindFile = "file";
const char* const KindInline = "inline";
const char* const KindOpen = "open";

/** Sliders work in centimetres (position) or degrees (angles). */
double sliderScale(int index)
{
  return index < 3 ? 100.0 : 1.0;
}

QDoubleSpinBox* makeBox(double min, double max, double step, int decimals, QWidget* parent)
{
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(min, max);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setKeyboardTracking(false);
  box->setAccelerated(true);
  box->setMinimumWidth(64);
  return box;
}

QStringList itemData(const char* kind, const QString& reference)
{
  return { QString::fromLatin1(kind), reference };
}
} // namespace

DisplayPanel::DisplayPanel(SceneDocument& document, Reporter* reporter, QWidget* parent)
  : QWidget(parent)
  , Document(document)
  , Target(reporter)
  , Current(ViewerSettings::defaults())
{
  this->setObjectName("DisplayPanel");
  this->Current.Head = ViewerSettings::defaultHead(this->Current.Display);
  this->StoredHead = this->Current.Head;
  this->Player.setInterval(30);
  connect(&this->Player, &QTimer::timeout, this, &DisplayPanel::onTick);
  this->TrackerTimer.setInterval(16); // plugins/#9: about 60 Hz
  connect(&this->TrackerTimer, &QTimer::timeout, this, [this]() { this->pollTracker(); });
  this->buildUi();
  this->refresh();
}

DisplayPanel::~DisplayPanel() = default;

// ---------------------------------------------------------------------------------------------
// Widgets

void DisplayPanel::buildUi()
{
  auto* layout = new QVBoxLayout(this);

  this->EnabledCheck = new QCheckBox(tr("Viewer-centred display"), this);
  this->EnabledCheck->setObjectName("ViewerCentredCheck");
  this->EnabledCheck->setToolTip(
    tr("Render the main view for a tracked head in front of a physical screen"));
  connect(this->EnabledCheck, &QCheckBox::toggled, this, &DisplayPanel::setViewerCentred);
  layout->addWidget(this->EnabledCheck);

  QWidget* setup = this;
  auto* form = new QFormLayout;
  form->setContentsMargins(0, 0, 0, 0);
  this->ConfigCombo = new QComboBox(setup);
  this->ConfigCombo->setObjectName("ConfigurationCombo");
  this->ConfigCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  this->ConfigCombo->setMinimumContentsLength(10);
  for (const char* name : BundledNames)
  {
    QString label = QString::fromLatin1(name);
    try
    {
      label = QString("%1 (%2)").arg(
        QString::fromStdString(DisplayConfiguration::find(name).Name), QString::fromLatin1(name));
    }
    catch (const std::exception&)
    {
      // Missing bundled data: still offer the name; choosing it reports why.
    }
    this->ConfigCombo->addItem(label, itemData(KindBundled, QString::fromLatin1(name)));
  }
  this->ConfigCombo->insertSeparator(this->ConfigCombo->count());
  this->ConfigCombo->addItem(tr("Open configuration file..."), itemData(KindOpen, QString()));
  connect(this->ConfigCombo,
    QOverload<int>::of(&QComboBox::activated),
    this,
    &DisplayPanel::onConfigurationActivated);
  form->addRow(tr("Configuration"), this->ConfigCombo);
  this->ConfigInfo = new QLabel(setup);
  this->ConfigInfo->setWordWrap(true);
  form->addRow(QString(), this->ConfigInfo);

  this->ScreenCombo = new QComboBox(setup);
  this->ScreenCombo->setObjectName("ScreenCombo");
  this->ScreenCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  this->ScreenCombo->setMinimumContentsLength(8);
  this->ScreenCombo->setToolTip(tr("The physical screen the main view shows"));
  connect(this->ScreenCombo,
    QOverload<int>::of(&QComboBox::activated),
    this,
    [this](int index) { this->setScreen(index); });
  form->addRow(tr("Screen"), this->ScreenCombo);

  this->StereoCombo = new QComboBox(setup);
  this->StereoCombo->setObjectName("StereoCombo");
  this->StereoCombo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  this->StereoCombo->setMinimumContentsLength(8);
  for (StereoMode mode : allStereoModes())
  {
    this->StereoCombo->addItem(QString::fromLatin1(stereoModeName(mode)), static_cast<int>(mode));
  }
  connect(this->StereoCombo,
    QOverload<int>::of(&QComboBox::activated),
    this,
    [this](int index)
    { this->setStereoMode(static_cast<StereoMode>(this->StereoCombo->itemData(index).toInt())); });
  form->addRow(tr("Stereo"), this->StereoCombo);

  this->IpdBox = makeBox(0.0, 0.2, 0.001, 4, setup);
  this->IpdBox->setObjectName("IpdBox");
  this->IpdBox->setSuffix(tr(" m"));
  this->IpdBox->setToolTip(tr("Interpupillary distance"));
  this->NearBox = makeBox(0.001, 10.0, 0.01, 3, setup);
  this->NearBox->setObjectName("NearBox");
  this->NearBox->setSuffix(tr(" m"));
  this->FarBox = makeBox(0.01, 100000.0, 1.0, 2, setup);
  this->FarBox->setObjectName("FarBox");
  this->FarBox->setSuffix(tr(" m"));
  for (QDoubleSpinBox* box : { this->IpdBox, this->NearBox, this->FarBox })
  {
    connect(
      box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, &DisplayPanel::onEyesEdited);
  }
  form->addRow(tr("IPD"), this->IpdBox);
  form->addRow(tr("Near"), this->NearBox);
  form->addRow(tr("Far"), this->FarBox);
  layout->addLayout(form);

  this->HeadGroup = new QGroupBox(tr("Head (room metres, degrees)"), this);
  auto* grid = new QGridLayout(this->HeadGroup);
  const QString names[6] = { "x", "y", "z", tr("yaw"), tr("pitch"), tr("roll") };
  const char* objectNames[6] = { "HeadX", "HeadY", "HeadZ", "HeadYaw", "HeadPitch", "HeadRoll" };
  for (int i = 0; i < 6; ++i)
  {
    grid->addWidget(new QLabel(names[i], this->HeadGroup), i, 0);
    auto* slider = new QSlider(Qt::Horizontal, this->HeadGroup);
    slider->setMinimumWidth(40);
    slider->setObjectName(QString::fromLatin1(objectNames[i]) + "Slider");
    if (i < 3)
    {
      slider->setRange(-500, 500); // centimetres
      slider->setPageStep(10);
    }
    else
    {
      slider->setRange(-180, 180);
      slider->setPageStep(15);
    }
    QDoubleSpinBox* box = i < 3 ? makeBox(-50.0, 50.0, 0.01, 3, this->HeadGroup)
                                : makeBox(-360.0, 360.0, 1.0, 1, this->HeadGroup);
    box->setObjectName(QString::fromLatin1(objectNames[i]) + "Box");
    this->HeadSliders[static_cast<std::size_t>(i)] = slider;
    this->HeadBoxes[static_cast<std::size_t>(i)] = box;
    grid->addWidget(slider, i, 1);
    grid->addWidget(box, i, 2);
    connect(slider,
      &QSlider::valueChanged,
      this,
      [box, i](int value) { box->setValue(value / sliderScale(i)); });
    connect(slider, &QSlider::sliderReleased, this, [this]() { ++this->Gesture; });
    connect(box,
      QOverload<double>::of(&QDoubleSpinBox::valueChanged),
      this,
      [this, i](double value) { this->onHeadEdited(i, value); });
  }
  this->ResetHeadButton = new QPushButton(tr("Reset Head"), this->HeadGroup);
  this->ResetHeadButton->setObjectName("ResetHeadButton");
  this->ResetHeadButton->setToolTip(tr("0.6 m in front of the first screen's centre"));
  connect(this->ResetHeadButton,
    &QPushButton::clicked,
    this,
    [this]() { this->setHead(ViewerSettings::defaultHead(this->Current.Display)); });
  grid->addWidget(this->ResetHeadButton, 6, 0, 1, 3);
  layout->addWidget(this->HeadGroup);

  auto* playback = new QGroupBox(tr("Head trajectory"), this);
  auto* playLayout = new QVBoxLayout(playback);
  auto* buttons = new QVBoxLayout;
  this->PlayButton = new QPushButton(tr("Play head trajectory..."), playback);
  this->PlayButton->setObjectName("PlayTrajectoryButton");
  this->PlayButton->setToolTip(tr("A CSV file: t,x,y,z[,yaw,pitch,roll] with a header line"));
  connect(this->PlayButton,
    &QPushButton::clicked,
    this,
    [this]()
    {
      if (UserPrompts::isNonInteractive())
      {
        return;
      }
      const QString path = QFileDialog::getOpenFileName(
        this, tr("Play Head Trajectory"), QString(), tr("CSV files (*.csv);;All files (*)"));
      if (!path.isEmpty())
      {
        this->playTrajectory(path);
      }
    });
  this->StopButton = new QPushButton(tr("Stop"), playback);
  this->StopButton->setObjectName("StopTrajectoryButton");
  this->StopButton->setEnabled(false);
  connect(this->StopButton, &QPushButton::clicked, this, &DisplayPanel::stopTrajectory);
  buttons->addWidget(this->PlayButton);
  buttons->addWidget(this->StopButton);
  playLayout->addLayout(buttons);
  this->TrajectoryLabel = new QLabel(tr("No trajectory"), playback);
  this->TrajectoryLabel->setWordWrap(true);
  playLayout->addWidget(this->TrajectoryLabel);
  layout->addWidget(playback);

  // Plugins/#9 hook: a tracker driver as the head's source (csv, opentrack, plugins').
  auto* tracking = new QGroupBox(tr("Head tracker"), this);
  tracking->setObjectName("TrackerGroup");
  auto* trackLayout = new QFormLayout(tracking);
  this->TrackerCombo = new QComboBox(tracking);
  this->TrackerCombo->setObjectName("TrackerDriverCombo");
  this->TrackerCombo->installEventFilter(this);
  this->refreshTrackerDrivers();
  this->TrackerEdit = new QLineEdit(tracking);
  this->TrackerEdit->setObjectName("TrackerArgumentEdit");
  this->TrackerEdit->setPlaceholderText(tr("argument, e.g. 4242 or head.csv?loop=1"));
  this->TrackerButton = new QPushButton(tr("Connect"), tracking);
  this->TrackerButton->setObjectName("TrackerConnectButton");
  connect(this->TrackerButton,
    &QPushButton::clicked,
    this,
    [this]()
    {
      if (this->Tracker)
      {
        this->disconnectTracker();
        return;
      }
      this->connectTracker(this->trackerSource());
    });
  this->TrackerLabel = new QLabel(tr("Not connected"), tracking);
  this->TrackerLabel->setObjectName("TrackerStatus");
  this->TrackerLabel->setWordWrap(true);
  trackLayout->addRow(tr("Driver"), this->TrackerCombo);
  trackLayout->addRow(tr("Source"), this->TrackerEdit);
  trackLayout->addRow(this->TrackerButton);
  trackLayout->addRow(this->TrackerLabel);
  layout->addWidget(tracking);

  this->Report = new QLabel(this);
  this->Report->setObjectName("DisplayReport");
  this->Report->setWordWrap(true);
  this->Report->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(this->Report);
  layout->addStretch(1);
}

void DisplayPanel::selectConfigurationItem()
{
  const ViewerSettings& s = this->Current;
  const char* kind = s.From == ViewerSettings::Source::Bundled ? KindBundled
                     : s.From == ViewerSettings::Source::File  ? KindFile
                                                               : KindInline;
  const QString reference =
    s.From == ViewerSettings::Source::Inline ? QString() : QString::fromStdString(s.Reference);
  const QStringList wanted = itemData(kind, reference);
  int index = this->ConfigCombo->findData(wanted);
  if (index < 0)
  {
    // A file or a scene's own configuration: add an item above the separator.
    const QString name = QString::fromStdString(s.Display.Name);
    const QString label = s.From == ViewerSettings::Source::File
                            ? QString("%1 (%2)").arg(name, QFileInfo(reference).fileName())
                            : tr("%1 (in the scene)").arg(name);
    index = this->ConfigCombo->count() - 2; // before the separator and "Open..."
    if (s.From == ViewerSettings::Source::Inline)
    {
      // Only one inline entry: the current scene's.
      const int old = this->ConfigCombo->findData(itemData(KindInline, QString()));
      if (old >= 0)
      {
        this->ConfigCombo->removeItem(old);
        index = this->ConfigCombo->count() - 2;
      }
    }
    this->ConfigCombo->insertItem(index, label, wanted);
    this->ConfigCombo->setItemData(index, reference, Qt::ToolTipRole);
  }
  this->ConfigCombo->setCurrentIndex(index);
}

void DisplayPanel::refresh()
{
  const QSignalBlocker b0(this->EnabledCheck);
  const QSignalBlocker b1(this->ConfigCombo);
  const QSignalBlocker b2(this->ScreenCombo);
  const QSignalBlocker b3(this->StereoCombo);
  const QSignalBlocker b4(this->IpdBox);
  const QSignalBlocker b5(this->NearBox);
  const QSignalBlocker b6(this->FarBox);
  const ViewerSettings& s = this->Current;
  this->EnabledCheck->setChecked(this->Enabled);
  this->selectConfigurationItem();
  const DisplayConfiguration& d = s.Display;
  QStringList screens;
  for (const Screen& screen : d.Screens)
  {
    screens << QString::fromStdString(screen.Name);
  }
  this->ConfigInfo->setText(
    tr("%n screen(s): %1", nullptr, static_cast<int>(d.Screens.size())).arg(screens.join(", ")));
  this->ConfigInfo->setToolTip(QString::fromStdString(d.Description));
  this->ScreenCombo->clear();
  this->ScreenCombo->addItems(screens);
  this->ScreenCombo->setCurrentIndex(s.ScreenIndex);
  this->StereoCombo->setCurrentIndex(this->StereoCombo->findData(static_cast<int>(s.Mode)));
  this->IpdBox->setValue(s.Ipd);
  this->NearBox->setValue(s.Near);
  this->FarBox->setValue(s.Far);
  this->refreshHead();
}

void DisplayPanel::refreshHead()
{
  const HeadPose& h = this->Current.Head;
  const double values[6] = { h.Position[0], h.Position[1], h.Position[2], h.Yaw, h.Pitch, h.Roll };
  for (std::size_t i = 0; i < 6; ++i)
  {
    const QSignalBlocker a(this->HeadBoxes[i]);
    const QSignalBlocker b(this->HeadSliders[i]);
    this->HeadBoxes[i]->setValue(values[i]);
    this->HeadSliders[i]->setValue(
      static_cast<int>(std::lround(values[i] * sliderScale(static_cast<int>(i)))));
  }
  const bool playing = this->isPlaying();
  for (std::size_t i = 0; i < 6; ++i)
  {
    this->HeadBoxes[i]->setEnabled(!playing);
    this->HeadSliders[i]->setEnabled(!playing);
  }
  this->ResetHeadButton->setEnabled(!playing);
  this->StopButton->setEnabled(playing);
}

void DisplayPanel::setReport(const QString& text)
{
  if (this->Report->text() != text)
  {
    this->Report->setText(text);
  }
}

QString DisplayPanel::report() const
{
  return this->Report->text();
}

// ---------------------------------------------------------------------------------------------
// Edits

int DisplayPanel::gestureFor(const QObject* control)
{
  bool dragging = false;
  for (std::size_t i = 0; i < 6; ++i)
  {
    dragging = dragging || (control == this->HeadBoxes[i] && this->HeadSliders[i]->isSliderDown());
  }
  const bool recent = this->LastEdit.isValid() && this->LastEdit.elapsed() < GestureGapMs;
  if (!(control == this->LastControl && (dragging || recent)))
  {
    ++this->Gesture;
  }
  this->LastControl = control;
  this->LastEdit.restart();
  return this->Gesture;
}

void DisplayPanel::write(const std::string& text, int gesture, bool display, bool head)
{
  if (!this->Enabled)
  {
    return;
  }
  ExtensionEditCommand::Sections sections;
  if (display)
  {
    this->SyncedDisplay = this->Current.displaySection();
    sections["display"] = this->SyncedDisplay;
  }
  if (head)
  {
    this->SyncedHead = this->Current.headSection();
    sections["head_pose"] = this->SyncedHead;
  }
  this->SyncedHasDisplay = true;
  const Scene& scene = this->Document.scene();
  bool same = true;
  for (const auto& [key, value] : sections)
  {
    const auto it = scene.Extensions.find(key);
    same = same && it != scene.Extensions.end() && it->second == *value;
  }
  if (!same)
  {
    this->Document.execute(std::make_unique<ExtensionEditCommand>(sections, text, gesture));
  }
}

void DisplayPanel::setViewerCentred(bool on)
{
  if (on == this->Enabled)
  {
    const QSignalBlocker block(this->EnabledCheck);
    this->EnabledCheck->setChecked(on);
    return;
  }
  ++this->Gesture;
  if (on)
  {
    this->Enabled = true;
    this->write("Turn on viewer-centred display", this->Gesture, true, true);
  }
  else
  {
    this->stopTrajectory();
    this->Enabled = false;
    this->SyncedHasDisplay = false;
    this->SyncedDisplay.clear();
    this->SyncedHead.clear();
    const Scene& scene = this->Document.scene();
    if (scene.Extensions.count("display") || scene.Extensions.count("head_pose"))
    {
      this->Document.execute(std::make_unique<ExtensionEditCommand>(
        ExtensionEditCommand::Sections{
          { "display", std::nullopt }, { "head_pose", std::nullopt } },
        "Turn off viewer-centred display",
        this->Gesture));
    }
  }
  {
    const QSignalBlocker block(this->EnabledCheck);
    this->EnabledCheck->setChecked(this->Enabled);
  }
  emit this->viewerCentredChanged(this->Enabled);
  emit this->settingsChanged();
}

void DisplayPanel::useConfiguration(const ViewerSettings& loaded, const QString& what)
{
  this->stopTrajectory();
  const StereoMode mode = this->Current.Mode;
  this->Current = loaded;
  this->Current.Mode = mode; // the user's stereo choice stays
  this->Current.Head = ViewerSettings::defaultHead(this->Current.Display);
  this->StoredHead = this->Current.Head;
  this->refresh();
  if (this->Target)
  {
    this->Target->info("display configuration: " + this->Current.Display.Name + " (" +
                       std::to_string(this->Current.Display.Screens.size()) + " screens)");
  }
  ++this->Gesture;
  this->write(what.toStdString(), this->Gesture, true, true);
  emit this->settingsChanged();
}

bool DisplayPanel::chooseConfiguration(const QString& bundledName)
{
  ViewerSettings loaded = this->Current;
  try
  {
    loaded.loadConfiguration(ViewerSettings::Source::Bundled, bundledName.toStdString());
  }
  catch (const std::exception& e)
  {
    this->refresh();
    emit this->errorOccurred(tr("Cannot use display configuration"), QString::fromUtf8(e.what()));
    return false;
  }
  this->useConfiguration(loaded, tr("Change display configuration"));
  return true;
}

bool DisplayPanel::openConfigurationFile(const QString& path)
{
  ViewerSettings loaded = this->Current;
  try
  {
    if (!QFileInfo::exists(path))
    {
      throw Error(path.toStdString(), "file not found");
    }
    loaded.loadConfiguration(ViewerSettings::Source::File, path.toStdString());
  }
  catch (const std::exception& e)
  {
    this->refresh(); // the combo shows the configuration in use again
    emit this->errorOccurred(tr("Cannot open display configuration"), QString::fromUtf8(e.what()));
    return false;
  }
  this->useConfiguration(loaded, tr("Change display configuration"));
  return true;
}

void DisplayPanel::onConfigurationActivated(int index)
{
  const QStringList entry = this->ConfigCombo->itemData(index).toStringList();
  if (entry.size() != 2)
  {
    this->refresh();
    return;
  }
  const QString kind = entry[0];
  if (kind == QLatin1String(KindOpen))
  {
    this->refresh(); // back to the current item until a file is chosen
    if (UserPrompts::isNonInteractive())
    {
      return;
    }
    const QString path = QFileDialog::getOpenFileName(this,
      tr("Open Display Configuration"),
      QString(),
      tr("Display configurations (*.json);;All files (*)"));
    if (!path.isEmpty())
    {
      this->openConfigurationFile(path);
    }
  }
  else if (kind == QLatin1String(KindBundled))
  {
    this->chooseConfiguration(entry[1]);
  }
  else if (kind == QLatin1String(KindFile))
  {
    this->openConfigurationFile(entry[1]);
  }
  else
  {
    this->refresh(); // the scene's inline configuration is the one in use (or was)
  }
}

void DisplayPanel::setScreen(int index)
{
  if (index < 0 || index >= static_cast<int>(this->Current.Display.Screens.size()))
  {
    return;
  }
  this->Current.ScreenIndex = index;
  const QSignalBlocker block(this->ScreenCombo);
  this->ScreenCombo->setCurrentIndex(index);
  emit this->settingsChanged();
}

void DisplayPanel::setStereoMode(StereoMode mode)
{
  this->Current.Mode = mode;
  {
    const QSignalBlocker block(this->StereoCombo);
    this->StereoCombo->setCurrentIndex(this->StereoCombo->findData(static_cast<int>(mode)));
  }
  ++this->Gesture;
  this->write("Change stereo mode", this->Gesture, true, false);
  emit this->settingsChanged();
}

void DisplayPanel::setHead(const HeadPose& head)
{
  if (this->isPlaying())
  {
    this->stopTrajectory();
  }
  this->Current.Head = head;
  this->StoredHead = head;
  this->refreshHead();
  ++this->Gesture;
  this->write("Move head", this->Gesture, false, true);
  emit this->settingsChanged();
}

void DisplayPanel::onHeadEdited(int index, double value)
{
  {
    const QSignalBlocker block(this->HeadSliders[static_cast<std::size_t>(index)]);
    this->HeadSliders[static_cast<std::size_t>(index)]->setValue(
      static_cast<int>(std::lround(value * sliderScale(index))));
  }
  HeadPose& h = this->Current.Head;
  switch (index)
  {
    case 3:
      h.Yaw = value;
      break;
    case 4:
      h.Pitch = value;
      break;
    case 5:
      h.Roll = value;
      break;
    default:
      h.Position[static_cast<std::size_t>(index)] = value;
      break;
  }
  this->StoredHead = h;
  this->write(
    "Move head", this->gestureFor(this->HeadBoxes[static_cast<std::size_t>(index)]), false, true);
  emit this->settingsChanged();
}

void DisplayPanel::onEyesEdited()
{
  const double nearValue = this->NearBox->value();
  const double farValue = this->FarBox->value();
  if (!(nearValue < farValue))
  {
    this->setReport(
      tr("Near must be less than far (%1 m, %2 m): not applied").arg(nearValue).arg(farValue));
    return;
  }
  this->Current.Ipd = this->IpdBox->value();
  this->Current.Near = nearValue;
  this->Current.Far = farValue;
  emit this->settingsChanged();
}

// ---------------------------------------------------------------------------------------------
// The document

QString DisplayPanel::sourceName() const
{
  const std::string& path = this->Document.path();
  return path.empty() ? QString::fromStdString(this->Document.scene().Name)
                      : QString::fromStdString(path);
}

void DisplayPanel::sceneChanged(const SceneChange& change)
{
  if (change.What != SceneChange::Kind::Reset && change.What != SceneChange::Kind::Settings)
  {
    return;
  }
  const Scene& scene = this->Document.scene();
  if (change.What == SceneChange::Kind::Reset && !this->Tracker)
  {
    // Plugins/#9: the scene's remembered tracker fills the source (connecting is the user's).
    try
    {
      const std::string spec = SceneChoices::tracker(scene);
      if (!spec.empty())
      {
        this->setTrackerSource(QString::fromStdString(spec));
      }
    }
    catch (const std::exception& e)
    {
      emit this->errorOccurred(tr("Head tracker"), QString::fromUtf8(e.what()));
    }
  }
  const auto display = scene.Extensions.find("display");
  const auto head = scene.Extensions.find("head_pose");
  const bool hasDisplay = display != scene.Extensions.end();
  const std::string displayText = hasDisplay ? display->second : std::string();
  const std::string headText = head != scene.Extensions.end() ? head->second : std::string();
  const bool reset = change.What == SceneChange::Kind::Reset;
  if (!reset && hasDisplay == this->SyncedHasDisplay && displayText == this->SyncedDisplay &&
      headText == this->SyncedHead)
  {
    return; // what this panel wrote itself
  }
  if (reset || !hasDisplay)
  {
    this->stopTrajectory();
  }
  this->SyncedHasDisplay = hasDisplay;
  this->SyncedDisplay = displayText;
  this->SyncedHead = headText;
  const bool wasEnabled = this->Enabled;
  if (!hasDisplay)
  {
    this->Enabled = false;
  }
  else
  {
    try
    {
      ViewerSettings loaded = ViewerSettings::fromScene(scene, this->sourceName().toStdString());
      if (!reset && loaded.sameConfiguration(this->Current))
      {
        // An undo or redo: keep what the scene does not store.
        loaded.ScreenIndex = this->Current.ScreenIndex;
        loaded.Ipd = this->Current.Ipd;
        loaded.Near = this->Current.Near;
        loaded.Far = this->Current.Far;
      }
      this->stopTrajectory();
      this->Current = loaded;
      this->StoredHead = loaded.Head;
      this->Enabled = true;
    }
    catch (const std::exception& e)
    {
      this->Enabled = false;
      this->refresh();
      emit this->errorOccurred(
        tr("Cannot use the scene's display set-up"), QString::fromUtf8(e.what()));
      if (wasEnabled)
      {
        emit this->viewerCentredChanged(false);
      }
      emit this->settingsChanged();
      return;
    }
  }
  this->refresh();
  if (wasEnabled != this->Enabled)
  {
    emit this->viewerCentredChanged(this->Enabled);
  }
  emit this->settingsChanged();
}

// ---------------------------------------------------------------------------------------------
// Trajectory

bool DisplayPanel::playTrajectory(const QString& path)
{
  HeadTrajectory loaded;
  try
  {
    loaded = HeadTrajectory::load(path);
  }
  catch (const std::exception& e)
  {
    emit this->errorOccurred(tr("Cannot play head trajectory"), QString::fromUtf8(e.what()));
    return false;
  }
  this->stopTrajectory();
  this->Trajectory = loaded;
  this->TrajectoryName = QFileInfo(path).fileName();
  this->StoredHead = this->Current.Head;
  this->PlayClock.start();
  this->Player.start();
  this->TrajectoryLabel->setText(tr("Playing %1: %2 samples, %3 s")
                                   .arg(this->TrajectoryName)
                                   .arg(this->Trajectory.samples().size())
                                   .arg(this->Trajectory.duration(), 0, 'f', 2));
  if (this->Target)
  {
    this->Target->info("playing head trajectory " + path.toStdString() + " (" +
                       std::to_string(this->Trajectory.samples().size()) + " samples)");
  }
  this->showTrajectoryAt(0.0);
  return true;
}

void DisplayPanel::showTrajectoryAt(double seconds)
{
  if (this->Trajectory.samples().empty())
  {
    return;
  }
  this->Current.Head = this->Trajectory.sample(seconds, this->StoredHead);
  this->refreshHead();
  emit this->settingsChanged();
}

void DisplayPanel::onTick()
{
  const double t = static_cast<double>(this->PlayClock.elapsed()) / 1000.0;
  if (t >= this->Trajectory.duration())
  {
    this->showTrajectoryAt(this->Trajectory.duration());
    this->stopTrajectory();
    emit this->trajectoryFinished();
    return;
  }
  this->showTrajectoryAt(t);
}

void DisplayPanel::stopTrajectory()
{
  if (!this->Player.isActive())
  {
    return;
  }
  this->Player.stop();
  this->Current.Head = this->StoredHead;
  this->TrajectoryLabel->setText(tr("Stopped %1").arg(this->TrajectoryName));
  this->refreshHead();
  emit this->settingsChanged();
}

// ---------------------------------------------------------------------------------------------
// Tracker driver (plugins/#9)

bool DisplayPanel::connectTracker(const QString& spec)
{
  std::unique_ptr<TrackerDriver> driver;
  try
  {
    driver = TrackerDriverRegistry::instance().open(spec.toStdString());
  }
  catch (const std::exception& e)
  {
    this->TrackerLabel->setText(tr("Not connected: %1").arg(QString::fromUtf8(e.what())));
    emit this->errorOccurred(tr("Cannot open head tracker"), QString::fromUtf8(e.what()));
    return false;
  }
  this->disconnectTracker();
  this->stopTrajectory();
  this->Tracker = std::move(driver);
  this->TrackerSpecText = spec;
  this->StoredHead = this->Current.Head;
  this->TrackerButton->setText(tr("Disconnect"));
  this->TrackerLabel->setText(tr("Connected to %1, waiting for poses").arg(spec));
  this->PlayButton->setEnabled(false);
  if (this->Target)
  {
    this->Target->info("head tracker " + spec.toStdString() + " connected");
  }
  this->TrackerTimer.start();
  // Remembered in the scene (extensions.tracker, an undoable edit) and, by the main window,
  // in the settings.
  const Scene& scene = this->Document.scene();
  if (SceneChoices::tracker(scene) != spec.toStdString())
  {
    this->Document.execute(std::make_unique<ExtensionEditCommand>(
      ExtensionEditCommand::Sections{ { "extensions",
        SceneChoices::withEntry(scene, SceneChoices::TrackerKey, spec.toStdString()) } },
      "Head tracker " + spec.toStdString(),
      ++this->Gesture));
  }
  emit this->trackerConnected(spec);
  return true;
}

QString DisplayPanel::trackerSource() const
{
  return this->TrackerCombo->currentData().toString() + ":" + this->TrackerEdit->text().trimmed();
}

void DisplayPanel::setTrackerSource(const QString& spec)
{
  this->refreshTrackerDrivers();
  const int colon = spec.indexOf(QLatin1Char(':'));
  const QString driver = colon < 0 ? spec : spec.left(colon);
  const int index = this->TrackerCombo->findData(driver);
  if (index >= 0)
  {
    this->TrackerCombo->setCurrentIndex(index);
    this->TrackerEdit->setText(colon < 0 ? QString() : spec.mid(colon + 1));
  }
  else
  {
    this->TrackerEdit->setText(spec);
  }
}

void DisplayPanel::refreshTrackerDrivers()
{
  const QString current = this->TrackerCombo->currentData().toString();
  const QSignalBlocker block(this->TrackerCombo);
  this->TrackerCombo->clear();
  for (const auto& e : TrackerDriverRegistry::instance().entries())
  {
    this->TrackerCombo->addItem(
      QString::fromStdString(e.Label + " [" + e.Provider + "]"), QString::fromStdString(e.Name));
    this->TrackerCombo->setItemData(
      this->TrackerCombo->count() - 1, QString::fromStdString(e.Help), Qt::ToolTipRole);
  }
  const int keep = this->TrackerCombo->findData(current);
  this->TrackerCombo->setCurrentIndex(keep >= 0 ? keep : 0);
}

bool DisplayPanel::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == this->TrackerCombo &&
      (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::KeyPress))
  {
    this->refreshTrackerDrivers(); // the list about to open shows plugins' drivers too
  }
  return QWidget::eventFilter(watched, event);
}

void DisplayPanel::showEvent(QShowEvent* event)
{
  this->refreshTrackerDrivers();
  QWidget::showEvent(event);
}

int DisplayPanel::pollTracker()
{
  if (!this->Tracker)
  {
    return 0;
  }
  std::optional<TrackerSample> newest;
  int taken = 0;
  while (taken < 1000)
  {
    std::optional<TrackerSample> s = this->Tracker->poll(0.0);
    if (!s)
    {
      break;
    }
    newest = s;
    ++taken;
  }
  if (!this->Tracker->problem().empty())
  {
    this->TrackerLabel->setText(
      tr("%1: %2").arg(this->TrackerSpecText, QString::fromStdString(this->Tracker->problem())));
  }
  if (newest)
  {
    this->Current.Head = newest->Pose;
    this->TrackerLabel->setText(
      tr("%1: t = %2 s").arg(this->TrackerSpecText).arg(newest->Time, 0, 'f', 3));
    this->refreshHead();
    emit this->settingsChanged();
  }
  if (this->Tracker->finished())
  {
    this->disconnectTracker();
  }
  return taken;
}

void DisplayPanel::disconnectTracker()
{
  if (!this->Tracker)
  {
    return;
  }
  this->TrackerTimer.stop();
  this->Tracker->close();
  this->Tracker.reset();
  this->TrackerButton->setText(tr("Connect"));
  this->TrackerLabel->setText(tr("Disconnected from %1").arg(this->TrackerSpecText));
  this->PlayButton->setEnabled(true);
  this->Current.Head = this->StoredHead;
  this->refreshHead();
  emit this->settingsChanged();
}
} // namespace gui
} // namespace parallax
