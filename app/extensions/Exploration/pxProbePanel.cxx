// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxProbePanel.h"

#include "pxArrayStatistics.h"
#include "pxError.h"
#include "pxExplorationDecorator.h"
#include "pxMainWindow.h"
#include "pxPlotWidget.h"
#include "pxProbe.h"
#include "pxRenderView.h"
#include "pxSceneRenderer.h"
#include "pxSceneTreeView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp3D.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace parallax
{
namespace gui
{
namespace
{
vtkSmartPointer<vtkDataSet> dataOf(MainWindow& window, NodeId id)
{
  const Scene& scene = window.document().scene();
  const Node* node = scene.find(id);
  if (!node || node->Object.Type == ObjectSpec::Kind::None)
  {
    return nullptr;
  }
  return vtkDataSet::SafeDownCast(explorationData(node->Object, scene));
}

void addArrays(vtkFieldData* fd, const QString& prefix, QComboBox* box)
{
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = fd->GetArray(i);
    if (a && a->GetName())
    {
      box->addItem(prefix + a->GetName());
      if (a->GetNumberOfComponents() > 1)
      {
        box->addItem(prefix + a->GetName() + ":magnitude");
      }
    }
  }
}
} // namespace

std::string PickResult::text() const
{
  if (!this->Hit)
  {
    return "Nothing under the cursor.";
  }
  std::ostringstream out;
  out << std::setprecision(8);
  out << "Position: " << this->World[0] << ", " << this->World[1] << ", " << this->World[2] << "\n";
  if (this->Local != this->World)
  {
    out << "Object coordinates: " << this->Local[0] << ", " << this->Local[1] << ", "
        << this->Local[2] << "\n";
  }
  if (this->Voxel)
  {
    out << "Voxel (i, j, k): " << this->Ijk[0] << ", " << this->Ijk[1] << ", " << this->Ijk[2]
        << " = " << this->VoxelValue << "\n";
  }
  if (this->PointId >= 0)
  {
    out << "Point id: " << this->PointId << "\n";
  }
  if (this->CellId >= 0)
  {
    out << "Cell id: " << this->CellId << "\n";
  }
  for (const auto& [name, values] : this->Values)
  {
    out << name << ":";
    for (double v : values)
    {
      out << " " << v;
    }
    out << "\n";
  }
  return out.str();
}

ProbePanel::ProbePanel(MainWindow& window)
  : QDockWidget(QObject::tr("Probe"), &window)
  , Main(window)
{
  this->setObjectName("ExplorationProbePanel");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);

  auto* pickGroup = new QGroupBox(QObject::tr("Pick and measure"), body);
  auto* pickLayout = new QVBoxLayout(pickGroup);
  this->PickOn = new QCheckBox(QObject::tr("Pick with a click in the view"), pickGroup);
  this->PickOn->setObjectName("probePick");
  this->PickText = new QPlainTextEdit(pickGroup);
  this->PickText->setReadOnly(true);
  this->PickText->setMaximumHeight(120);
  this->Measure = new QLabel(pickGroup);
  this->Measure->setWordWrap(true);
  auto* clearButton = new QPushButton(QObject::tr("Clear picks"), pickGroup);
  auto* widgetButtons = new QHBoxLayout;
  auto* distanceButton = new QPushButton(QObject::tr("Distance widget"), pickGroup);
  distanceButton->setObjectName("measureDistanceWidget");
  auto* angleButton = new QPushButton(QObject::tr("Angle widget"), pickGroup);
  angleButton->setObjectName("measureAngleWidget");
  auto* removeButton = new QPushButton(QObject::tr("Remove"), pickGroup);
  widgetButtons->addWidget(distanceButton);
  widgetButtons->addWidget(angleButton);
  widgetButtons->addWidget(removeButton);
  this->WidgetValues = new QLabel(pickGroup);
  this->WidgetValues->setObjectName("measureWidgetValues");
  this->WidgetValues->setWordWrap(true);
  this->WidgetValues->setTextInteractionFlags(Qt::TextSelectableByMouse);
  pickLayout->addWidget(this->PickOn);
  pickLayout->addWidget(this->PickText);
  pickLayout->addWidget(this->Measure);
  pickLayout->addWidget(clearButton);
  pickLayout->addLayout(widgetButtons);
  pickLayout->addWidget(this->WidgetValues);
  layout->addWidget(pickGroup);

  auto* lineGroup = new QGroupBox(QObject::tr("Line probe"), body);
  auto* lineForm = new QFormLayout(lineGroup);
  for (int end = 0; end < 2; ++end)
  {
    auto* row = new QHBoxLayout;
    for (int k = 0; k < 3; ++k)
    {
      auto* box = new QDoubleSpinBox(lineGroup);
      box->setRange(-1e9, 1e9);
      box->setDecimals(3);
      this->LineEnds[3 * end + k] = box;
      row->addWidget(box);
    }
    lineForm->addRow(end == 0 ? QObject::tr("From") : QObject::tr("To"), row);
  }
  this->Samples = new QSpinBox(lineGroup);
  this->Samples->setRange(2, 100000);
  this->Samples->setValue(100);
  lineForm->addRow(QObject::tr("Samples"), this->Samples);
  this->LineArray = new QComboBox(lineGroup);
  lineForm->addRow(QObject::tr("Array"), this->LineArray);
  auto* lineButtons = new QHBoxLayout;
  auto* fromPicks = new QPushButton(QObject::tr("Last two picks"), lineGroup);
  auto* probeButton = new QPushButton(QObject::tr("Probe"), lineGroup);
  lineButtons->addWidget(fromPicks);
  lineButtons->addWidget(probeButton);
  lineForm->addRow(lineButtons);
  this->LineChart = new PlotWidget(lineGroup);
  this->LineChart->setObjectName("probeLineChart");
  lineForm->addRow(this->LineChart);
  layout->addWidget(lineGroup);

  auto* statsGroup = new QGroupBox(QObject::tr("Statistics"), body);
  auto* statsForm = new QFormLayout(statsGroup);
  this->StatsArray = new QComboBox(statsGroup);
  this->Bins = new QSpinBox(statsGroup);
  this->Bins->setRange(1, 4096);
  this->Bins->setValue(32);
  auto* statsButton = new QPushButton(QObject::tr("Compute"), statsGroup);
  statsForm->addRow(QObject::tr("Array"), this->StatsArray);
  statsForm->addRow(QObject::tr("Bins"), this->Bins);
  statsForm->addRow(statsButton);
  this->StatsText = new QPlainTextEdit(statsGroup);
  this->StatsText->setReadOnly(true);
  this->StatsText->setMaximumHeight(90);
  statsForm->addRow(this->StatsText);
  this->Histogram = new PlotWidget(statsGroup);
  this->Histogram->setObjectName("probeHistogram");
  statsForm->addRow(this->Histogram);
  layout->addWidget(statsGroup);
  this->Status = new QLabel(body);
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);
  layout->addStretch();
  this->setWidget(body);

  QObject::connect(
    this->PickOn, &QCheckBox::toggled, this, [this](bool on) { this->installMouse(on); });
  // The main window may put a new view (and interactor) in the centre (quad-buffer stereo
  // swaps QVTKOpenGLNativeWidget for QVTKOpenGLStereoWidget): follow it.
  QObject::connect(&this->Main,
    &MainWindow::viewChanged,
    this,
    [this]
    {
      if (this->PickOn->isChecked() && this->Observed.Get() != this->Main.view().interactor())
      {
        this->installMouse(true);
      }
    });
  QObject::connect(clearButton, &QPushButton::clicked, this, [this] { this->clearPicks(); });
  QObject::connect(
    distanceButton, &QPushButton::clicked, this, [this] { this->showDistanceWidget(); });
  QObject::connect(angleButton, &QPushButton::clicked, this, [this] { this->showAngleWidget(); });
  QObject::connect(removeButton, &QPushButton::clicked, this, [this] { this->removeWidgets(); });
  this->Widgets.OnChange = [this]
  {
    if (this->Widgets.hasDistance())
    {
      this->DistancePoints = this->Widgets.distancePoints();
    }
    if (this->Widgets.hasAngle())
    {
      this->AnglePoints = this->Widgets.anglePoints();
    }
    this->updateWidgetLabel();
  };
  // After a view swap the widgets move to the new view's interactor, at the same points (the
  // old view's interactor takes its widgets with it).
  QObject::connect(&this->Main,
    &MainWindow::viewChanged,
    this,
    [this]
    {
      vtkRenderWindowInteractor* now = this->Main.view().interactor();
      if (!now || this->Widgets.interactor() == now)
      {
        return;
      }
      if (this->WantDistance)
      {
        const auto d = this->DistancePoints;
        this->Widgets.showDistance(now, d[0], d[1]);
      }
      if (this->WantAngle)
      {
        const auto a = this->AnglePoints;
        this->Widgets.showAngle(now, a[0], a[1], a[2]);
      }
    });
  QObject::connect(probeButton, &QPushButton::clicked, this, [this] { this->probeLine(); });
  QObject::connect(fromPicks,
    &QPushButton::clicked,
    this,
    [this]
    {
      if (this->Picks.size() < 2)
      {
        this->Status->setText(QObject::tr("Pick two points first."));
        return;
      }
      const auto& a = this->Picks[this->Picks.size() - 2];
      const auto& b = this->Picks.back();
      for (int k = 0; k < 3; ++k)
      {
        this->LineEnds[k]->setValue(a[k]);
        this->LineEnds[3 + k]->setValue(b[k]);
      }
      this->probeLine();
    });
  QObject::connect(statsButton, &QPushButton::clicked, this, [this] { this->computeStatistics(); });
  if (SceneTreeView* tree = window.sceneTree())
  {
    QObject::connect(tree, &SceneTreeView::currentNodeChanged, this, [this] { this->refresh(); });
  }
}

