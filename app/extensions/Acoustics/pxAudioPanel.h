// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxAudioPanel_h
#define pxAudioPanel_h

#include "pxScene.h"

#include <QDockWidget>

#include <QTimer>

#include <vtkSmartPointer.h>

#include <atomic>
#include <memory>
#include <thread>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class vtkActor;

namespace parallax
{
class AudioOutput;
class StreamingRenderer;

namespace gui
{
class MainWindow;

/**
 * The Audio dock (3-D acoustics): the HRTF file, the output mode (headphones, or two
 * loudspeakers with crosstalk cancellation), the output gain, sounds attached to scene
 * objects (an undoable edit of the scene's "sounds" section: a sound file or a generated tone
 * or noise on the selected node), the HRTF's measurement directions as points around the
 * listener in the 3-D view, rendering of the scene's sounds to a WAV/FLAC file with a
 * progress bar (in a worker thread, cancellable), and real-time playback through the sound
 * card (PortAudio) with the stream's latency shown. With "Listener follows the head pose" the
 * listener is the Display dock's head (its head pose, or the trajectory it plays) instead of
 * the sounds section's listener: in files (the pose when rendering starts) and live while
 * playing.
 */
class AudioPanel : public QDockWidget
{
public:
  explicit AudioPanel(MainWindow& window);
  ~AudioPanel() override;

  /**
   * Attach a sound to node: file (a sound file) or, when empty, a generated signal ("sine" or
   * "noise"). Returns false (and reports why) when the node does not exist.
   */
  bool attachSound(NodeId node, const QString& file, const QString& signal = QString());
  /** Render the scene's sounds to path now (blocking); false and why on failure. */
  bool renderToFile(const QString& path, QString* why = nullptr);
  /** The same in a worker thread (the button); progress in progressBar(). */
  void startRender(const QString& path);
  bool rendering() const { return this->Worker.joinable() && !this->Done.load(); }
  void showDirections(bool on);
  /**
   * Start real-time playback of the scene's sounds; false (and the reason in statusLabel()
   * and why) when it cannot start, for example when there is no sound device.
   */
  bool play(QString* why = nullptr);
  void stopPlayback();
  bool playing() const;
  /** The listener's head pose now (the Display dock's head when following it). */
  Transform listenerHead() const;
  /** Latency line of the running (or last) stream. */
  QString latencyText() const;

  QLineEdit* hrtfEdit() const { return this->Hrtf; }
  QComboBox* modeBox() const { return this->Mode; }
  QDoubleSpinBox* gainBox() const { return this->Gain; }
  QCheckBox* directionsBox() const { return this->Directions; }
  QProgressBar* progressBar() const { return this->Progress; }
  QCheckBox* followHeadBox() const { return this->FollowHead; }
  /**
   * A motion-capture trial (C3D, TRC, marker CSV) whose fitted head segment is the listener
   * (when not following the head pose); empty: the sounds section's listener.
   */
  QLineEdit* headTrialEdit() const { return this->HeadTrialFile; }
  /**
   * Take the trial open in the Motion capture dock as the head trial (its file goes into
   * headTrialEdit()); false, and why, when there is no such dock, no trial open in it, or the
   * open file is a BVH skeleton (the head is fitted from marker trials).
   */
  bool useMocapTrial(QString* why = nullptr);
  /** "From Mocap dock": useMocapTrial(), the reason in the status line if it fails. */
  QPushButton* headTrialFromMocapButton() const { return this->TrialFromMocap; }
  /** The head segment: "markers A,B,C[,...]" or a segment-definition file. */
  QLineEdit* headSegmentEdit() const { return this->HeadSegment; }
  /** Output device for Play: a name, part of one, or an index; empty: the default device. */
  QLineEdit* deviceEdit() const { return this->Device; }
  /** The renderer the sound card is playing (nullptr when not playing). */
  StreamingRenderer* liveRenderer() const { return this->Live.get(); }
  QPushButton* playButton() const { return this->PlayButton; }
  QPushButton* stopButton() const { return this->StopButton; }
  QLabel* latencyLabel() const { return this->Latency; }
  QLabel* statusLabel() const { return this->Status; }
  vtkActor* directionsActor() const;

private:
  struct Job;
  std::shared_ptr<Job> prepare(const QString& path, QString* why);
  void refresh();
  void join();
  void pollPlayback();

  MainWindow& Window;
  QLineEdit* Hrtf;
  QComboBox* Mode;
  QDoubleSpinBox* Gain;
  QCheckBox* Directions;
  QLabel* Sources;
  QPushButton* Render;
  QPushButton* Cancel;
  QProgressBar* Progress;
  QLabel* Status;
  QCheckBox* FollowHead;
  QLineEdit* HeadTrialFile;
  QPushButton* TrialFromMocap;
  QLineEdit* HeadSegment;
  QLineEdit* Device;
  QPushButton* PlayButton;
  QPushButton* StopButton;
  QLabel* Latency;
  QTimer PlayTimer;
  std::shared_ptr<StreamingRenderer> Live;
  std::unique_ptr<AudioOutput> Output;
  vtkSmartPointer<vtkActor> DirectionsActor;
  std::thread Worker;
  std::atomic<bool> Done{ true };
  std::shared_ptr<Job> Running;
};
} // namespace gui
} // namespace parallax

#endif
