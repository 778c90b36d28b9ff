// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxProbePanel_h
#define pxProbePanel_h

#include "pxMeasureWidgets.h"
#include "pxScene.h"

#include <QDockWidget>

#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPlainTextEdit;
class QSpinBox;
class vtkActor;
class vtkCallbackCommand;
class vtkObject;

namespace parallax
{
namespace gui
{
class MainWindow;
class PlotWidget;

/** What a click in the view found. */
struct PickResult
{
  bool Hit = false;
  NodeId Node = NoNode;
  std::array<double, 3> World{ 0, 0, 0 };
  std::array<double, 3> Local{ 0, 0, 0 }; // in the object's own coordinates
  long long PointId = -1;
  long long CellId = -1;
  /** Image data: the voxel nearest the position (or the one a volume ray stopped in). */
  bool Voxel = false;
  std::array<int, 3> Ijk{ 0, 0, 0 };
  double VoxelValue = 0.0;
  /** Every array there: point arrays at the point (interpolated in volumes), cell arrays. */
  std::vector<std::pair<std::string, std::vector<double>>> Values;
  std::string text() const;
};

/**
 * The Probe dock (Tools > Probe and measure): click in the view to see the position, point
 * and cell ids and every array value there (a volume's voxel value); the distance between the
 * last two picks and the angle at the middle one of the last three; distance and angle
 * widgets (vtkDistanceWidget, vtkAngleWidget) with draggable handles; a line probe with a chart
 * of an array along the line; statistics (range, mean, standard deviation, histogram) of an
 * array of the selected object.
 */
class ProbePanel : public QDockWidget
{
public:
  explicit ProbePanel(MainWindow& window);
  ~ProbePanel() override;

  /** Pick at a display position (VTK's, origin bottom left) as a click does. */
  PickResult pickAt(int x, int y);
  const PickResult& lastPick() const { return this->Last; }
  /** The picked positions the measurement uses (world), newest last, at most three. */
  const std::vector<std::array<double, 3>>& picks() const { return this->Picks; }
  /** |p1 - p0| of the last two picks (-1 with fewer). */
  double distance() const;
  /** The angle at the middle one of the last three picks, degrees (-1 with fewer). */
  double angle() const;
  void clearPicks();

  /**
   * VTK's measurement widgets in the view (vtkDistanceWidget, vtkAngleWidget): placed at the
   * last two (three) picks, else across the scene's bounds; their handles can be dragged and
   * widgetLabel() shows the values. False (status) without a scene.
   */
  bool showDistanceWidget();
  bool showAngleWidget();
  void removeWidgets();
  MeasureWidgets& measureWidgets() { return this->Widgets; }
  QLabel* widgetLabel() const { return this->WidgetValues; }

  /** Probe the selected object along the line in the controls; false (status) if not. */
  bool probeLine();
  /** Statistics of the array chosen in the controls; false (status) if not. */
  bool computeStatistics();
  /** Fill the array lists from the selected object. */
  void refresh();

  QCheckBox* pickBox() const { return this->PickOn; }
  /** The interactor picking listens to (null when off). */
  vtkObject* observedInteractor() const { return this->Observed; }
  QDoubleSpinBox* lineEnd(int end, int k) const { return this->LineEnds[3 * end + k]; }
  QSpinBox* samplesBox() const { return this->Samples; }
  QComboBox* lineArrayBox() const { return this->LineArray; }
  PlotWidget* lineChart() const { return this->LineChart; }
  QComboBox* statsArrayBox() const { return this->StatsArray; }
  QSpinBox* binsBox() const { return this->Bins; }
  PlotWidget* histogram() const { return this->Histogram; }
  QPlainTextEdit* statsText() const { return this->StatsText; }
  QPlainTextEdit* pickText() const { return this->PickText; }
  QLabel* measureLabel() const { return this->Measure; }
  QLabel* statusLabel() const { return this->Status; }

private:
  void installMouse(bool on);
  static void onMouse(vtkObject* caller, unsigned long event, void* self, void* data);
  void updateMarkers();
  void updateWidgetLabel();

  MainWindow& Main;
  PickResult Last;
  std::vector<std::array<double, 3>> Picks;
  vtkSmartPointer<vtkActor> Markers;
  vtkSmartPointer<vtkCallbackCommand> MouseCommand;
  vtkWeakPointer<vtkObject> Observed; // the interactor, which may go first at exit
  std::array<int, 2> PressedAt{ -1, -1 };

  QCheckBox* PickOn = nullptr;
  QPlainTextEdit* PickText = nullptr;
  QLabel* Measure = nullptr;
  QLabel* WidgetValues = nullptr;
  MeasureWidgets Widgets;
  bool WantDistance = false, WantAngle = false; // shown (again after a view swap)
  std::array<parallax::Measure::Point, 2> DistancePoints{};
  std::array<parallax::Measure::Point, 3> AnglePoints{};
  std::array<QDoubleSpinBox*, 6> LineEnds{};
  QSpinBox* Samples = nullptr;
  QComboBox* LineArray = nullptr;
  PlotWidget* LineChart = nullptr;
  QComboBox* StatsArray = nullptr;
  QSpinBox* Bins = nullptr;
  PlotWidget* Histogram = nullptr;
  QPlainTextEdit* StatsText = nullptr;
  QLabel* Status = nullptr;
};
} // namespace gui
} // namespace parallax

#endif
