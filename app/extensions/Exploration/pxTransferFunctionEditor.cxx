// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTransferFunctionEditor.h"

#include <QColorDialog>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
constexpr double PickRadius = 6.0;

template<typename Points>
void sortByValue(Points& points)
{
  std::stable_sort(
    points.begin(), points.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
}
} // namespace

TransferFunctionEditor::TransferFunctionEditor(QWidget* parent)
  : QWidget(parent)
{
  this->setObjectName("transferFunctionEditor");
  this->setMinimumHeight(120);
  this->setMouseTracking(false);
  this->Function.Name = "custom";
  this->Function.Colors = { { 0, 0, 0, 0 }, { 1, 1, 1, 1 } };
  this->Function.Opacities = { { 0, 0 }, { 1, 1 } };
}

void TransferFunctionEditor::setFunction(const TransferFunctionPreset& function,
  const std::array<double, 2>& range,
  const std::vector<long long>& histogram)
{
  this->Function = function.absolute(range);
  this->Range = range[1] > range[0] ? range : std::array<double, 2>{ range[0], range[0] + 1.0 };
  this->Histogram = histogram;
  this->update();
}

QRectF TransferFunctionEditor::plotArea() const
{
  return QRectF(8, 6, std::max(10, this->width() - 16), std::max(10, this->height() - 34));
}

QRectF TransferFunctionEditor::stripArea() const
{
  const QRectF plot = this->plotArea();
  return QRectF(plot.left(), plot.bottom() + 6, plot.width(), 16);
}

double TransferFunctionEditor::valueAt(double x) const
{
  const QRectF plot = this->plotArea();
  const double t = std::clamp((x - plot.left()) / plot.width(), 0.0, 1.0);
  return this->Range[0] + t * (this->Range[1] - this->Range[0]);
}

double TransferFunctionEditor::xOf(double value) const
{
  const QRectF plot = this->plotArea();
  return plot.left() + (value - this->Range[0]) / (this->Range[1] - this->Range[0]) * plot.width();
}

std::array<double, 3> TransferFunctionEditor::colorAt(double value) const
{
  const auto& c = this->Function.Colors;
  if (c.empty())
  {
    return { 0, 0, 0 };
  }
  if (value <= c.front()[0])
  {
    return { c.front()[1], c.front()[2], c.front()[3] };
  }
  for (std::size_t i = 1; i < c.size(); ++i)
  {
    if (value <= c[i][0])
    {
      const double span = c[i][0] - c[i - 1][0];
      const double t = span > 0 ? (value - c[i - 1][0]) / span : 1.0;
      return { c[i - 1][1] + t * (c[i][1] - c[i - 1][1]),
        c[i - 1][2] + t * (c[i][2] - c[i - 1][2]),
        c[i - 1][3] + t * (c[i][3] - c[i - 1][3]) };
    }
  }
  return { c.back()[1], c.back()[2], c.back()[3] };
}

void TransferFunctionEditor::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF plot = this->plotArea();
  p.fillRect(plot, QColor(30, 32, 36));
  // The histogram, log counts, in grey.
  long long top = 0;
  for (long long n : this->Histogram)
  {
    top = std::max(top, n);
  }
  if (top > 0)
  {
    const double w = plot.width() / static_cast<double>(this->Histogram.size());
    for (std::size_t i = 0; i < this->Histogram.size(); ++i)
    {
      const double h = std::log1p(static_cast<double>(this->Histogram[i])) /
                       std::log1p(static_cast<double>(top)) * plot.height();
      p.fillRect(QRectF(plot.left() + i * w, plot.bottom() - h, w, h), QColor(90, 94, 102));
    }
  }
  // The opacity polyline and its points, each filled with the colour at its value.
  QPainterPath path;
  const auto& o = this->Function.Opacities;
  for (std::size_t i = 0; i < o.size(); ++i)
  {
    const QPointF q(this->xOf(o[i][0]), plot.bottom() - o[i][1] * plot.height());
    if (i == 0)
    {
      path.moveTo(q);
    }
    else
    {
      path.lineTo(q);
    }
  }
  p.setPen(QPen(QColor(240, 240, 240), 1.5));
  p.drawPath(path);
  for (const auto& point : o)
  {
    const auto c = this->colorAt(point[0]);
    p.setBrush(QColor::fromRgbF(c[0], c[1], c[2]));
    p.drawEllipse(QPointF(this->xOf(point[0]), plot.bottom() - point[1] * plot.height()), 4, 4);
  }
  // The colour strip and its points.
  const QRectF strip = this->stripArea();
  for (int x = 0; x < static_cast<int>(strip.width()); ++x)
  {
    const auto c = this->colorAt(this->valueAt(strip.left() + x));
    p.fillRect(QRectF(strip.left() + x, strip.top(), 1.0, strip.height()),
      QColor::fromRgbF(c[0], c[1], c[2]));
  }
  p.setPen(QPen(Qt::white, 1));
  for (const auto& c : this->Function.Colors)
  {
    const double x = this->xOf(c[0]);
    p.setBrush(QColor::fromRgbF(c[1], c[2], c[3]));
    p.drawRect(QRectF(x - 3, strip.top() - 2, 6, strip.height() + 4));
  }
}