ProbePanel::~ProbePanel()
{
  this->installMouse(false);
  this->Widgets.OnChange = nullptr;
  this->Widgets.clear();
}

namespace
{
/** Three points across the visible scene: its lower x/y corner and the ends along x and y. */
std::array<parallax::Measure::Point, 3> scenePoints(vtkRenderer* renderer)
{
  double b[6] = { 0, 1, 0, 1, 0, 1 };
  renderer->ComputeVisiblePropBounds(b);
  if (!(b[0] <= b[1]))
  {
    b[0] = b[2] = b[4] = 0.0;
    b[1] = b[3] = b[5] = 1.0;
  }
  const double z = 0.5 * (b[4] + b[5]);
  return { parallax::Measure::Point{ b[1], b[2], z },
    parallax::Measure::Point{ b[0], b[2], z },
    parallax::Measure::Point{ b[0], b[3], z } };
}
} // namespace

bool ProbePanel::showDistanceWidget()
{
  vtkRenderWindowInteractor* interactor = this->Main.view().interactor();
  if (!interactor)
  {
    this->Status->setText(QObject::tr("The view has no interactor."));
    return false;
  }
  parallax::Measure::Point a{}, b{};
  if (this->Picks.size() >= 2)
  {
    a = this->Picks[this->Picks.size() - 2];
    b = this->Picks.back();
  }
  else
  {
    const auto p = scenePoints(this->Main.view().renderer());
    a = p[1];
    b = p[0];
  }
  this->WantDistance = true;
  this->Widgets.showDistance(interactor, a, b);
  this->Main.requestRender();
  return true;
}

