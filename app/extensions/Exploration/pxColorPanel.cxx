// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxColorPanel.h"

#include "pxColorMap.h"
#include "pxColorMapping.h"
#include "pxError.h"
#include "pxExplorationSection.h"
#include "pxExplorationView.h"
#include "pxGeometryCache.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxSceneRenderer.h"
#include "pxSceneTreeView.h"
#include "pxSectionEditCommand.h"
#include "pxTimeRange.h"
#include "pxTransferFunctionEditor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <QWidget>

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
/** The node's surface as the cache made it (its arrays; not the outline a volume shows). */
vtkSmartPointer<vtkPolyData> surfaceOf(MainWindow& window, NodeId id)
{
  const Node* node = window.document().scene().find(id);
  if (!node || node->Object.Type == ObjectSpec::Kind::None)
  {
    return nullptr;
  }
  try
  {
    return window.cache().object(node->Object, window.document().scene());
  }
  catch (const Error&)
  {
    return nullptr;
  }
}

/** Counts of the colour array's values (its component or magnitude) in 96 bins over range. */
std::vector<long long> histogramOf(vtkDataArray* a,
  int component,
  const std::array<double, 2>& range)
{
  std::vector<long long> bins(96, 0);
  const double span = range[1] - range[0];
  if (!a || !(span > 0))
  {
    return bins;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    double v = 0.0;
    if (component >= 0 || a->GetNumberOfComponents() == 1)
    {
      v = a->GetComponent(i, std::max(component, 0));
    }
    else
    {
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        v += a->GetComponent(i, c) * a->GetComponent(i, c);
      }
      v = std::sqrt(v);
    }
    if (std::isfinite(v))
    {
      const int b = std::clamp(static_cast<int>((v - range[0]) / span * 96.0), 0, 95);
      ++bins[static_cast<std::size_t>(b)];
    }
  }
  return bins;
}

/** The preset map over range as a transfer function: 5 colour points, opacity 1. */
TransferFunctionPreset sampled(const ColorMap& map, const std::array<double, 2>& range, bool log)
{
  TransferFunctionPreset f;
  f.Name = "custom";
  const int n = 5;
  for (int i = 0; i < n; ++i)
  {
    const double t = i / static_cast<double>(n - 1);
    const double v = log && range[0] > 0.0 ? range[0] * std::pow(range[1] / range[0], t)
                                           : range[0] + t * (range[1] - range[0]);
    const std::array<double, 3> c = map.at(t);
    f.Colors.push_back({ v, c[0], c[1], c[2] });
  }
  f.Opacities = { { range[0], 1.0 }, { range[1], 1.0 } };
  return f;
}
} // namespace

