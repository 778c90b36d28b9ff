// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDepthPrecisionWindow.h"

#include "pxDepthPrecision.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QVBoxLayout>

#include <vtkImageData.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
DepthFormat formatOf(const QString& text)
{
  DepthFormat f = DepthFormat::Fixed24;
  parseDepthFormat(text.toStdString(), f);
  return f;
}

QString sci(double v)
{
  return QString::number(v, 'g', 3);
}
} // namespace

DepthResolutionChart::DepthResolutionChart(QWidget* parent)
  : QWidget(parent)
{
  this->setObjectName("DepthResolutionChart");
  this->setMinimumSize(320, 240);
}

void DepthResolutionChart::setCurve(const QString& format,
  double nearZ,
  double farZ,
  double distance,
  double measured)
{
  this->Format = format;
  this->Near = nearZ;
  this->Far = farZ;
  this->Distance = distance;
  this->Measured = measured;
  this->Samples.clear();
  if (nearZ > 0 && farZ > nearZ)
  {
    const DepthFormat f = formatOf(format);
    const int n = 64;
    for (int i = 0; i <= n; ++i)
    {
      const double z = nearZ * std::pow(farZ / nearZ, double(i) / n);
      this->Samples.emplace_back(z, depthResolution(f, nearZ, farZ, z));
    }
  }
  this->update();
}

void DepthResolutionChart::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(this->rect(), Qt::white);
  if (this->Samples.size() < 2)
  {
    p.drawText(this->rect(), Qt::AlignCenter, tr("near must be > 0 and < far"));
    return;
  }
  const QRectF plot(64, 28, this->width() - 84, this->height() - 72);
  double ylo = HUGE_VAL, yhi = -HUGE_VAL;
  for (const auto& s : this->Samples)
  {
    ylo = std::min(ylo, s.second);
    yhi = std::max(yhi, s.second);
  }
  if (this->Measured > 0)
  {
    ylo = std::min(ylo, this->Measured);
    yhi = std::max(yhi, this->Measured);
  }
  const double lx0 = std::log10(this->Near), lx1 = std::log10(this->Far);
  const double ly0 = std::floor(std::log10(ylo)), ly1 = std::ceil(std::log10(yhi) + 1e-9);
  auto map = [&](double z, double dz)
  {
    const double u = (std::log10(z) - lx0) / (lx1 - lx0);
    const double v = (std::log10(dz) - ly0) / std::max(1e-9, ly1 - ly0);
    return QPointF(plot.left() + u * plot.width(), plot.bottom() - v * plot.height());
  };
  // Axes with decade ticks.
  p.setPen(QPen(Qt::black, 1));
  p.drawRect(plot);
  QFont small = p.font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  p.setFont(small);
  for (int e = static_cast<int>(std::ceil(lx0 - 1e-9)); e <= static_cast<int>(std::floor(lx1)); ++e)
  {
    const QPointF t = map(std::pow(10.0, e), std::pow(10.0, ly0));
    p.setPen(QPen(QColor(220, 220, 220), 1));
    p.drawLine(QPointF(t.x(), plot.top()), QPointF(t.x(), plot.bottom()));
    p.setPen(Qt::black);
    p.drawText(
      QRectF(t.x() - 30, plot.bottom() + 4, 60, 16), Qt::AlignCenter, sci(std::pow(10.0, e)));
  }
  for (int e = static_cast<int>(ly0); e <= static_cast<int>(ly1); ++e)
  {
    const QPointF t = map(this->Near, std::pow(10.0, e));
    p.setPen(QPen(QColor(220, 220, 220), 1));
    p.drawLine(QPointF(plot.left(), t.y()), QPointF(plot.right(), t.y()));
    p.setPen(Qt::black);
    p.drawText(QRectF(2, t.y() - 8, plot.left() - 6, 16),
      Qt::AlignRight | Qt::AlignVCenter,
      sci(std::pow(10.0, e)));
  }
  p.drawText(QRectF(plot.left(), this->height() - 22, plot.width(), 18),
    Qt::AlignCenter,
    tr("distance z (scene units)"));
  p.save();
  p.translate(12, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-80, -8, 160, 16), Qt::AlignCenter, tr("depth resolution dz"));
  p.restore();
  // The curve.
  QPainterPath path;
  path.moveTo(map(this->Samples.front().first, this->Samples.front().second));
  for (const auto& s : this->Samples)
  {
    path.lineTo(map(s.first, s.second));
  }
  p.setPen(QPen(QColor(30, 90, 200), 2));
  p.drawPath(path);
  // The experiment's distance: the analytic value and the measured threshold.
  const DepthFormat f = formatOf(this->Format);
  const double analytic = depthResolution(f, this->Near, this->Far, this->Distance);
  p.setPen(QPen(QColor(30, 90, 200), 1, Qt::DashLine));
  const QPointF a = map(this->Distance, analytic);
  p.drawLine(QPointF(a.x(), plot.top()), QPointF(a.x(), plot.bottom()));
  if (this->Measured > 0)
  {
    p.setPen(QPen(QColor(200, 40, 30), 2));
    p.setBrush(QColor(200, 40, 30));
    p.drawEllipse(map(this->Distance, this->Measured), 4, 4);
  }
  p.setBrush(Qt::NoBrush);
  p.setPen(Qt::black);
  p.drawText(QRectF(plot.left(), 4, plot.width(), 20),
    Qt::AlignLeft | Qt::AlignVCenter,
    tr("%1-bit depth, n = %2, f = %3: blue dz = z^2 (f - n) / (f n 2^b), red: measured")
      .arg(this->Format, sci(this->Near), sci(this->Far)));
}

