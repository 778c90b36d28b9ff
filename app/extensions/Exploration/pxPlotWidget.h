// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPlotWidget_h
#define pxPlotWidget_h

#include <QString>
#include <QWidget>

#include <vector>

namespace parallax
{
namespace gui
{
/**
 * A small chart painted with QPainter: a line (the values along a line probe over the
 * distance) or bars (a histogram), with the axes' ranges written at their ends. Invalid
 * samples (outside the data) are gaps in the line.
 */
class PlotWidget : public QWidget
{
public:
  explicit PlotWidget(QWidget* parent = nullptr);

  void setLine(const std::vector<double>& x,
    const std::vector<double>& y,
    const std::vector<bool>& valid,
    const QString& xLabel,
    const QString& yLabel);
  void setBars(const std::vector<long long>& counts, double lo, double hi, const QString& label);
  void clear();

  const std::vector<double>& xValues() const { return this->X; }
  const std::vector<double>& yValues() const { return this->Y; }
  bool isBars() const { return this->Bars; }

  QSize sizeHint() const override { return { 320, 160 }; }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  std::vector<double> X;
  std::vector<double> Y;
  std::vector<bool> Valid;
  bool Bars = false;
  QString XLabel;
  QString YLabel;
};
} // namespace gui
} // namespace parallax

#endif