ColorPanel::ColorPanel(MainWindow& window)
  : QDockWidget(QObject::tr("Colour"), &window)
  , Window(window)
{
  this->setObjectName("ExplorationColorPanel");
  auto* body = new QWidget(this);
  auto* form = new QFormLayout;
  this->Array = new QComboBox(body);
  this->Array->setObjectName("colorArray");
  form->addRow(QObject::tr("Array"), this->Array);
  this->Map = new QComboBox(body);
  this->Map->setObjectName("colorMap");
  for (const std::string& name : ColorMap::names())
  {
    this->Map->addItem(QString::fromStdString(name));
  }
  form->addRow(QObject::tr("Colour map"), this->Map);
  this->Custom = new QCheckBox(QObject::tr("Custom range"), body);
  form->addRow(this->Custom);
  this->Minimum = new QDoubleSpinBox(body);
  this->Maximum = new QDoubleSpinBox(body);
  for (QDoubleSpinBox* box : { this->Minimum, this->Maximum })
  {
    box->setRange(-DBL_MAX, DBL_MAX);
    box->setDecimals(4);
    box->setEnabled(false);
  }
  this->Maximum->setValue(1.0);
  auto* range = new QHBoxLayout;
  range->addWidget(this->Minimum);
  range->addWidget(this->Maximum);
  form->addRow(QObject::tr("Min / max"), range);
  this->OverTime = new QCheckBox(QObject::tr("Range over all time steps"), body);
  this->OverTime->setObjectName("colorRangeOverTime");
  this->OverTime->setToolTip(QObject::tr(
    "The colour range of the array over every time step of a time-varying file (.pvd)"));
  form->addRow(this->OverTime);
  this->Log = new QCheckBox(QObject::tr("Log scale"), body);
  form->addRow(this->Log);
  this->Bar = new QCheckBox(QObject::tr("Scalar bar"), body);
  this->Bar->setChecked(true);
  form->addRow(this->Bar);
  this->CustomMap = new QCheckBox(QObject::tr("Custom colour map"), body);
  this->CustomMap->setObjectName("colorCustomMap");
  this->CustomMap->setToolTip(
    QObject::tr("Edit the colours and opacities over the array's histogram instead of the preset"));
  form->addRow(this->CustomMap);
  this->Editor = new TransferFunctionEditor(body);
  this->Editor->setObjectName("colorMapEditor");
  this->Editor->setToolTip(QObject::tr("Drag points; click to add (in the strip: a colour "
                                       "point); double-click a colour point to pick its colour; "
                                       "right-click to remove"));
  this->Editor->setVisible(false);
  form->addRow(this->Editor);
  auto* buttons = new QHBoxLayout;
  auto* applyButton = new QPushButton(QObject::tr("Apply"), body);
  applyButton->setObjectName("colorApply");
  auto* clearButton = new QPushButton(QObject::tr("Material colour"), body);
  buttons->addWidget(applyButton);
  buttons->addWidget(clearButton);
  this->Status = new QLabel(body);
  this->Status->setWordWrap(true);
  auto* layout = new QVBoxLayout(body);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(this->Status);
  layout->addStretch();
  this->setWidget(body);

  QObject::connect(this->Custom,
    &QCheckBox::toggled,
    this,
    [this](bool on)
    {
      this->Minimum->setEnabled(on);
      this->Maximum->setEnabled(on);
      if (on)
      {
        this->OverTime->setChecked(false);
      }
    });
  // From the data (neither box), custom, or over time: one of the three.
  QObject::connect(this->OverTime,
    &QCheckBox::toggled,
    this,
    [this](bool on)
    {
      if (on)
      {
        this->Custom->setChecked(false);
      }
    });
  QObject::connect(this->CustomMap,
    &QCheckBox::toggled,
    this,
    [this](bool on)
    {
      if (this->Updating)
      {
        return;
      }
      if (on && !this->loadEditor(true))
      {
        const QSignalBlocker block(this->CustomMap);
        this->CustomMap->setChecked(false);
        return;
      }
      this->Editor->setVisible(on);
      this->commit(
        on ? "Custom colour map" : "Preset colour map", SectionEditCommand::nextGesture());
    });
  // Another array: the editor's histogram and range follow (its points stay until Apply).
  QObject::connect(this->Array,
    QOverload<int>::of(&QComboBox::currentIndexChanged),
    this,
    [this](int)
    {
      if (this->CustomMap->isChecked())
      {
        this->loadEditor(false);
      }
    });
  this->Editor->onChanged = [this](bool dragging)
  {
    if (this->Updating)
    {
      return;
    }
    if (this->Gesture == 0)
    {
      this->Gesture = SectionEditCommand::nextGesture();
    }
    this->commit("Edit colour map", this->Gesture);
    if (!dragging)
    {
      this->Gesture = 0;
      this->Window.document().breakMerge();
    }
  };
  QObject::connect(applyButton,
    &QPushButton::clicked,
    this,
    [this] { this->commit("", SectionEditCommand::nextGesture()); });
  window.document().addListener(
    [this](const SceneChange& change)
    {
      if (!this->Updating && this->isVisible() &&
          (change.What != SceneChange::Kind::Node || change.Id == this->Window.selectedNode()))
      {
        this->refresh();
      }
    });
  QObject::connect(clearButton, &QPushButton::clicked, this, [this] { this->clear(); });
  if (SceneTreeView* tree = window.sceneTree())
  {
    QObject::connect(tree, &SceneTreeView::currentNodeChanged, this, [this] { this->refresh(); });
  }
}

ColorPanel::~ColorPanel() = default;

vtkProp* ColorPanel::scalarBar() const
{
  for (vtkProp* prop : this->Window.sceneRenderer().decorations(this->Window.selectedNode()))
  {
    if (vtkScalarBarActor::SafeDownCast(prop))
    {
      return prop;
    }
  }
  return nullptr;
}