bool ProbePanel::showAngleWidget()
{
  vtkRenderWindowInteractor* interactor = this->Main.view().interactor();
  if (!interactor)
  {
    this->Status->setText(QObject::tr("The view has no interactor."));
    return false;
  }
  std::array<parallax::Measure::Point, 3> p{};
  if (this->Picks.size() >= 3)
  {
    p = { this->Picks[0], this->Picks[1], this->Picks[2] };
  }
  else
  {
    p = scenePoints(this->Main.view().renderer());
  }
  this->WantAngle = true;
  this->Widgets.showAngle(interactor, p[0], p[1], p[2]);
  this->Main.requestRender();
  return true;
}

void ProbePanel::removeWidgets()
{
  this->WantDistance = false;
  this->WantAngle = false;
  this->Widgets.clear();
  this->updateWidgetLabel();
  this->Main.requestRender();
}

void ProbePanel::updateWidgetLabel()
{
  QString text;
  auto point = [](const parallax::Measure::Point& p)
  {
    return QStringLiteral("(%1, %2, %3)")
      .arg(p[0], 0, 'g', 6)
      .arg(p[1], 0, 'g', 6)
      .arg(p[2], 0, 'g', 6);
  };
  if (this->Widgets.hasDistance())
  {
    const auto d = this->Widgets.distancePoints();
    text += QObject::tr("Distance widget: %1 from %2 to %3")
              .arg(this->Widgets.distance(), 0, 'g', 7)
              .arg(point(d[0]), point(d[1]));
  }
  if (this->Widgets.hasAngle())
  {
    const auto a = this->Widgets.anglePoints();
    text += (text.isEmpty() ? QString() : QStringLiteral("\n")) +
            QObject::tr("Angle widget: %1 degrees at %2")
              .arg(this->Widgets.angleDegrees(), 0, 'g', 6)
              .arg(point(a[1]));
  }
  this->WidgetValues->setText(text);
}

