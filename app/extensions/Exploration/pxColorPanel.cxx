// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxColorPanel.h"

#include "pxColorMap.h"
#include "pxError.h"
#include "pxExplorationView.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxSceneRenderer.h"
#include "pxSceneTreeView.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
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

#include <cfloat>

namespace parallax
{
namespace gui
{
namespace
{
vtkPolyData* surfaceOf(vtkActor* actor)
{
  auto* mapper = actor ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
  return mapper ? mapper->GetInput() : nullptr;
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
    });
  QObject::connect(applyButton, &QPushButton::clicked, this, [this] { this->apply(); });
  QObject::connect(clearButton, &QPushButton::clicked, this, [this] { this->clear(); });
  if (SceneTreeView* tree = window.sceneTree())
  {
    QObject::connect(tree, &SceneTreeView::currentNodeChanged, this, [this] { this->refresh(); });
  }
}

ColorPanel::~ColorPanel() = default;

vtkProp* ColorPanel::scalarBar() const
{
  return this->ScalarBar;
}

void ColorPanel::refresh()
{
  const QString previous = this->Array->currentText();
  this->Array->clear();
  vtkPolyData* poly = surfaceOf(this->Window.sceneRenderer().actor(this->Window.selectedNode()));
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
  const int keep = this->Array->findText(previous);
  if (keep >= 0)
  {
    this->Array->setCurrentIndex(keep);
  }
  this->Status->setText(
    this->Array->count() > 0 ? QString() : QObject::tr("The object has no arrays."));
}

bool ColorPanel::apply()
{
  vtkActor* actor = this->Window.sceneRenderer().actor(this->Window.selectedNode());
  if (!actor || this->Array->currentText().isEmpty())
  {
    this->Status->setText(QObject::tr("Select an object and one of its arrays."));
    return false;
  }
  vtkRenderer* renderer = this->Window.view().renderer();
  if (this->ScalarBar)
  {
    renderer->RemoveViewProp(this->ScalarBar);
    this->ScalarBar = nullptr;
  }
  ExplorationView view;
  view.ColorBy = this->Array->currentText().toStdString();
  view.ColorMap = this->Map->currentText().toStdString();
  view.LogScale = this->Log->isChecked();
  view.ScalarBar = this->Bar->isChecked();
  if (this->Custom->isChecked())
  {
    view.Range = std::array<double, 2>{ this->Minimum->value(), this->Maximum->value() };
  }
  try
  {
    const ExplorationView::Outcome outcome = view.apply(renderer, actor, nullptr, true);
    if (!outcome.Colored)
    {
      this->Status->setText(QString::fromStdString(outcome.Skipped));
      return false;
    }
    for (const auto& prop : outcome.Props)
    {
      this->ScalarBar = prop; // the only prop a surface colouring adds is its bar
    }
  }
  catch (const Error& e)
  {
    this->Status->setText(QString::fromStdString(e.what()));
    return false;
  }
  this->Status->setText(
    QObject::tr("Coloured by %1 (%2).").arg(this->Array->currentText(), this->Map->currentText()));
  this->Window.requestRender();
  return true;
}

void ColorPanel::clear()
{
  if (this->ScalarBar)
  {
    this->Window.view().renderer()->RemoveViewProp(this->ScalarBar);
    this->ScalarBar = nullptr;
  }
  const NodeId id = this->Window.selectedNode();
  vtkActor* actor = this->Window.sceneRenderer().actor(id);
  if (auto* mapper = actor ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr)
  {
    // Undo what ColorMapping::apply set; the scene renderer then re-applies the material.
    mapper->SetScalarModeToDefault();
    mapper->SetLookupTable(nullptr);
    mapper->UseLookupTableScalarRangeOff();
    mapper->InterpolateScalarsBeforeMappingOff();
    this->Window.sceneRenderer().updateNode(this->Window.document().scene(), id);
  }
  this->Status->setText(QString());
  this->Window.requestRender();
}
} // namespace gui
} // namespace parallax
