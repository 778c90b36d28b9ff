// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMocapChart_h
#define pxMocapChart_h

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>

#include <vector>

namespace parallax
{
namespace gui
{
/**
 * A line chart of time series (QPainter): axes with ticks and numbers, any number of series
 * (one polyline each, broken at NaN samples, which are gaps, not zeros), a legend with the
 * values at the cursor and a vertical cursor at the current time. Zoom with the mouse wheel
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
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
  void updateRanges();

  QString Title;
  QString ValueLabel;
  std::vector<Series> Data;
  double Cursor;
  double X0 = 0.0, X1 = 1.0, Y0 = 0.0, Y1 = 1.0;     // the view
  double DX0 = 0.0, DX1 = 1.0, DY0 = 0.0, DY1 = 1.0; // all data
  bool Zoomed = false;
  bool Dragging = false;
  QPointF DragStart;
};
} // namespace gui
} // namespace parallax

#endif