void ProbePanel::refresh()
{
  const QString line = this->LineArray->currentText();
  const QString stats = this->StatsArray->currentText();
  this->LineArray->clear();
  this->StatsArray->clear();
  vtkSmartPointer<vtkDataSet> dataset;
  try
  {
    dataset = dataOf(this->Main, this->Main.selectedNode());
  }
  catch (const Error& e)
  {
    this->Status->setText(QString::fromStdString(e.what()));
  }
  if (!dataset)
  {
    return;
  }
  // Arrays of a volume's scalars may have no name; the probe names them as vtkProbeFilter does.
  addArrays(dataset->GetPointData(), "point:", this->StatsArray);
  addArrays(dataset->GetCellData(), "cell:", this->StatsArray);
  for (int i = 0; i < dataset->GetPointData()->GetNumberOfArrays(); ++i)
  {
    if (const char* name = dataset->GetPointData()->GetArrayName(i))
    {
      this->LineArray->addItem(name);
    }
  }
  if (this->LineArray->findText(line) >= 0)
  {
    this->LineArray->setCurrentText(line);
  }
  if (this->StatsArray->findText(stats) >= 0)
  {
    this->StatsArray->setCurrentText(stats);
  }
  // A line through the middle of the data along x, to start from.
  double b[6];
  dataset->GetBounds(b);
  if (this->LineEnds[0]->value() == 0.0 && this->LineEnds[3]->value() == 0.0)
  {
    const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    for (int k = 0; k < 3; ++k)
    {
      this->LineEnds[k]->setValue(k == 0 ? b[0] : c[k]);
      this->LineEnds[3 + k]->setValue(k == 0 ? b[1] : c[k]);
    }
  }
}

PickResult ProbePanel::pickAt(int x, int y)
{
  PickResult r;
  vtkRenderer* renderer = this->Main.view().renderer();
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.005);
  if (picker->Pick(x, y, 0.0, renderer))
  {
    vtkProp* prop = picker->GetViewProp();
    r.Node = this->Main.sceneRenderer().nodeOf(prop);
    r.Hit = r.Node != NoNode;
  }
  if (r.Hit)
  {
    picker->GetPickPosition(r.World.data());
    r.Local = r.World;
    auto* prop3d = vtkProp3D::SafeDownCast(picker->GetViewProp());
    if (vtkMatrix4x4* m = prop3d ? prop3d->GetUserMatrix() : nullptr)
    {
      vtkNew<vtkMatrix4x4> inverse;
      vtkMatrix4x4::Invert(m, inverse);
      double in[4] = { r.World[0], r.World[1], r.World[2], 1.0 }, out[4];
      inverse->MultiplyPoint(in, out);
      r.Local = { out[0], out[1], out[2] };
    }
    vtkSmartPointer<vtkDataSet> dataset;
    try
    {
      dataset = dataOf(this->Main, r.Node);
    }
    catch (const Error& e)
    {
      this->Status->setText(QString::fromStdString(e.what()));
    }
    auto* image = vtkImageData::SafeDownCast(dataset);
    if (image && image->GetPointData()->GetScalars())
    {
      int extent[6];
      image->GetExtent(extent);
      double origin[3], spacing[3];
      image->GetOrigin(origin);
      image->GetSpacing(spacing);
      if (vtkVolume::SafeDownCast(picker->GetViewProp()))
      {
        picker->GetPointIJK(r.Ijk.data()); // where the ray's opacity passed the threshold
      }
      else
      {
        for (int k = 0; k < 3; ++k)
        {
          r.Ijk[k] = static_cast<int>(std::lround((r.Local[k] - origin[k]) / spacing[k]));
        }
      }
      for (int k = 0; k < 3; ++k)
      {
        r.Ijk[k] = std::clamp(r.Ijk[k], extent[2 * k], extent[2 * k + 1]);
      }
      r.Voxel = true;
      r.VoxelValue = image->GetScalarComponentAsDouble(r.Ijk[0], r.Ijk[1], r.Ijk[2], 0);
      int ijk[3] = { r.Ijk[0], r.Ijk[1], r.Ijk[2] };
      r.PointId = image->ComputePointId(ijk);
      const ProbeResult probe = ProbeResult::atPoint(image, r.Local);
      if (!probe.Samples.empty() && probe.Samples[0].Valid)
      {
        for (std::size_t c = 0; c < probe.Columns.size(); ++c)
        {
          r.Values.emplace_back(
            probe.Columns[c].Name + " (interpolated)", probe.Samples[0].Values[c]);
        }
      }
    }
    else if (vtkDataSet* surface = picker->GetDataSet())
    {
      r.PointId = picker->GetPointId();
      r.CellId = picker->GetCellId();
      auto add = [&r](vtkFieldData* fd, vtkIdType id, const char* where)
      {
        if (id < 0)
        {
          return;
        }
        for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
        {
          vtkDataArray* a = fd->GetArray(i);
          if (!a || id >= a->GetNumberOfTuples())
          {
            continue;
          }
          std::vector<double> values(a->GetNumberOfComponents());
          for (int c = 0; c < a->GetNumberOfComponents(); ++c)
          {
            values[c] = a->GetComponent(id, c);
          }
          r.Values.emplace_back(
            std::string(where) + (a->GetName() ? a->GetName() : "(unnamed)"), values);
        }
      };
      add(surface->GetPointData(), r.PointId, "point ");
      add(surface->GetCellData(), r.CellId, "cell ");
    }
  }
  this->Last = r;
  this->PickText->setPlainText(QString::fromStdString(r.text()));
  if (r.Hit)
  {
    this->Picks.push_back(r.World);
    if (this->Picks.size() > 3)
    {
      this->Picks.erase(this->Picks.begin());
    }
    this->updateMarkers();
  }
  return r;
}

