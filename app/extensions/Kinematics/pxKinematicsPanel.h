// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxKinematicsPanel_h
#define pxKinematicsPanel_h

#include <QDockWidget>
#include <QMetaObject>
#include <QPointer>
#include <QString>

#include <vtkNew.h>
#include <vtkWeakPointer.h>

#include <memory>

class QLabel;
class QSpinBox;
class QTableWidget;
class vtkActor;
class vtkPxSegmentAxesSource;
class vtkRenderer;

namespace parallax
{
namespace gui
{
class MainWindow;
class MocapChart;
class MocapPanel;

/**
 * The Segments dock: fit the rigid segments of a segment-definition file to a dynamic trial
 * (reference from a static trial, as `parallax fit`), draw the fitted segments of the current
 * frame as axes in the 3D view, and list every segment with its definition, valid and
 * degenerate frame counts, mean residual and the residual of the current frame, with a chart of
 * every segment's residual over time. After a fit the dynamic trial is opened in the Motion
 * capture dock and the two follow one timeline: moving its frame moves the fitted segments,
 * their residuals and the chart's cursor (and the Frame box moves the timeline).
 */
class KinematicsPanel : public QDockWidget
{
  Q_OBJECT

public:
  explicit KinematicsPanel(MainWindow& window);
  ~KinematicsPanel() override;

  /** Fit; false (and the error in the log) when a file cannot be used. */
  bool fit(const QString& staticTrial, const QString& dynamicTrial, const QString& segments);
  /** Ask for the three files, then fit. */
  void fitInteractively();
  void setFrame(int frame);
  int currentFrame() const;
  int frameCount() const;

  QTableWidget* segmentTable() const { return this->Table; }
  MocapChart* residualChart() const { return this->Chart; }
  /** The Motion capture dock this dock follows (after a fit), or nullptr. */
  MocapPanel* timeline() const;
  /** The fitted pose of segment s in frame f: R row-major, p, rms, valid (false if none). */
  bool pose(int segment, int frame, double R[9], double p[3], double& rms) const;
  vtkActor* axesActor() const { return this->Actor; }
  vtkPxSegmentAxesSource* axesSource() const { return this->Axes; }

private:
  void showFrame();
  void followTimeline(const QString& dynamicTrial);

  struct Result;
  MainWindow& Window;
  std::unique_ptr<Result> Fitted;
  QLabel* Status = nullptr;
  QSpinBox* Frame = nullptr;
  QTableWidget* Table = nullptr;
  MocapChart* Chart = nullptr;
  QPointer<MocapPanel> Timeline;
  QMetaObject::Connection TimelineConnection;
  vtkNew<vtkPxSegmentAxesSource> Axes;
  vtkNew<vtkActor> Actor;
  /** The view's renderer; it may go before this panel when the window closes. */
  vtkWeakPointer<vtkRenderer> Renderer;
};
} // namespace gui
} // namespace parallax

#endif