int TransferFunctionEditor::opacityPointNear(const QPointF& q) const
{
  const QRectF plot = this->plotArea();
  const auto& o = this->Function.Opacities;
  for (std::size_t i = 0; i < o.size(); ++i)
  {
    const QPointF at(this->xOf(o[i][0]), plot.bottom() - o[i][1] * plot.height());
    if (std::hypot(at.x() - q.x(), at.y() - q.y()) <= PickRadius)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int TransferFunctionEditor::colorPointNear(const QPointF& q) const
{
  const QRectF strip = this->stripArea();
  if (q.y() < strip.top() - 4 || q.y() > strip.bottom() + 4)
  {
    return -1;
  }
  const auto& c = this->Function.Colors;
  for (std::size_t i = 0; i < c.size(); ++i)
  {
    if (std::abs(this->xOf(c[i][0]) - q.x()) <= PickRadius)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void TransferFunctionEditor::changed(bool dragging)
{
  this->update();
  if (this->onChanged)
  {
    this->onChanged(dragging);
  }
}

void TransferFunctionEditor::addOpacityPoint(double value, double opacity)
{
  this->Function.Opacities.push_back({ value, std::clamp(opacity, 0.0, 1.0) });
  sortByValue(this->Function.Opacities);
  this->changed(false);
}

void TransferFunctionEditor::moveOpacityPoint(int index, double value, double opacity)
{
  auto& o = this->Function.Opacities;
  if (index < 0 || index >= static_cast<int>(o.size()))
  {
    return;
  }
  // Keep the order: a point moves between its neighbours.
  const double lo = index > 0 ? o[index - 1][0] : this->Range[0];
  const double hi = index + 1 < static_cast<int>(o.size()) ? o[index + 1][0] : this->Range[1];
  o[index] = { std::clamp(value, std::min(lo, hi), std::max(lo, hi)),
    std::clamp(opacity, 0.0, 1.0) };
  this->changed(this->DragOpacity >= 0);
}

void TransferFunctionEditor::removeOpacityPoint(int index)
{
  auto& o = this->Function.Opacities;
  if (o.size() > 1 && index >= 0 && index < static_cast<int>(o.size()))
  {
    o.erase(o.begin() + index);
    this->changed(false);
  }
}

void TransferFunctionEditor::addColorPoint(double value, double r, double g, double b)
{
  this->Function.Colors.push_back(
    { value, std::clamp(r, 0.0, 1.0), std::clamp(g, 0.0, 1.0), std::clamp(b, 0.0, 1.0) });
  sortByValue(this->Function.Colors);
  this->changed(false);
}

void TransferFunctionEditor::removeColorPoint(int index)
{
  auto& c = this->Function.Colors;
  if (c.size() > 1 && index >= 0 && index < static_cast<int>(c.size()))
  {
    c.erase(c.begin() + index);
    this->changed(false);
  }
}

void TransferFunctionEditor::setColorPoint(int index, double r, double g, double b)
{
  auto& c = this->Function.Colors;
  if (index >= 0 && index < static_cast<int>(c.size()))
  {
    c[index] = {
      c[index][0], std::clamp(r, 0.0, 1.0), std::clamp(g, 0.0, 1.0), std::clamp(b, 0.0, 1.0)
    };
    this->changed(false);
  }
}

void TransferFunctionEditor::mouseDoubleClickEvent(QMouseEvent* event)
{
  const int index = this->colorPointNear(event->pos());
  if (index < 0 || event->button() != Qt::LeftButton)
  {
    return;
  }
  const auto& c = this->Function.Colors[index];
  const QColor chosen = QColorDialog::getColor(
    QColor::fromRgbF(c[1], c[2], c[3]), this, QObject::tr("Colour at %1").arg(c[0]));
  if (chosen.isValid())
  {
    this->setColorPoint(index, chosen.redF(), chosen.greenF(), chosen.blueF());
  }
}

void TransferFunctionEditor::mousePressEvent(QMouseEvent* event)
{
  const QPointF q = event->pos();
  const int opacity = this->opacityPointNear(q);
  const int colour = opacity < 0 ? this->colorPointNear(q) : -1;
  if (event->button() == Qt::RightButton)
  {
    if (opacity >= 0)
    {
      this->removeOpacityPoint(opacity);
    }
    else if (colour >= 0)
    {
      this->removeColorPoint(colour);
    }
    return;
  }
  if (event->button() != Qt::LeftButton)
  {
    return;
  }
  if (opacity >= 0)
  {
    this->DragOpacity = opacity;
    return;
  }
  if (colour >= 0)
  {
    this->DragColor = colour;
    return;
  }
  const double value = this->valueAt(q.x());
  if (this->stripArea().adjusted(0, -4, 0, 4).contains(q))
  {
    const auto c = this->colorAt(value);
    this->addColorPoint(value, c[0], c[1], c[2]);
    return;
  }
  const QRectF plot = this->plotArea();
  if (plot.contains(q))
  {
    this->addOpacityPoint(value, (plot.bottom() - q.y()) / plot.height());
    this->DragOpacity = this->opacityPointNear(q);
  }
}

void TransferFunctionEditor::mouseMoveEvent(QMouseEvent* event)
{
  const QPointF q = event->pos();
  if (this->DragOpacity >= 0)
  {
    const QRectF plot = this->plotArea();
    this->moveOpacityPoint(
      this->DragOpacity, this->valueAt(q.x()), (plot.bottom() - q.y()) / plot.height());
  }
  else if (this->DragColor >= 0)
  {
    auto& c = this->Function.Colors;
    const int i = this->DragColor;
    const double lo = i > 0 ? c[i - 1][0] : this->Range[0];
    const double hi = i + 1 < static_cast<int>(c.size()) ? c[i + 1][0] : this->Range[1];
    c[i][0] = std::clamp(this->valueAt(q.x()), std::min(lo, hi), std::max(lo, hi));
    this->changed(true);
  }
}

void TransferFunctionEditor::mouseReleaseEvent(QMouseEvent*)
{
  const bool dragged = this->DragOpacity >= 0 || this->DragColor >= 0;
  this->DragOpacity = -1;
  this->DragColor = -1;
  if (dragged)
  {
    this->changed(false);
  }
}
} // namespace gui
} // namespace parallax
