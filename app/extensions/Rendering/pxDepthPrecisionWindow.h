// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxDepthPrecisionWindow_h
#define pxDepthPrecisionWindow_h

#include <QDialog>
#include <QImage>
#include <QWidget>

#include <vtkSmartPointer.h>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class vtkRenderWindow;

namespace parallax
{
namespace gui
{
/**
 * The analytic depth resolution dz(z) = z^2 (f - n) / (f n 2^b) (lecture II.7) as a log-log
 * chart over the distance from the near to the far plane, with the measured z-fighting
 * threshold as a point at the experiment's distance.
 */
class DepthResolutionChart : public QWidget
{
  Q_OBJECT
public:
  explicit DepthResolutionChart(QWidget* parent = nullptr);
  /** format: "16", "24", "32" or "32f". measured <= 0: no point. */
  void setCurve(const QString& format, double nearZ, double farZ, double distance, double measured);
  QSize sizeHint() const override { return { 420, 300 }; }
  /** The curve's samples (distance, dz), for tests. */
  const std::vector<std::pair<double, double>>& samples() const { return this->Samples; }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  QString Format = "24";
  double Near = 0.1, Far = 100.0, Distance = 2.0, Measured = 0.0;
  std::vector<std::pair<double, double>> Samples;
};

/**
 * View > Depth precision: the z-fighting demo. Two tilted squares (front red, back blue) a
 * chosen separation apart are rendered into an own framebuffer with a 16, 24 or 32-bit fixed
 * or 32-bit float depth buffer and the user's near and far planes (set after every VTK reset,
 * so they really are used); where the buffer cannot separate them the blue square fights
 * through. Next to it the analytic resolution against distance, and "Measure" bisects the
 * threshold in the same framebuffer.
 */
class DepthPrecisionWindow : public QDialog
{
  Q_OBJECT
public:
  explicit DepthPrecisionWindow(QWidget* parent = nullptr);
  ~DepthPrecisionWindow() override;

  QComboBox* formatCombo() const { return this->Format; }
  QDoubleSpinBox* nearBox() const { return this->Near; }
  QDoubleSpinBox* farBox() const { return this->Far; }
  QDoubleSpinBox* distanceBox() const { return this->Distance; }
  QDoubleSpinBox* separationBox() const { return this->Separation; }
  DepthResolutionChart* chart() const { return this->Chart; }
  /** The last rendered squares and the share of their pixels where the back one shows. */
  const QImage& image() const { return this->Image; }
  double backFraction() const { return this->Back; }
  double measuredThreshold() const { return this->Threshold; }
  double analyticResolution() const;

  /** Render the squares at the current separation. */
  void renderSquares();
  /** Bisect the fighting threshold (a few seconds with llvmpipe). */
  void measure();

private:
  void updateChart();

  QComboBox* Format = nullptr;
  QDoubleSpinBox* Near = nullptr;
  QDoubleSpinBox* Far = nullptr;
  QDoubleSpinBox* Distance = nullptr;
  QDoubleSpinBox* Separation = nullptr;
  QPushButton* MeasureButton = nullptr;
  QLabel* Picture = nullptr;
  QLabel* Result = nullptr;
  DepthResolutionChart* Chart = nullptr;
  vtkSmartPointer<vtkRenderWindow> Window;
  QImage Image;
  double Back = 0.0;
  double Threshold = 0.0;
};
} // namespace gui
} // namespace parallax

#endif
