// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTransferFunctionEditor_h
#define pxTransferFunctionEditor_h

#include "pxVolumePresets.h"

#include <QWidget>

#include <functional>
#include <vector>

namespace parallax
{
namespace gui
{
/**
 * A colour-map and opacity editor for volume rendering, painted over the data's histogram
 * (log counts): the opacity points are a polyline over the value range, the colour points a
 * strip below it. Mouse: drag a point to move it (its value between its neighbours'), click
 * on an empty spot to add one (in the strip: a colour point with the colour there), double-click
 * a colour point to choose its colour, right-click a point to remove it (at least one of each
 * stays). Every change calls onChanged (with dragging true while the mouse is held, then once with
 * false on release).
 */
class TransferFunctionEditor : public QWidget
{
public:
  explicit TransferFunctionEditor(QWidget* parent = nullptr);

  /** The function (absolute values) and the data's range and histogram to draw it over. */
  void setFunction(const TransferFunctionPreset& function,
    const std::array<double, 2>& range,
    const std::vector<long long>& histogram);
  const TransferFunctionPreset& function() const { return this->Function; }

  /** Edits without the mouse (and for tests); each calls onChanged(false). */
  void addOpacityPoint(double value, double opacity);
  void moveOpacityPoint(int index, double value, double opacity);
  void removeOpacityPoint(int index);
  void addColorPoint(double value, double r, double g, double b);
  void removeColorPoint(int index);
  /** The colour of colour point index (a double click on it asks with QColorDialog). */
  void setColorPoint(int index, double r, double g, double b);

  std::function<void(bool dragging)> onChanged;

  QSize sizeHint() const override { return { 320, 150 }; }

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
  QRectF plotArea() const;
  QRectF stripArea() const;
  double valueAt(double x) const;
  double xOf(double value) const;
  /** The colour of the function at value (linear between colour points). */
  std::array<double, 3> colorAt(double value) const;
  int opacityPointNear(const QPointF& p) const;
  int colorPointNear(const QPointF& p) const;
  void changed(bool dragging);

  TransferFunctionPreset Function;
  std::array<double, 2> Range{ 0.0, 1.0 };
  std::vector<long long> Histogram;
  int DragOpacity = -1;
  int DragColor = -1;
};
} // namespace gui
} // namespace parallax

#endif
