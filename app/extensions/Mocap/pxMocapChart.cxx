// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMocapChart.h"

#include <QFontMetrics>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax
{
namespace gui
{
namespace
{
/** Tick spacing 1, 2 or 5 x 10^k giving about `count` ticks over span. */
double tickStep(double span, int count)
{
  if (!(span > 0.0))
  {
    return 1.0;
  }
  const double raw = span / std::max(1, count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double unit = raw / magnitude;
  return magnitude * (unit < 1.5 ? 1.0 : (unit < 3.5 ? 2.0 : (unit < 7.5 ? 5.0 : 10.0)));
}
} // namespace

MocapChart::MocapChart(QWidget* parent)
  : QWidget(parent)
  , Cursor(std::numeric_limits<double>::quiet_NaN())
{
  this->setAttribute(Qt::WA_OpaquePaintEvent);
  this->setMinimumHeight(110);
}

void MocapChart::setTitle(const QString& title)
{
  this->Title = title;
  this->update();
}

void MocapChart::setValueLabel(const QString& label)
{
  this->ValueLabel = label;
  this->update();
}

void MocapChart::clear()
{
  this->Data.clear();
  this->updateRanges();
  this->update();
}

void MocapChart::addSeries(Series series)
{
  this->Data.push_back(std::move(series));
  this->updateRanges();
  this->update();
}

void MocapChart::setCursorTime(double t)
{
  this->Cursor = t;
  this->update();
}

double MocapChart::valueAtCursor(int i) const
{
  if (i < 0 || i >= this->seriesCount() || !std::isfinite(this->Cursor))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const Series& s = this->Data[static_cast<std::size_t>(i)];
  if (s.X.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // X is increasing: the nearest sample by binary search.
  const auto it = std::lower_bound(s.X.begin(), s.X.end(), this->Cursor);
  std::size_t k = static_cast<std::size_t>(it - s.X.begin());
  if (k == s.X.size() || (k > 0 && this->Cursor - s.X[k - 1] < s.X[k] - this->Cursor))
  {
    k = k == 0 ? 0 : k - 1;
  }
  return s.Y[k];
}

void MocapChart::ranges(double& x0, double& x1, double& y0, double& y1) const
{
  x0 = this->X0;
  x1 = this->X1;
  y0 = this->Y0;
  y1 = this->Y1;
}

void MocapChart::dataRanges(double& x0, double& x1, double& y0, double& y1) const
{
  x0 = this->DX0;
  x1 = this->DX1;
  y0 = this->DY0;
  y1 = this->DY1;
}

void MocapChart::zoom(double factor, double centre, bool yAxis)
{
  if (!(factor > 0.0) || !std::isfinite(factor) || !std::isfinite(centre))
  {
    return;
  }
  double& a = yAxis ? this->Y0 : this->X0;
  double& b = yAxis ? this->Y1 : this->X1;
  const double span = (b - a) / factor;
  // Not below a millionth of the data's span (nor of 1e-9): numbers stay readable.
  const double full = yAxis ? this->DY1 - this->DY0 : this->DX1 - this->DX0;
  if (span < std::max(1e-9, 1e-6 * full))
  {
    return;
  }
  const double t = (centre - a) / (b - a);
  a = centre - t * span;
  b = a + span;
  this->Zoomed = true;
  this->update();
}

void MocapChart::pan(double dx, double dy)
{
  if (!std::isfinite(dx) || !std::isfinite(dy))
  {
    return;
  }
  this->X0 += dx;
  this->X1 += dx;
  this->Y0 += dy;
  this->Y1 += dy;
  this->Zoomed = true;
  this->update();
}

void MocapChart::resetView()
{
  this->X0 = this->DX0;
  this->X1 = this->DX1;
  this->Y0 = this->DY0;
  this->Y1 = this->DY1;
  this->Zoomed = false;
  this->update();
}

QRectF MocapChart::plotArea() const
{
  const QFontMetrics metrics(this->font());
  const int line = metrics.height();
  const double left = metrics.horizontalAdvance(QStringLiteral("-00000.0")) + line + 6.0;
  return QRectF(left,
    line + 6.0,
    std::max(10.0, this->width() - left - 10.0),
    std::max(10.0, this->height() - 3.0 * line - 12.0));
}

void MocapChart::wheelEvent(QWheelEvent* event)
{
  const QRectF plot = this->plotArea();
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0)
  {
    event->ignore();
    return;
  }
  const QPointF at = event->position();
  const double factor = std::pow(1.25, steps);
  if (event->modifiers() & Qt::ControlModifier)
  {
    this->zoom(
      factor, this->Y1 - (at.y() - plot.top()) / plot.height() * (this->Y1 - this->Y0), true);
  }
  else
  {
    this->zoom(factor, this->X0 + (at.x() - plot.left()) / plot.width() * (this->X1 - this->X0));
  }
  event->accept();
}

void MocapChart::mousePressEvent(QMouseEvent* event)
{
  if (event->button() == Qt::LeftButton)
  {
    this->Dragging = true;
    this->DragStart = event->localPos();
    this->setCursor(Qt::ClosedHandCursor);
    event->accept();
    return;
  }
  QWidget::mousePressEvent(event);
}

void MocapChart::mouseMoveEvent(QMouseEvent* event)
{
  if (!this->Dragging)
  {
    QWidget::mouseMoveEvent(event);
    return;
  }
  const QRectF plot = this->plotArea();
  const QPointF d = event->localPos() - this->DragStart;
  this->DragStart = event->localPos();
  // The data follows the mouse: moving right shows earlier times.
  this->pan(
    -d.x() / plot.width() * (this->X1 - this->X0), d.y() / plot.height() * (this->Y1 - this->Y0));
  event->accept();
}

void MocapChart::mouseReleaseEvent(QMouseEvent* event)
{
  if (this->Dragging && event->button() == Qt::LeftButton)
  {
    this->Dragging = false;
    this->unsetCursor();
    event->accept();
    return;
  }
  QWidget::mouseReleaseEvent(event);
}

void MocapChart::mouseDoubleClickEvent(QMouseEvent* event)
{
  this->resetView();
  event->accept();
}

void MocapChart::updateRanges()
{
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : this->Data)
  {
    for (std::size_t k = 0; k < s.X.size() && k < s.Y.size(); ++k)
    {
      x0 = std::min(x0, s.X[k]);
      x1 = std::max(x1, s.X[k]);
      if (std::isfinite(s.Y[k]))
      {
        y0 = std::min(y0, s.Y[k]);
        y1 = std::max(y1, s.Y[k]);
      }
    }
  }
  if (!(x1 >= x0))
  {
    x0 = 0.0;
    x1 = 1.0;
  }
  if (!(y1 >= y0))
  {
    y0 = 0.0;
    y1 = 1.0;
  }
  if (x1 - x0 <= 0.0)
  {
    x1 = x0 + 1.0;
  }
  if (y1 - y0 <= 1e-12 * std::max(1.0, std::abs(y0)))
  {
    const double pad = std::max(1.0, std::abs(y0) * 0.05);
    y0 -= pad;
    y1 += pad;
  }
  else
  {
    const double pad = 0.05 * (y1 - y0);
    y0 -= pad;
    y1 += pad;
  }
  this->DX0 = x0;
  this->DX1 = x1;
  this->DY0 = y0;
  this->DY1 = y1;
  if (!this->Zoomed)
  {
    this->X0 = x0;
    this->X1 = x1;
    this->Y0 = y0;
    this->Y1 = y1;
  }
}

void MocapChart::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  painter.fillRect(this->rect(), this->palette().base());
  painter.setRenderHint(QPainter::Antialiasing, true);
  const QFontMetrics metrics(this->font());
  const int line = metrics.height();
  const QRectF plot = this->plotArea();
  const QColor text = this->palette().text().color();
  painter.setPen(text);
  painter.drawText(QRectF(0, 2, this->width(), line), Qt::AlignHCenter, this->Title);

  auto px = [&](double x)
  { return plot.left() + (x - this->X0) / (this->X1 - this->X0) * plot.width(); };
  auto py = [&](double y)
  { return plot.bottom() - (y - this->Y0) / (this->Y1 - this->Y0) * plot.height(); };

  // Grid, ticks and numbers.
  QColor grid = text;
  grid.setAlpha(40);
  const double xs = tickStep(this->X1 - this->X0, 6);
  for (double x = std::ceil(this->X0 / xs) * xs; x <= this->X1 + 1e-9 * xs; x += xs)
  {
    painter.setPen(grid);
    painter.drawLine(QPointF(px(x), plot.top()), QPointF(px(x), plot.bottom()));
    painter.setPen(text);
    painter.drawText(QRectF(px(x) - 40, plot.bottom() + 2, 80, line),
      Qt::AlignHCenter,
      QString::number(x, 'g', 6));
  }
  const double ys = tickStep(this->Y1 - this->Y0, 4);
  for (double y = std::ceil(this->Y0 / ys) * ys; y <= this->Y1 + 1e-9 * ys; y += ys)
  {
    painter.setPen(grid);
    painter.drawLine(QPointF(plot.left(), py(y)), QPointF(plot.right(), py(y)));
    painter.setPen(text);
    painter.drawText(QRectF(0, py(y) - line / 2.0, plot.left() - 4, line),
      Qt::AlignRight | Qt::AlignVCenter,
      QString::number(std::abs(y) < 1e-12 * ys ? 0.0 : y, 'g', 5));
  }
  painter.drawRect(plot);
  painter.drawText(QRectF(plot.left(), plot.bottom() + line + 2, plot.width(), line),
    Qt::AlignHCenter,
    tr("time (s)"));
  painter.save();
  painter.translate(2, plot.center().y());
  painter.rotate(-90);
  painter.drawText(
    QRectF(-plot.height() / 2, 0, plot.height(), line), Qt::AlignHCenter, this->ValueLabel);
  painter.restore();

  // Series, broken at NaN.
  painter.setClipRect(plot.adjusted(-1, -1, 1, 1));
  for (const Series& s : this->Data)
  {
    QPainterPath path;
    bool open = false;
    const std::size_t n = std::min(s.X.size(), s.Y.size());
    // The visible samples (X increases) and one beyond each side; long series: at most about
    // two samples per pixel column.
    const auto first = static_cast<std::size_t>(
      std::lower_bound(s.X.begin(), s.X.begin() + static_cast<std::ptrdiff_t>(n), this->X0) -
      s.X.begin());
    const auto last = static_cast<std::size_t>(
      std::upper_bound(s.X.begin(), s.X.begin() + static_cast<std::ptrdiff_t>(n), this->X1) -
      s.X.begin());
    const std::size_t begin = first > 0 ? first - 1 : 0;
    const std::size_t end = std::min(n, last + 1);
    const std::size_t stride = std::max<std::size_t>(
      1, (end - begin) / static_cast<std::size_t>(std::max(1, 2 * static_cast<int>(plot.width()))));
    for (std::size_t k = begin; k < end; k += stride)
    {
      if (!std::isfinite(s.Y[k]))
      {
        open = false;
        continue;
      }
      const QPointF p(px(s.X[k]), py(s.Y[k]));
      if (open)
      {
        path.lineTo(p);
      }
      else
      {
        path.moveTo(p);
        path.lineTo(p + QPointF(0.01, 0.0)); // single samples stay visible
        open = true;
      }
    }
    painter.setPen(QPen(s.Color, 1.5));
    painter.drawPath(path);
  }
  if (std::isfinite(this->Cursor) && this->Cursor >= this->X0 && this->Cursor <= this->X1)
  {
    painter.setPen(QPen(QColor(220, 40, 40), 1.5));
    painter.drawLine(
      QPointF(px(this->Cursor), plot.top()), QPointF(px(this->Cursor), plot.bottom()));
  }
  painter.setClipping(false);

  // Legend with the values at the cursor.
  double x = plot.left() + 6;
  for (int i = 0; i < this->seriesCount(); ++i)
  {
    const Series& s = this->Data[static_cast<std::size_t>(i)];
    const double v = this->valueAtCursor(i);
    const QString label =
      std::isfinite(v) ? QStringLiteral("%1 = %2").arg(s.Name).arg(v, 0, 'g', 6) : s.Name;
    painter.setPen(QPen(s.Color, 3));
    painter.drawLine(
      QPointF(x, plot.top() + line / 2.0 + 2), QPointF(x + 14, plot.top() + line / 2.0 + 2));
    painter.setPen(text);
    painter.drawText(QPointF(x + 18, plot.top() + line), label);
    x += 30 + metrics.horizontalAdvance(label);
  }
}
} // namespace gui
} // namespace parallax
