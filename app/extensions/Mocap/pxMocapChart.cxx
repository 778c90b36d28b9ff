// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMocapChart.h"

#include <QGraphicsLayout>
#include <QMouseEvent>
#include <QPen>
#include <QResizeEvent>
#include <QVector>
#include <QWheelEvent>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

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
  this->setMinimumHeight(110);
  this->Chart = new QtCharts::QChart();
  // A dark palette gets the dark theme (set before any series: a theme recolours them).
  if (this->palette().base().color().lightness() < 128)
  {
    this->Chart->setTheme(QtCharts::QChart::ChartThemeDark);
  }
  this->Chart->setAnimationOptions(QtCharts::QChart::NoAnimation);
  this->Chart->setBackgroundRoundness(0.0);
  this->Chart->setMargins(QMargins(2, 2, 2, 2));
  this->Chart->legend()->setAlignment(Qt::AlignTop);
  this->AxisX = new QtCharts::QValueAxis(this->Chart);
  this->AxisY = new QtCharts::QValueAxis(this->Chart);
  for (QtCharts::QValueAxis* axis : { this->AxisX, this->AxisY })
  {
    axis->setLabelFormat(QStringLiteral("%g"));
    axis->setTickType(QtCharts::QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    axis->setRange(0.0, 1.0);
    axis->setTickInterval(0.2); // not 0: as many labels as doubles
  }
  this->AxisX->setTitleText(tr("time (s)"));
  this->Chart->addAxis(this->AxisX, Qt::AlignBottom);
  this->Chart->addAxis(this->AxisY, Qt::AlignLeft);
  this->CursorLine = new QtCharts::QLineSeries(this->Chart);
  this->CursorLine->setPen(QPen(QColor(220, 40, 40), 1.5));
  this->Chart->addSeries(this->CursorLine);
  this->CursorLine->attachAxis(this->AxisX);
  this->CursorLine->attachAxis(this->AxisY);

  this->View = new QtCharts::QChartView(this->Chart, this);
  this->View->setFrameShape(QFrame::NoFrame);
  this->View->setRenderHint(QPainter::Antialiasing, true);
  this->View->setDragMode(QGraphicsView::NoDrag);
  this->View->setRubberBand(QtCharts::QChartView::NoRubberBand);
  // Mouse and wheel on the view are this widget's (zoom, pan, reset).
  this->View->viewport()->installEventFilter(this);
  this->View->setGeometry(this->rect());
  // A new plot width: new columns for long series.
  QObject::connect(this->Chart,
    &QtCharts::QChart::plotAreaChanged,
    this,
    [this](const QRectF& area)
    {
      if (std::max(100, static_cast<int>(area.width())) != this->Columns)
      {
        this->Dirty = true;
        this->View->viewport()->update();
      }
    });
  this->updateRanges();
  this->applyView();
  this->updateLegend();
}

void MocapChart::setTitle(const QString& title)
{
  this->Title = title;
  this->Chart->setTitle(title);
}

void MocapChart::setValueLabel(const QString& label)
{
  this->ValueLabel = label;
  this->AxisY->setTitleText(label);
}

void MocapChart::clear()
{
  for (const std::vector<QtCharts::QLineSeries*>& lines : this->Lines)
  {
    for (QtCharts::QLineSeries* line : lines)
    {
      this->Chart->removeSeries(line);
      delete line;
    }
  }
  this->Lines.clear();
  this->LegendSeries.clear();
  this->Data.clear();
  this->updateRanges();
  this->applyView();
}

void MocapChart::addSeries(Series series)
{
  this->Data.push_back(std::move(series));
  this->Lines.emplace_back();
  this->LegendSeries.push_back(nullptr);
  this->updateRanges();
  this->applyView();
}