DepthPrecisionWindow::DepthPrecisionWindow(QWidget* parent)
  : QDialog(parent)
{
  this->setObjectName("DepthPrecisionWindow");
  this->setWindowTitle(tr("Depth precision"));
  auto* layout = new QHBoxLayout(this);
  auto* left = new QVBoxLayout;
  auto* form = new QFormLayout;
  this->Format = new QComboBox(this);
  this->Format->setObjectName("DepthFormatCombo");
  for (const char* f : { "16", "24", "32", "32f" })
  {
    this->Format->addItem(QString(f) + (QString(f) == "32f" ? tr(" (float)") : tr("-bit")), f);
  }
  auto spin = [this](const char* name, double lo, double hi, double value, int decimals)
  {
    auto* box = new QDoubleSpinBox(this);
    box->setObjectName(name);
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setValue(value);
    box->setKeyboardTracking(false);
    return box;
  };
  this->Near = spin("NearBox", 1e-4, 1e3, 0.1, 4);
  this->Far = spin("FarBox", 1e-3, 1e6, 100.0, 2);
  this->Distance = spin("DistanceBox", 1e-3, 1e5, 2.0, 3);
  this->Separation = spin("SeparationBox", 0.0, 1e3, 0.01, 6);
  this->Separation->setSingleStep(0.001);
  form->addRow(tr("Depth buffer"), this->Format);
  form->addRow(tr("Near plane n"), this->Near);
  form->addRow(tr("Far plane f"), this->Far);
  form->addRow(tr("Distance z"), this->Distance);
  form->addRow(tr("Separation"), this->Separation);
  left->addLayout(form);
  this->MeasureButton = new QPushButton(tr("Measure threshold"), this);
  this->MeasureButton->setObjectName("MeasureButton");
  left->addWidget(this->MeasureButton);
  this->Picture = new QLabel(this);
  this->Picture->setObjectName("SquaresPicture");
  this->Picture->setMinimumSize(256, 256);
  left->addWidget(this->Picture);
  this->Result = new QLabel(this);
  this->Result->setObjectName("DepthResult");
  this->Result->setWordWrap(true);
  left->addWidget(this->Result);
  left->addStretch(1);
  layout->addLayout(left);
  this->Chart = new DepthResolutionChart(this);
  layout->addWidget(this->Chart, 1);

  this->Window = vtkSmartPointer<vtkRenderWindow>::New();
  this->Window->SetOffScreenRendering(1);
  this->Window->SetSize(256, 256);

  for (QDoubleSpinBox* box : { this->Near, this->Far, this->Distance, this->Separation })
  {
    connect(box,
      QOverload<double>::of(&QDoubleSpinBox::valueChanged),
      this,
      [this]
      {
        this->Threshold = 0.0;
        this->renderSquares();
      });
  }
  connect(this->Format,
    QOverload<int>::of(&QComboBox::currentIndexChanged),
    this,
    [this]
    {
      this->Threshold = 0.0;
      this->renderSquares();
    });
  connect(this->MeasureButton, &QPushButton::clicked, this, &DepthPrecisionWindow::measure);
  this->Separation->setValue(0.5 * this->analyticResolution());
  this->renderSquares();
}

