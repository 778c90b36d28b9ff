// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDisplayPanel_h
#define pxDisplayPanel_h

#include "pxHeadTrajectory.h"
#include "pxTrackerDriver.h" // plugins/#9: tracker-driver source
#include "pxViewerSettings.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <array>
#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;

namespace parallax
{
class Reporter;
class SceneDocument;
struct SceneChange;

namespace gui
{
/**
 * The "Display" dock: the viewer-centred set-up of the main view. A switch for the mode, the
 * display configuration (bundled or from a file), the screen the main view shows, the stereo
 * mode, IPD, near and far, the head pose (position in metres, yaw/pitch/roll in degrees) and
 * playback of a recorded head trajectory (CSV, see HeadTrajectory).
 *
 * While the mode is on, the scene's "display" and "head_pose" sections hold the
 * configuration, stereo mode and head, and every change of them is an undoable edit through
 * the SceneDocument (one head-slider drag is one step); turning the mode on or off adds or
 * removes the sections. Screen, IPD, near and far are not in the scene format and are not
 * edits. A trajectory being played moves the head of the views only; the scene keeps its
 * head pose, which comes back on Stop.
 *
 * The panel does not render: it says settingsChanged() and the main window updates the
 * stereo pass and the room view. Failures (bad configuration file, bad trajectory, a scene
 * whose display section cannot be used) are reported with errorOccurred().
 */
class DisplayPanel : public QWidget
{
  Q_OBJECT

public:
  DisplayPanel(SceneDocument& document, Reporter* reporter, QWidget* parent = nullptr);
  ~DisplayPanel() override;

  /** What the views show now (with the trajectory's head while one plays). */
  const ViewerSettings& settings() const { return this->Current; }
  bool isViewerCentred() const { return this->Enabled; }

  /** Turn viewer-centred mode on or off, as the switch does (an undoable edit). */
  void setViewerCentred(bool on);
  /** The document changed; call after the 3D view has caught up with it. */
  void sceneChanged(const SceneChange& change);

  /** Choose a bundled configuration ("monitor", "workbench", "cave4", "cave5"). */
  bool chooseConfiguration(const QString& bundledName);
  /** Load a configuration file; on failure errorOccurred() and nothing changes. */
  bool openConfigurationFile(const QString& path);
  void setScreen(int index);
  void setStereoMode(StereoMode mode);
  void setHead(const HeadPose& head);

  /** Start playing a trajectory file; on failure errorOccurred() and false. */
  bool playTrajectory(const QString& path);
  void stopTrajectory();
  bool isPlaying() const { return this->Player.isActive(); }
  /** Show the trajectory's pose this many seconds after its start (what the timer does). */
  void showTrajectoryAt(double seconds);

  // Plugins/#9 hook: a live head from a tracker driver (TrackerDriverRegistry, plugins').
  /** Open "DRIVER:ARGUMENT[?options]" and follow its poses; on failure errorOccurred(). */
  bool connectTracker(const QString& spec);
  void disconnectTracker();
  bool isTracking() const { return static_cast<bool>(this->Tracker); }
  /** Take the newest pose the tracker has (what the tracker timer does); poses taken. */
  int pollTracker();
  /**
   * Fill the driver list from TrackerDriverRegistry (plugins load after the panel is built:
   * done when the panel is shown and when the list is opened).
   */
  void refreshTrackerDrivers();
  /**
   * Show spec ("DRIVER:ARGUMENT") in the driver list and source field without connecting:
   * the remembered tracker (the scene's extensions.tracker, else the settings'). Unknown
   * drivers keep the list as it is and only fill the source field.
   */
  void setTrackerSource(const QString& spec);
  /** The spec the driver list and source field make. */
  QString trackerSource() const;

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void showEvent(QShowEvent* event) override;

public:
  /** The line under the controls that says what the main view shows. */
  void setReport(const QString& text);
  QString report() const;

  // The editors, for tests.
  QCheckBox* viewerCentredCheck() const { return this->EnabledCheck; }
  QComboBox* configurationCombo() const { return this->ConfigCombo; }
  QComboBox* screenCombo() const { return this->ScreenCombo; }
  QComboBox* stereoCombo() const { return this->StereoCombo; }
  QDoubleSpinBox* ipdBox() const { return this->IpdBox; }
  QDoubleSpinBox* nearBox() const { return this->NearBox; }
  QDoubleSpinBox* farBox() const { return this->FarBox; }
  /** 0..5: x, y, z, yaw, pitch, roll. */
  QDoubleSpinBox* headBox(int index) const { return this->HeadBoxes[index]; }
  QSlider* headSlider(int index) const { return this->HeadSliders[index]; }
  QPushButton* playButton() const { return this->PlayButton; }
  QPushButton* stopButton() const { return this->StopButton; }

signals:
  /** The views must follow settings(). */
  void settingsChanged();
  void viewerCentredChanged(bool on);
  void errorOccurred(const QString& title, const QString& text);
  void trajectoryFinished();
  /** Plugins/#9: a tracker was connected (the main window remembers spec in settings). */
  void trackerConnected(const QString& spec);

private:
  void buildUi();
  void refresh();
  void refreshHead();
  void selectConfigurationItem();
  void useConfiguration(const ViewerSettings& loaded, const QString& what);
  void onConfigurationActivated(int index);
  void onHeadEdited(int index, double value);
  void onEyesEdited();
  void write(const std::string& text, int gesture, bool display, bool head);
  int gestureFor(const QObject* control);
  void onTick();
  QString sourceName() const;

  SceneDocument& Document;
  Reporter* Target;
  ViewerSettings Current;
  bool Enabled = false;
  std::string SyncedDisplay; // the sections as last written or read
  std::string SyncedHead;
  bool SyncedHasDisplay = false;

  HeadTrajectory Trajectory;
  QString TrajectoryName;
  HeadPose StoredHead;
  QTimer Player;
  QElapsedTimer PlayClock;
  std::unique_ptr<TrackerDriver> Tracker; // plugins/#9
  QTimer TrackerTimer;
  QString TrackerSpecText;

  QCheckBox* EnabledCheck = nullptr;
  QComboBox* ConfigCombo = nullptr;
  QLabel* ConfigInfo = nullptr;
  QComboBox* ScreenCombo = nullptr;
  QComboBox* StereoCombo = nullptr;
  QDoubleSpinBox* IpdBox = nullptr;
  QDoubleSpinBox* NearBox = nullptr;
  QDoubleSpinBox* FarBox = nullptr;
  QGroupBox* HeadGroup = nullptr;
  std::array<QDoubleSpinBox*, 6> HeadBoxes{};
  std::array<QSlider*, 6> HeadSliders{};
  QPushButton* ResetHeadButton = nullptr;
  QPushButton* PlayButton = nullptr;
  QPushButton* StopButton = nullptr;
  QLabel* TrajectoryLabel = nullptr;
  QComboBox* TrackerCombo = nullptr; // plugins/#9
  QLineEdit* TrackerEdit = nullptr;
  QPushButton* TrackerButton = nullptr;
  QLabel* TrackerLabel = nullptr;
  QLabel* Report = nullptr;

  int Gesture = 0;
  const QObject* LastControl = nullptr;
  QElapsedTimer LastEdit;
};
} // namespace gui
} // namespace parallax

#endif
