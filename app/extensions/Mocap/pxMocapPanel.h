// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMocapPanel_h
#define pxMocapPanel_h

#include <QDockWidget>
#include <QString>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

class QListWidget;
class QLabel;
class QSpinBox;
class QTabWidget;
class QPushButton;
class QSlider;
class QTableWidget;
class QTimer;
class QDoubleSpinBox;
class QCheckBox;
class vtkActor;
class vtkBillboardTextActor3D;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkPxBvhReader;
class vtkPxMarkerTrialReader;
class vtkRenderer;

namespace parallax
{
struct MarkerTrial;
namespace gui
{
class MainWindow;
class MocapChart;

/**
 * The motion-capture dock: open a trial (C3D, TRC, marker CSV, BVH), show its markers in the 3D
 * view (valid markers as spheres; a BVH's joints with its skeleton as lines), a timeline
 * (play/pause, step, scrub, speed, loop; frame number and time shown) and a marker table (label,
 * valid, x, y, z of the current frame), marker labels, marker trails (the last N frames of every
 * marker as polylines in the 3D view), the axes of every C3D ROTATION pose at the frame, and
 * charts of the coordinates and residuals of the markers chosen in the marker list and of the
 * analog channels chosen in the analog list (several at once), with a cursor at the current time
 * (zoom, pan, reset: MocapChart). The file is read once: the charts, trails and table use the
 * samples the VTK reader parsed. frameChanged() tells other docks (the Segments dock) where the
 * timeline is.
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

  /** The open trial's markers (as readMarkerTrial gives them), or nullptr. */
  const MarkerTrial* trial() const;
  /** The reader of the open trial (it holds the parsed file). */
  vtkPxMarkerTrialReader* reader() const;
  /** The open file (empty if none). */
  QString filePath() const { return this->Path; }
  /** Chart this marker alone (index into the labels). */
  void selectMarker(int marker);
  /** Chart these markers (x, y, z of each; a residual series each). */
  void selectMarkers(const std::vector<int>& markers);
  /** The first charted marker, -1 if none. */
  int selectedMarker() const;
  std::vector<int> selectedMarkers() const;
  /** Chart this analog channel alone (C3D files with analog data). */
  void selectAnalogChannel(int channel);
  void selectAnalogChannels(const std::vector<int>& channels);
  int selectedAnalogChannel() const;
  std::vector<int> selectedAnalogChannels() const;
  int analogChannelCount() const;
  /** The C3D ROTATION poses at the frame: three lines (x red, y green, z blue) per valid pose. */
  vtkActor* rotationActor() const { return this->RotationActor; }
  vtkPolyData* rotationAxes() const { return this->RotationAxes; }
  /** Length of the drawn rotation axes (file units; default 100 mm, 0.1 m). */
  void setRotationAxisLength(double length);
  /** Trails: the last `frames` frames of every marker (0: off). */
  void setTrailLength(int frames);
  int trailLength() const;
  MocapChart* coordinateChart() const { return this->CoordinateChart; }
  MocapChart* residualChart() const { return this->ResidualChart; }
  MocapChart* analogChart() const { return this->AnalogChart; }
  vtkActor* trailActor() const { return this->TrailActor; }
  /** Marker labels in the 3D view (one text per marker at its position; hidden when invalid). */
  void setLabelsVisible(bool visible);
  int labelCount() const { return static_cast<int>(this->Labels.size()); }
  vtkBillboardTextActor3D* labelActor(int i) const;
  vtkPolyData* trails() const { return this->Trails; }

Q_SIGNALS:
  /** The current frame changed (0-based index into the open trial, and its time in s). */
  void frameChanged(int frame, double time);

private:
  void advance();
  void showFrame();
  void updateTrails();
  void updateLabels(vtkPolyData* markers);
  void updateMarkerCharts();
  void updateAnalogChart();
  void updateRotations();

  MainWindow& Window;
  vtkSmartPointer<vtkPxMarkerTrialReader> Reader;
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
  QListWidget* MarkerChoice = nullptr;
  QListWidget* AnalogChoice = nullptr;
  QSpinBox* TrailFrames = nullptr;
  QCheckBox* ShowLabels = nullptr;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> Labels;
  QTabWidget* Charts = nullptr;
  MocapChart* CoordinateChart = nullptr;
  MocapChart* ResidualChart = nullptr;
  MocapChart* AnalogChart = nullptr;
  vtkNew<vtkPolyData> Trails;
  vtkNew<vtkPolyDataMapper> TrailMapper;
  vtkNew<vtkActor> TrailActor;
  vtkNew<vtkPolyData> RotationAxes;
  vtkNew<vtkPolyDataMapper> RotationMapper;
  vtkNew<vtkActor> RotationActor;
  double AxisLength = 0.0; // 0: from the units
  bool HasTrial = false;
  QString Path;
  int Frames = 0;
  int Frame = 0;
  double Rate = 0.0;
  std::vector<double> Times;
};
} // namespace gui
} // namespace parallax

#endif
