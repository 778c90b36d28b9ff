// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMocapChart_h
#define pxMocapChart_h

#include <QColor>
#include <QString>
#include <QWidget>

#include <vector>

namespace parallax
{
namespace gui
{
/**
 * A line chart of time series (QPainter): axes with ticks and numbers, one polyline per series
 * (broken at NaN samples, which are gaps, not zeros), a legend and a vertical cursor at the
 * current time. Used for marker coordinates, residuals and analog channels of the Motion
 * capture dock and for the segment residuals of the Segments dock.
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
  /** The plotted ranges: x0, x1, y0, y1 (after the last addSeries). */
  void ranges(double& x0, double& x1, double& y0, double& y1) const;

  QSize minimumSizeHint() const override { return { 240, 120 }; }
  QSize sizeHint() const override { return { 480, 180 }; }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  void updateRanges();

  QString Title;
  QString ValueLabel;
  std::vector<Series> Data;
  double Cursor;
  double X0 = 0.0, X1 = 1.0, Y0 = 0.0, Y1 = 1.0;
};
} // namespace gui
} // namespace parallax

#endif
