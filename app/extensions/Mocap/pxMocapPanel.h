// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMocapPanel_h
#define pxMocapPanel_h

#include <QDockWidget>
#include <QString>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;
class QTimer;
class QDoubleSpinBox;
class QCheckBox;
class vtkActor;
class vtkPolyDataMapper;
class vtkPxBvhReader;
class vtkPxMarkerTrialReader;
class vtkRenderer;

namespace parallax
{
namespace gui
{
class MainWindow;

/**
 * The motion-capture dock: open a trial (C3D, TRC, marker CSV, BVH), show its markers in the 3D
 * view (valid markers as spheres; a BVH's joints with its skeleton as lines), a timeline
 * (play/pause, step, scrub, speed, loop; frame number and time shown) and a marker table (label,
 * valid, x, y, z of the current frame).
 */
class MocapPanel : public QDockWidget
{
  Q_OBJECT

public:
  explicit MocapPanel(MainWindow& window);
  ~MocapPanel() override;

  /** Open a trial; false (and an error in the log) when it cannot be read. */
  bool openTrial(const QString& path);
  /** Frames of the open trial (0 if none). */
  int frameCount() const { return this->Frames; }
  /** 0-based current frame. */
  int currentFrame() const { return this->Frame; }
  void setFrame(int frame);
  void play();
  void pause();
  bool isPlaying() const;
  void step(int delta);
  QTableWidget* markerTable() const { return this->Table; }
  QLabel* frameLabel() const { return this->FrameText; }
  /** The trial's summary, or the reason it could not be opened. */
  QLabel* fileLabel() const { return this->FileText; }
  vtkActor* markerActor() const { return this->Actor; }
  /** BVH trials: the skeleton (one line per bone); hidden for marker trials. */
  vtkActor* skeletonActor() const { return this->SkeletonActor; }

private:
  void advance();
  void showFrame();

  MainWindow& Window;
  vtkNew<vtkPxMarkerTrialReader> Reader;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkPxBvhReader> Skeleton;
  vtkNew<vtkPolyDataMapper> SkeletonMapper;
  vtkNew<vtkActor> SkeletonActor;
  bool IsBvh = false;
  vtkSmartPointer<vtkRenderer> Renderer;
  QLabel* FileText = nullptr;
  QLabel* FrameText = nullptr;
  QSlider* Slider = nullptr;
  QPushButton* PlayButton = nullptr;
  QDoubleSpinBox* Speed = nullptr;
  QCheckBox* Loop = nullptr;
  QTableWidget* Table = nullptr;
  QTimer* Timer = nullptr;
  int Frames = 0;
  int Frame = 0;
  double Rate = 0.0;
  std::vector<double> Times;
};
} // namespace gui
} // namespace parallax

#endif
