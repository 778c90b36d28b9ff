// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMocapChart_h
#define pxMocapChart_h

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>

#include <vector>

namespace QtCharts
{
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
} // namespace QtCharts

namespace parallax
{
namespace gui
{
/**
 * A line chart of time series on Qt Charts (a QChartView with two QValueAxis): any number of
 * series (one QLineSeries per run of valid samples: NaN samples are gaps, never zeros), a
 * legend with the values at the cursor and a vertical cursor (a two-point series) at the
 * current time. Zoom with the mouse wheel
 * (time axis around the mouse; with Ctrl the value axis), pan by dragging, reset with a
 * double click (or resetView()). Used for marker coordinates, residuals and analog channels of
 * the Motion capture dock and for the segment residuals of the Segments dock.
 */
class MocapChart : public QWidget
{
  Q_OBJECT

public:
  struct Series
  {
    QString Name;
    QColor Color;
    /** Sample times (seconds) and values; NaN values are gaps. */
    std::vector<double> X;
    std::vector<double> Y;
  };

  explicit MocapChart(QWidget* parent = nullptr);

  void setTitle(const QString& title);
  QString title() const { return this->Title; }
  /** The y axis label (quantity and unit). */
  void setValueLabel(const QString& label);
  void clear();
  void addSeries(Series series);
  int seriesCount() const { return static_cast<int>(this->Data.size()); }
  const Series& series(int i) const { return this->Data[static_cast<std::size_t>(i)]; }
  /** The cursor (a vertical line) at time t; NaN hides it. */
  void setCursorTime(double t);
  double cursorTime() const { return this->Cursor; }
  /** The value of series i at the sample nearest the cursor (NaN if none). */
  double valueAtCursor(int i) const;
  /** The plotted (visible) ranges: x0, x1, y0, y1. */
  void ranges(double& x0, double& x1, double& y0, double& y1) const;
  /** The ranges of all data (the view after resetView()). */
  void dataRanges(double& x0, double& x1, double& y0, double& y1) const;
  /**
   * Zoom by factor (> 1: in) around the value x (time axis) or y (value axis, yAxis true);
   * the view keeps its zoom when series change until resetView().
   */
  void zoom(double factor, double centre, bool yAxis = false);
  /** Move the view by dx, dy in data units. */
  void pan(double dx, double dy);
  /** Show all data again. */
  void resetView();
  bool isZoomed() const { return this->Zoomed; }
  /** The plot area in widget pixels (for mouse positions). */
  QRectF plotArea() const;

  QSize minimumSizeHint() const override { return { 240, 120 }; }
  QSize sizeHint() const override { return { 480, 180 }; }

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
  void updateRanges();
  /** A new view: the axes and lines at the next paint (refresh()); the cursor now. */
  void applyView();
  /** If the view changed: the ranges to the axes (ticks at 1, 2, 5 x 10^k), the lines. */
  void refresh();
  /** The series' points in the view (per pixel column at most four for long series). */
  void updateLines();
  /** The cursor line and the legend's values at the cursor. */
  void updateCursor();
  /** Only the first run of every series (not the cursor) in the legend. */
  void updateLegend();

  QString Title;
  QString ValueLabel;
  std::vector<Series> Data;
  double Cursor;
  double X0 = 0.0, X1 = 1.0, Y0 = 0.0, Y1 = 1.0;     // the view
  double DX0 = 0.0, DX1 = 1.0, DY0 = 0.0, DY1 = 1.0; // all data
  bool Zoomed = false;
  bool Dragging = false;
  QPointF DragStart;
  QtCharts::QChart* Chart = nullptr;
  QtCharts::QChartView* View = nullptr;
  QtCharts::QValueAxis* AxisX = nullptr;
  QtCharts::QValueAxis* AxisY = nullptr;
  QtCharts::QLineSeries* CursorLine = nullptr;
  /** Per series: its QLineSeries, one per run of valid samples in the view (reused). */
  std::vector<std::vector<QtCharts::QLineSeries*>> Lines;
  int Columns = 0;
  bool Dirty = true;
  /** Per series: its first run (named, in the legend; empty when the series has none). */
  std::vector<QtCharts::QLineSeries*> LegendSeries;
};
} // namespace gui
} // namespace parallax

#endif