void ColorPanel::refresh()
{
  const QString previous = this->Array->currentText();
  const NodeId id = this->Window.selectedNode();
  ExplorationSection section;
  if (const Node* node = this->Window.document().scene().find(id))
  {
    try
    {
      section = ExplorationSection::of(*node);
    }
    catch (const Error& e)
    {
      this->Status->setText(QString::fromStdString(e.what()));
    }
  }
  const QSignalBlocker block(this->Array);
  this->Array->clear();
  vtkSmartPointer<vtkPolyData> poly = surfaceOf(this->Window, id);
  if (!poly)
  {
    this->Status->setText(QObject::tr("Select an object with data arrays."));
    return;
  }
  auto add = [this](vtkFieldData* fd, const char* prefix)
  {
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* a = fd->GetArray(i);
      if (!a || !a->GetName())
      {
        continue;
      }
      const QString name = QString(prefix) + a->GetName();
      this->Array->addItem(name);
      if (a->GetNumberOfComponents() > 1)
      {
        this->Array->addItem(name + ":magnitude");
        for (int c = 0; c < a->GetNumberOfComponents(); ++c)
        {
          this->Array->addItem(name + ":" + QString::number(c));
        }
      }
    }
  };
  add(poly->GetPointData(), "point:");
  add(poly->GetCellData(), "cell:");
  const QString wanted =
    section.ColorBy.empty() ? previous : QString::fromStdString(section.ColorBy);
  int keep = this->Array->findText(wanted);
  if (keep < 0 && !section.ColorBy.empty())
  {
    this->Array->addItem(wanted);
    keep = this->Array->count() - 1;
  }
  if (keep >= 0)
  {
    this->Array->setCurrentIndex(keep);
  }
  if (!section.ColorBy.empty())
  {
    this->Map->setCurrentText(
      QString::fromStdString(section.ColorMap.empty() ? "viridis" : section.ColorMap));
    this->Custom->setChecked(section.Range.has_value() && !section.RangeOverTime);
    this->OverTime->setChecked(section.RangeOverTime);
    if (section.Range)
    {
      this->Minimum->setValue((*section.Range)[0]);
      this->Maximum->setValue((*section.Range)[1]);
    }
    this->Log->setChecked(section.LogScale);
    this->Bar->setChecked(section.ScalarBar);
  }
  {
    // A volume's transfer function is the Volume dock's; a surface's is the custom colour map.
    this->Updating = true;
    const bool custom = section.Transfer.has_value() && !section.Volume && !section.ColorBy.empty();
    this->CustomMap->setEnabled(!section.Volume);
    this->CustomMap->setChecked(custom);
    if (custom)
    {
      this->Editor->setFunction(*section.Transfer, { 0.0, 1.0 }, {});
      this->loadEditor(false);
    }
    this->Editor->setVisible(custom);
    this->Updating = false;
  }
  this->Status->setText(
    this->Array->count() > 0 ? QString() : QObject::tr("The object has no arrays."));
}

