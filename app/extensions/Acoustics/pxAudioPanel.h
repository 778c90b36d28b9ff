// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxAudioPanel_h
#define pxAudioPanel_h

#include "pxScene.h"

#include <QDockWidget>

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
namespace gui
{
class MainWindow;

/**
 * The Audio dock (3-D acoustics): the HRTF file, the output mode (headphones, or two
 * loudspeakers with crosstalk cancellation), the output gain, sounds attached to scene
 * objects (an undoable edit of the scene's "sounds" section: a sound file or a generated tone
 * or noise on the selected node), the HRTF's measurement directions as points around the
 * listener in the 3-D view, and rendering of the scene's sounds to a WAV/FLAC file with a
 * progress bar (in a worker thread, cancellable).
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

  QLineEdit* hrtfEdit() const { return this->Hrtf; }
  QComboBox* modeBox() const { return this->Mode; }
  QDoubleSpinBox* gainBox() const { return this->Gain; }
  QCheckBox* directionsBox() const { return this->Directions; }
  QProgressBar* progressBar() const { return this->Progress; }
  QLabel* statusLabel() const { return this->Status; }
  vtkActor* directionsActor() const;

private:
  struct Job;
  std::shared_ptr<Job> prepare(const QString& path, QString* why);
  void refresh();
  void join();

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
  vtkSmartPointer<vtkActor> DirectionsActor;
  std::thread Worker;
  std::atomic<bool> Done{ true };
  std::shared_ptr<Job> Running;
};
} // namespace gui
} // namespace parallax

#endif