double ProbePanel::distance() const
{
  if (this->Picks.size() < 2)
  {
    return -1.0;
  }
  const auto& a = this->Picks[this->Picks.size() - 2];
  const auto& b = this->Picks.back();
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

double ProbePanel::angle() const
{
  if (this->Picks.size() < 3)
  {
    return -1.0;
  }
  const auto& a = this->Picks[0];
  const auto& m = this->Picks[1];
  const auto& b = this->Picks[2];
  double u[3], v[3], uu = 0, vv = 0, uv = 0;
  for (int k = 0; k < 3; ++k)
  {
    u[k] = a[k] - m[k];
    v[k] = b[k] - m[k];
    uu += u[k] * u[k];
    vv += v[k] * v[k];
    uv += u[k] * v[k];
  }
  if (!(uu > 0) || !(vv > 0))
  {
    return -1.0;
  }
  return std::acos(std::clamp(uv / std::sqrt(uu * vv), -1.0, 1.0)) * 180.0 / M_PI;
}

void ProbePanel::clearPicks()
{
  this->Picks.clear();
  this->updateMarkers();
}

void ProbePanel::updateMarkers()
{
  vtkRenderer* renderer = this->Main.view().renderer();
  if (!this->Markers)
  {
    this->Markers = vtkSmartPointer<vtkActor>::New();
    vtkNew<vtkPolyDataMapper> mapper;
    this->Markers->SetMapper(mapper);
    this->Markers->GetProperty()->SetColor(1.0, 0.85, 0.1);
    this->Markers->GetProperty()->SetPointSize(9);
    this->Markers->GetProperty()->SetLineWidth(2);
    this->Markers->GetProperty()->SetRenderPointsAsSpheres(true);
    this->Markers->GetProperty()->LightingOff();
    this->Markers->PickableOff();
  }
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts, lines;
  for (const auto& p : this->Picks)
  {
    const vtkIdType id = points->InsertNextPoint(p.data());
    verts->InsertNextCell(1, &id);
  }
  if (this->Picks.size() >= 2)
  {
    std::vector<vtkIdType> ids(this->Picks.size());
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
      ids[i] = static_cast<vtkIdType>(i);
    }
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->SetLines(lines);
  vtkPolyDataMapper::SafeDownCast(this->Markers->GetMapper())->SetInputData(poly);
  if (this->Picks.empty())
  {
    renderer->RemoveActor(this->Markers);
  }
  else if (!renderer->HasViewProp(this->Markers))
  {
    renderer->AddActor(this->Markers);
  }
  QString text;
  if (this->distance() >= 0)
  {
    text += QObject::tr("Distance (last two picks): %1").arg(this->distance(), 0, 'g', 7);
  }
  if (this->angle() >= 0)
  {
    text += QObject::tr("\nAngle at the middle pick: %1 degrees").arg(this->angle(), 0, 'g', 6);
  }
  this->Measure->setText(text);
  this->Main.requestRender();
}

bool ProbePanel::probeLine()
{
  vtkSmartPointer<vtkDataSet> dataset;
  try
  {
    dataset = dataOf(this->Main, this->Main.selectedNode());
    if (!dataset)
    {
      throw Error("probe", "select an object with data (a volume, a mesh with arrays)");
    }
    std::array<double, 3> a, b;
    for (int k = 0; k < 3; ++k)
    {
      a[k] = this->LineEnds[k]->value();
      b[k] = this->LineEnds[3 + k]->value();
    }
    const ProbeResult result = ProbeResult::alongLine(dataset, a, b, this->Samples->value());
    std::string column = this->LineArray->currentText().toStdString();
    if (column.empty() && !result.Columns.empty())
    {
      column = result.Columns.front().Name;
    }
    std::vector<double> x, y;
    std::vector<bool> valid;
    for (std::size_t i = 0; i < result.Samples.size(); ++i)
    {
      x.push_back(result.Samples[i].Distance);
      valid.push_back(result.Samples[i].Valid);
      y.push_back(result.Samples[i].Valid ? result.value(i, column) : 0.0);
    }
    this->LineChart->setLine(x, y, valid, QObject::tr("distance"), QString::fromStdString(column));
    this->Status->setText(QObject::tr("%1 samples of %2.")
                            .arg(result.Samples.size())
                            .arg(QString::fromStdString(column)));
    return true;
  }
  catch (const Error& e)
  {
    this->LineChart->clear();
    this->Status->setText(QString::fromStdString(e.what()));
    return false;
  }
}

bool ProbePanel::computeStatistics()
{
  try
  {
    vtkSmartPointer<vtkDataSet> dataset = dataOf(this->Main, this->Main.selectedNode());
    if (!dataset || this->StatsArray->currentText().isEmpty())
    {
      throw Error("statistics", "select an object and one of its arrays");
    }
    const ArrayStatistics s = ArrayStatistics::compute(
      dataset, this->StatsArray->currentText().toStdString(), this->Bins->value());
    std::ostringstream text;
    text << std::setprecision(8) << "Count " << s.Count << ", range [" << s.Minimum << ", "
         << s.Maximum << "]\nMean " << s.Mean << ", std dev " << s.StandardDeviation;
    if (s.NonFinite > 0)
    {
      text << "\n" << s.NonFinite << " values not finite";
    }
    this->StatsText->setPlainText(QString::fromStdString(text.str()));
    this->Histogram->setBars(s.Histogram, s.Minimum, s.Maximum, this->StatsArray->currentText());
    return true;
  }
  catch (const Error& e)
  {
    this->StatsText->setPlainText(QString::fromStdString(e.what()));
    this->Histogram->clear();
    return false;
  }
}

void ProbePanel::installMouse(bool on)
{
  if (this->Observed && this->MouseCommand)
  {
    this->Observed->RemoveObserver(this->MouseCommand);
    this->Observed = nullptr;
  }
  vtkRenderWindowInteractor* interactor = on ? this->Main.view().interactor() : nullptr;
  if (!interactor)
  {
    return;
  }
  if (!this->MouseCommand)
  {
    this->MouseCommand = vtkSmartPointer<vtkCallbackCommand>::New();
    this->MouseCommand->SetClientData(this);
    this->MouseCommand->SetCallback(&ProbePanel::onMouse);
  }
  // A click (press and release within a few pixels) picks; a drag still turns the camera.
  interactor->AddObserver(vtkCommand::LeftButtonPressEvent, this->MouseCommand, 0.5f);
  interactor->AddObserver(vtkCommand::LeftButtonReleaseEvent, this->MouseCommand, 0.5f);
  this->Observed = interactor;
}

void ProbePanel::onMouse(vtkObject* caller, unsigned long event, void* self, void*)
{
  auto* panel = static_cast<ProbePanel*>(self);
  auto* interactor = vtkRenderWindowInteractor::SafeDownCast(caller);
  if (!interactor)
  {
    return;
  }
  const int* p = interactor->GetEventPosition();
  if (event == vtkCommand::LeftButtonPressEvent)
  {
    panel->PressedAt = { p[0], p[1] };
  }
  else if (event == vtkCommand::LeftButtonReleaseEvent && panel->PressedAt[0] >= 0)
  {
    if (std::abs(p[0] - panel->PressedAt[0]) + std::abs(p[1] - panel->PressedAt[1]) <= 3)
    {
      panel->pickAt(p[0], p[1]);
    }
    panel->PressedAt = { -1, -1 };
  }
}
} // namespace gui
} // namespace parallax