bool ColorPanel::loadEditor(bool reset)
{
  vtkSmartPointer<vtkPolyData> poly = surfaceOf(this->Window, this->Window.selectedNode());
  if (!poly || this->Array->currentText().isEmpty())
  {
    this->Status->setText(QObject::tr("Select an object and one of its arrays."));
    return false;
  }
  try
  {
    ColorBy spec = ColorBy::parse(this->Array->currentText().toStdString());
    spec.Map = this->Map->currentText().toStdString();
    spec.LogScale = this->Log->isChecked();
    if (this->Custom->isChecked())
    {
      spec.Range = std::array<double, 2>{ this->Minimum->value(), this->Maximum->value() };
    }
    const ColorMapping m = ColorMapping::make(poly, spec);
    const std::vector<long long> histogram =
      histogramOf(ColorMapping::findArray(poly, spec), m.Component, m.Range);
    const bool wasUpdating = this->Updating;
    this->Updating = true;
    this->Editor->setFunction(reset ? sampled(ColorMap::preset(spec.Map), m.Range, spec.LogScale)
                                    : this->Editor->function(),
      m.Range,
      histogram);
    this->Updating = wasUpdating;
  }
  catch (const Error& e)
  {
    this->Status->setText(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool ColorPanel::apply()
{
  return this->commit("", SectionEditCommand::nextGesture());
}

bool ColorPanel::commit(const std::string& text, int gesture)
{
  const NodeId id = this->Window.selectedNode();
  const Node* node = this->Window.document().scene().find(id);
  if (!node || node->Object.Type == ObjectSpec::Kind::None || this->Array->currentText().isEmpty())
  {
    this->Status->setText(QObject::tr("Select an object and one of its arrays."));
    return false;
  }
  ExplorationSection section;
  try
  {
    section = ExplorationSection::of(*node);
  }
  catch (const Error&)
  {
    section = ExplorationSection(); // a malformed section is replaced
  }
  section.ColorBy = this->Array->currentText().toStdString();
  section.ColorMap = this->Map->currentText().toStdString();
  section.LogScale = this->Log->isChecked();
  section.ScalarBar = this->Bar->isChecked();
  section.Range.reset();
  section.RangeOverTime = this->OverTime->isChecked();
  if (this->Custom->isChecked() && !section.RangeOverTime)
  {
    section.Range = std::array<double, 2>{ this->Minimum->value(), this->Maximum->value() };
  }
  if (!section.Volume)
  {
    // The custom colour map (a volume's transfer function stays the Volume dock's).
    section.Transfer.reset();
    if (this->CustomMap->isChecked())
    {
      section.Transfer = this->Editor->function();
      section.Transfer->Name = "custom";
    }
  }
  try
  {
    // Check before the edit, so a bad choice is reported here and not left in the scene.
    ColorBy spec = ColorBy::parse(section.ColorBy);
    spec.Map = section.ColorMap;
    spec.Range = section.Range;
    spec.LogScale = section.LogScale;
    ColorMap::preset(spec.Map);
    if (section.Range && !((*section.Range)[0] < (*section.Range)[1]))
    {
      throw Error("range", "the minimum must be below the maximum");
    }
    vtkSmartPointer<vtkPolyData> poly = surfaceOf(this->Window, id);
    if (!poly)
    {
      throw Error(node->Name, "the object could not be loaded");
    }
    ColorMapping::make(poly, spec);
    if (section.RangeOverTime)
    {
      if (node->Object.Type != ObjectSpec::Kind::File)
      {
        throw Error(node->Name, "a range over time needs an object read from a file");
      }
      const TimeRange overTime =
        TimeRange::ofFile(this->Window.document().scene().resolvePath(node->Object.File), spec);
      {
        const QSignalBlocker block(this->Minimum), blockMax(this->Maximum);
        this->Minimum->setValue(overTime.Range[0]);
        this->Maximum->setValue(overTime.Range[1]);
      }
      this->TimeSteps = static_cast<int>(overTime.PerStep.size());
    }
  }
  catch (const Error& e)
  {
    this->Status->setText(QString::fromStdString(e.what()));
    return false;
  }
  this->Updating = true; // the controls are the edit's source: no refresh (mid-drag) from it
  this->Window.document().execute(std::make_unique<SectionEditCommand>(id,
    ExplorationSection::Key,
    section.toJson(),
    text.empty() ? "Colour by " + section.ColorBy : text,
    gesture));
  this->Updating = false;
  this->Status->setText(section.RangeOverTime
                          ? QObject::tr("Coloured by %1 (%2), range %3 .. %4 over %5 time step(s).")
                              .arg(this->Array->currentText(), this->Map->currentText())
                              .arg(this->Minimum->value())
                              .arg(this->Maximum->value())
                              .arg(this->TimeSteps)
                          : QObject::tr("Coloured by %1 (%2).")
                              .arg(this->Array->currentText(), this->Map->currentText()));
  this->Window.requestRender();
  return true;
}

void ColorPanel::clear()
{
  const NodeId id = this->Window.selectedNode();
  const Node* node = this->Window.document().scene().find(id);
  if (!node || !node->Sections.count(ExplorationSection::Key))
  {
    return;
  }
  ExplorationSection section;
  try
  {
    section = ExplorationSection::of(*node);
  }
  catch (const Error&)
  {
  }
  section.ColorBy.clear();
  section.ColorMap.clear();
  section.Range.reset();
  section.RangeOverTime = false;
  section.LogScale = false;
  section.ScalarBar = true;
  if (!section.Volume)
  {
    section.Transfer.reset(); // the custom colour map
  }
  this->Window.document().execute(std::make_unique<SectionEditCommand>(id,
    ExplorationSection::Key,
    section.empty() ? std::nullopt : std::optional<std::string>(section.toJson()),
    "Material colour",
    SectionEditCommand::nextGesture()));
  this->Status->setText(QString());
  this->Window.requestRender();
}
} // namespace gui
} // namespace parallax