void MocapChart::updateLines()
{
  const QRectF plot = this->plotArea();
  const int columns = std::max(100, static_cast<int>(plot.width()));
  this->Columns = columns;
  bool added = false;
  QVector<QPointF> run;
  for (std::size_t i = 0; i < this->Data.size(); ++i)
  {
    const Series& s = this->Data[i];
    std::vector<QtCharts::QLineSeries*>& lines = this->Lines[i];
    std::size_t used = 0;
    // The next QLineSeries of this series (reused from the last view, or a new one).
    auto line = [&]() -> QtCharts::QLineSeries*
    {
      if (used == lines.size())
      {
        auto* created = new QtCharts::QLineSeries();
        created->setPen(QPen(s.Color, 1.5));
        created->setName(s.Name);
        this->Chart->addSeries(created);
        created->attachAxis(this->AxisX);
        created->attachAxis(this->AxisY);
        lines.push_back(created);
        added = true;
      }
      return lines[used++];
    };
    auto flush = [&]()
    {
      if (!run.isEmpty())
      {
        QtCharts::QLineSeries* l = line();
        l->setPointsVisible(run.size() == 1); // a single sample stays visible
        l->replace(run);
        run.clear();
      }
    };
    const std::size_t n = std::min(s.X.size(), s.Y.size());
    // The visible samples (X increases) and one beyond each side.
    const auto first = static_cast<std::size_t>(
      std::lower_bound(s.X.begin(), s.X.begin() + static_cast<std::ptrdiff_t>(n), this->X0) -
      s.X.begin());
    const auto last = static_cast<std::size_t>(
      std::upper_bound(s.X.begin(), s.X.begin() + static_cast<std::ptrdiff_t>(n), this->X1) -
      s.X.begin());
    const std::size_t begin = first > 0 ? first - 1 : 0;
    const std::size_t end = std::min(n, last + 1);
    // Long views: per pixel column its first, lowest, highest and last valid samples (in
    // time order), so that peaks stay; a gap (NaN) breaks the line wherever it is.
    const bool decimate = end - begin > 4 * static_cast<std::size_t>(columns);
    const double scale = columns / (this->X1 - this->X0);
    long column = std::numeric_limits<long>::min();
    std::size_t c0 = 0, cmin = 0, cmax = 0, c1 = 0;
    bool open = false;
    auto emitColumn = [&]()
    {
      if (!open)
      {
        return;
      }
      std::size_t k[4] = { c0, cmin, cmax, c1 };
      std::sort(k, k + 4);
      for (int j = 0; j < 4; ++j)
      {
        if (j == 0 || k[j] != k[j - 1])
        {
          run.append(QPointF(s.X[k[j]], s.Y[k[j]]));
        }
      }
      open = false;
    };
    for (std::size_t k = begin; k < end; ++k)
    {
      if (!std::isfinite(s.Y[k]) || !std::isfinite(s.X[k]))
      {
        emitColumn();
        flush();
        continue;
      }
      if (!decimate)
      {
        run.append(QPointF(s.X[k], s.Y[k]));
        continue;
      }
      const auto c = static_cast<long>(std::floor((s.X[k] - this->X0) * scale));
      if (!open || c != column)
      {
        emitColumn();
        column = c;
        c0 = cmin = cmax = c1 = k;
        open = true;
        continue;
      }
      c1 = k;
      cmin = s.Y[k] < s.Y[cmin] ? k : cmin;
      cmax = s.Y[k] > s.Y[cmax] ? k : cmax;
    }
    emitColumn();
    flush();
    if (used == 0)
    {
      line(); // the legend's entry of a series without valid samples here
    }
    for (std::size_t k = used; k < lines.size(); ++k)
    {
      lines[k]->clear();
      lines[k]->setPointsVisible(false);
    }
    this->LegendSeries[i] = lines.front();
  }
  if (added)
  {
    this->updateLegend();
  }
}

void MocapChart::setCursorTime(double t)
{
  this->Cursor = t;
  this->updateCursor();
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
  this->applyView();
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
  this->applyView();
}

void MocapChart::resetView()
{
  this->X0 = this->DX0;
  this->X1 = this->DX1;
  this->Y0 = this->DY0;
  this->Y1 = this->DY1;
  this->Zoomed = false;
  this->applyView();
}

QRectF MocapChart::plotArea() const
{
  // The chart's plot area (scene) in this widget's pixels.
  const QRectF scene = this->Chart->plotArea();
  const QRectF view = this->View->mapFromScene(scene).boundingRect();
  const QPoint offset = this->View->viewport()->mapTo(this, QPoint(0, 0));
  QRectF area = view.translated(offset);
  area.setWidth(std::max(10.0, area.width()));
  area.setHeight(std::max(10.0, area.height()));
  return area;
}

