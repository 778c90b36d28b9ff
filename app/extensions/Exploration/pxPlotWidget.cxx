// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPlotWidget.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace gui
{
PlotWidget::PlotWidget(QWidget* parent)
  : QWidget(parent)
{
  this->setMinimumHeight(120);
}

void PlotWidget::setLine(const std::vector<double>& x,
  const std::vector<double>& y,
  const std::vector<bool>& valid,
  const QString& xLabel,
  const QString& yLabel)
{
  this->X = x;
  this->Y = y;
  this->Valid = valid;
  this->Valid.resize(this->Y.size(), true);
  this->Bars = false;
  this->XLabel = xLabel;
  this->YLabel = yLabel;
  this->update();
}

void PlotWidget::setBars(const std::vector<long long>& counts,
  double lo,
  double hi,
  const QString& label)
{
  this->X.clear();
  this->Y.clear();
  const std::size_t n = counts.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    this->X.push_back(lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n));
    this->Y.push_back(static_cast<double>(counts[i]));
  }
  this->X.push_back(hi);
  this->Valid.assign(n, true);
  this->Bars = true;
  this->XLabel = label;
  this->YLabel = QObject::tr("count");
  this->update();
}

void PlotWidget::clear()
{
  this->X.clear();
  this->Y.clear();
  this->Valid.clear();
  this->update();
}

void PlotWidget::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF area(48, 8, std::max(10, this->width() - 58), std::max(10, this->height() - 36));
  p.fillRect(this->rect(), this->palette().base());
  p.setPen(this->palette().text().color());
  p.drawRect(area);
  if (this->Y.empty() || this->X.size() < 2)
  {
    p.drawText(area, Qt::AlignCenter, QObject::tr("no data"));
    return;
  }
  double xlo = this->X.front(), xhi = this->X.back();
  double ylo = this->Bars ? 0.0 : HUGE_VAL, yhi = -HUGE_VAL;
  for (std::size_t i = 0; i < this->Y.size(); ++i)
  {
    if (this->Valid[i] && std::isfinite(this->Y[i]))
    {
      ylo = std::min(ylo, this->Y[i]);
      yhi = std::max(yhi, this->Y[i]);
    }
  }
  if (!(ylo <= yhi))
  {
    p.drawText(area, Qt::AlignCenter, QObject::tr("no valid sample"));
    return;
  }
  if (yhi == ylo)
  {
    yhi = ylo + 1.0;
  }
  if (xhi == xlo)
  {
    xhi = xlo + 1.0;
  }
  auto px = [&](double x) { return area.left() + (x - xlo) / (xhi - xlo) * area.width(); };
  auto py = [&](double y) { return area.bottom() - (y - ylo) / (yhi - ylo) * area.height(); };
  if (this->Bars)
  {
    for (std::size_t i = 0; i < this->Y.size(); ++i)
    {
      const QRectF bar(QPointF(px(this->X[i]), py(this->Y[i])), QPointF(px(this->X[i + 1]), py(0)));
      p.fillRect(bar.normalized(), QColor(70, 130, 200));
    }
  }
  else
  {
    QPainterPath path;
    bool open = false;
    for (std::size_t i = 0; i < this->Y.size(); ++i)
    {
      if (!this->Valid[i] || !std::isfinite(this->Y[i]))
      {
        open = false;
        continue;
      }
      const QPointF q(px(this->X[i]), py(this->Y[i]));
      if (open)
      {
        path.lineTo(q);
      }
      else
      {
        path.moveTo(q);
        open = true;
      }
    }
    p.setPen(QPen(QColor(220, 90, 40), 1.5));
    p.drawPath(path);
    p.setPen(this->palette().text().color());
  }
  const QFontMetrics fm(p.font());
  p.drawText(QPointF(2, area.top() + fm.ascent()), QString::number(yhi, 'g', 4));
  p.drawText(QPointF(2, area.bottom()), QString::number(ylo, 'g', 4));
  p.drawText(QPointF(area.left(), area.bottom() + fm.height()), QString::number(xlo, 'g', 4));
  const QString right = QString::number(xhi, 'g', 4);
  p.drawText(
    QPointF(area.right() - fm.horizontalAdvance(right), area.bottom() + fm.height()), right);
  p.drawText(QRectF(area.left(), area.bottom() + 2, area.width(), fm.height() + 4),
    Qt::AlignHCenter | Qt::AlignBottom,
    this->XLabel + " / " + this->YLabel);
}
} // namespace gui
} // namespace parallax
