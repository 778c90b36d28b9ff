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

#include <cfloat>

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
  QObject::connect(applyButton, &QPushButton::clicked, this, [this] { this->apply(); });
  window.document().addListener(
    [this](const SceneChange& change)
    {
      if (this->isVisible() &&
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
  this->Status->setText(
    this->Array->count() > 0 ? QString() : QObject::tr("The object has no arrays."));
}

bool ColorPanel::apply()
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
  this->Window.document().execute(std::make_unique<SectionEditCommand>(id,
    ExplorationSection::Key,
    section.toJson(),
    "Colour by " + section.ColorBy,
    SectionEditCommand::nextGesture()));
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