bool MocapChart::eventFilter(QObject* watched, QEvent* event)
{
  if (watched != this->View->viewport())
  {
    return QWidget::eventFilter(watched, event);
  }
  const QPointF offset = this->View->viewport()->mapTo(this, QPoint(0, 0));
  switch (event->type())
  {
    case QEvent::Paint:
      this->refresh();
      return false;
    case QEvent::Wheel:
    {
      auto* wheel = static_cast<QWheelEvent*>(event);
      QWheelEvent mapped(wheel->position() + offset,
        wheel->globalPosition(),
        wheel->pixelDelta(),
        wheel->angleDelta(),
        wheel->buttons(),
        wheel->modifiers(),
        wheel->phase(),
        wheel->inverted());
      this->wheelEvent(&mapped);
      return true;
    }
    case QEvent::MouseButtonPress:
    case QEvent::MouseMove:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      QMouseEvent mapped(event->type(),
        mouse->localPos() + offset,
        mouse->windowPos(),
        mouse->screenPos(),
        mouse->button(),
        mouse->buttons(),
        mouse->modifiers());
      switch (event->type())
      {
        case QEvent::MouseButtonPress:
          this->mousePressEvent(&mapped);
          break;
        case QEvent::MouseMove:
          this->mouseMoveEvent(&mapped);
          break;
        case QEvent::MouseButtonRelease:
          this->mouseReleaseEvent(&mapped);
          break;
        default:
          this->mouseDoubleClickEvent(&mapped);
          break;
      }
      return true;
    }
    default:
      return QWidget::eventFilter(watched, event);
  }
}

void MocapChart::resizeEvent(QResizeEvent* event)
{
  QWidget::resizeEvent(event);
  this->View->setGeometry(this->rect());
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

void MocapChart::applyView()
{
  // The axes and lines follow at the next paint: filling or zooming several times costs one
  // update of the chart.
  this->Dirty = true;
  this->View->viewport()->update();
  this->updateCursor();
}

void MocapChart::refresh()
{
  if (!this->Dirty)
  {
    return;
  }
  this->Dirty = false;
  // The larger interval first: never the new range with the old, small interval (tens of
  // thousands of tick items) nor the other way round.
  const auto setAxis = [](QtCharts::QValueAxis* axis, double a, double b, int ticks)
  {
    const double step = tickStep(b - a, ticks);
    axis->setTickInterval(std::max(step, axis->tickInterval()));
    axis->setRange(a, b);
    axis->setTickInterval(step);
  };
  setAxis(this->AxisX, this->X0, this->X1, 6);
  setAxis(this->AxisY, this->Y0, this->Y1, 4);
  this->updateLines();
  this->updateCursor();
  // The layout now (axis label widths, legend entries), not at the next event loop turn: a
  // grab() shows the final chart.
  for (QGraphicsWidget* item : { static_cast<QGraphicsWidget*>(this->Chart->legend()),
         static_cast<QGraphicsWidget*>(this->Chart) })
  {
    if (QGraphicsLayout* layout = item->layout())
    {
      layout->activate();
    }
  }
}

void MocapChart::updateCursor()
{
  if (std::isfinite(this->Cursor) && this->Cursor >= this->X0 && this->Cursor <= this->X1)
  {
    this->CursorLine->replace(
      QVector<QPointF>{ QPointF(this->Cursor, this->Y0), QPointF(this->Cursor, this->Y1) });
  }
  else
  {
    this->CursorLine->clear();
  }
  for (int i = 0; i < this->seriesCount(); ++i)
  {
    QtCharts::QLineSeries* line = this->LegendSeries[static_cast<std::size_t>(i)];
    if (line == nullptr)
    {
      continue; // not drawn yet (refresh() names it)
    }
    const QString& name = this->Data[static_cast<std::size_t>(i)].Name;
    const double v = this->valueAtCursor(i);
    line->setName(std::isfinite(v) ? QStringLiteral("%1 = %2").arg(name).arg(v, 0, 'g', 6) : name);
  }
}

void MocapChart::updateLegend()
{
  for (QtCharts::QLegendMarker* marker : this->Chart->legend()->markers())
  {
    const auto* line = qobject_cast<const QtCharts::QLineSeries*>(marker->series());
    marker->setVisible(
      line != nullptr && std::find(this->LegendSeries.begin(), this->LegendSeries.end(), line) !=
                           this->LegendSeries.end());
  }
}
} // namespace gui
} // namespace parallax