DepthPrecisionWindow::~DepthPrecisionWindow()
{
  if (this->Window)
  {
    this->Window->Finalize();
  }
}

double DepthPrecisionWindow::analyticResolution() const
{
  return depthResolution(formatOf(this->Format->currentData().toString()),
    this->Near->value(),
    this->Far->value(),
    this->Distance->value());
}

void DepthPrecisionWindow::renderSquares()
{
  if (!(this->Near->value() < this->Far->value()) ||
      this->Distance->value() <= this->Near->value() ||
      this->Distance->value() >= this->Far->value())
  {
    this->Result->setText(tr("Choose near < distance < far."));
    this->updateChart();
    return;
  }
  DepthPrecisionExperiment e(this->Window);
  e.Format = formatOf(this->Format->currentData().toString());
  e.Near = this->Near->value();
  e.Far = this->Far->value();
  e.Distance = this->Distance->value();
  // The order in which a tie shows the back square (whatever the context's depth function).
  vtkSmartPointer<vtkImageData> a = e.image(this->Separation->value(), false);
  vtkSmartPointer<vtkImageData> b = e.image(this->Separation->value(), true);
  const double fa = DepthPrecisionExperiment::backFraction(a);
  const double fb = DepthPrecisionExperiment::backFraction(b);
  vtkImageData* shown = fa >= fb ? a.Get() : b.Get();
  this->Back = std::max(fa, fb);
  int dims[3];
  shown->GetDimensions(dims);
  QImage image(dims[0], dims[1], QImage::Format_RGB888);
  const auto* rgb = static_cast<const unsigned char*>(shown->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
  {
    // VTK's rows run bottom-up.
    std::copy_n(rgb + 3 * static_cast<std::size_t>(dims[1] - 1 - y) * dims[0],
      3 * dims[0],
      image.scanLine(y));
  }
  this->Image = image;
  this->Picture->setPixmap(QPixmap::fromImage(image));
  QString text = tr("Analytic resolution at z: %1. Back square shows at %2 % of the pixels.")
                   .arg(sci(this->analyticResolution()))
                   .arg(100.0 * this->Back, 0, 'f', 1);
  if (this->Threshold > 0)
  {
    text += tr(" Measured threshold %1 (%2 x analytic).")
              .arg(sci(this->Threshold))
              .arg(this->Threshold / this->analyticResolution(), 0, 'f', 2);
  }
  this->Result->setText(text);
  this->updateChart();
}

void DepthPrecisionWindow::measure()
{
  DepthPrecisionExperiment e(this->Window);
  e.Format = formatOf(this->Format->currentData().toString());
  e.Near = this->Near->value();
  e.Far = this->Far->value();
  e.Distance = this->Distance->value();
  this->Threshold = e.threshold();
  this->renderSquares();
}

void DepthPrecisionWindow::updateChart()
{
  this->Chart->setCurve(this->Format->currentData().toString(),
    this->Near->value(),
    this->Far->value(),
    this->Distance->value(),
    this->Threshold);
}
} // namespace gui
} // namespace parallax
