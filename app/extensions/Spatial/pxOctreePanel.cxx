// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxOctreePanel.h"

#include "pxAlgorithmMonitor.h"
#include "pxGuiReporter.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxSceneRenderer.h"
#include "vtkPxOctreeFilter.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkDataSetMapper.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkThreshold.h>
#include <vtkUnstructuredGrid.h>

namespace parallax
{
namespace gui
{
OctreePanel::OctreePanel(MainWindow& window)
  : QDockWidget(QObject::tr("Octree"), &window)
  , Window(window)
{
  this->setObjectName("SpatialOctreePanel");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* form = new QFormLayout;
  this->Depth = new QSpinBox(body);
  this->Depth->setObjectName("octreeDepth");
  this->Depth->setRange(0, 9);
  this->Depth->setValue(5);
  form->addRow(QObject::tr("Depth"), this->Depth);
  this->ShowWhite = new QCheckBox(QObject::tr("Show white (outside) cells"), body);
  this->ShowWhite->setObjectName("octreeShowWhite");
  form->addRow(this->ShowWhite);
  layout->addLayout(form);
  auto* show = new QPushButton(QObject::tr("Octree of the selection"), body);
  show->setObjectName("octreeShow");
  auto* clear = new QPushButton(QObject::tr("Clear"), body);
  clear->setObjectName("octreeClear");
  layout->addWidget(show);
  layout->addWidget(clear);
  this->Statistics = new QLabel(QObject::tr("Select a closed surface."), body);
  this->Statistics->setObjectName("octreeStatistics");
  this->Statistics->setWordWrap(true);
  this->Statistics->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(this->Statistics);
  layout->addStretch(1);
  this->setWidget(body);
  QObject::connect(
    show, &QPushButton::clicked, this, [this] { this->showOctree(this->Depth->value()); });
  QObject::connect(clear, &QPushButton::clicked, this, [this] { this->clear(); });
}

OctreePanel::~OctreePanel() = default;

vtkActor* OctreePanel::octreeActor() const
{
  return this->Actor;
}

void OctreePanel::clear()
{
  if (this->Actor)
  {
    this->Window.view().renderer()->RemoveActor(this->Actor);
    this->Actor = nullptr;
    this->Window.requestRender();
  }
}

bool OctreePanel::showOctree(int depth)
{
  this->clear();
  vtkActor* object = this->Window.sceneRenderer().actor(this->Window.selectedNode());
  vtkPolyData* surface = object && object->GetMapper()
                           ? vtkPolyData::SafeDownCast(object->GetMapper()->GetInput())
                           : nullptr;
  if (!surface)
  {
    this->Statistics->setText(QObject::tr("Select a surface object first."));
    return false;
  }
  vtkNew<vtkPxOctreeFilter> octree;
  octree->SetInputData(surface);
  octree->SetMaxDepth(depth);
  octree->GenerateLeafBoxesOn();
  {
    AlgorithmMonitor monitor(octree, nullptr, "octree"); // the reason goes to the label
    octree->Update();
  }
  if (!octree->GetErrorMessage().empty())
  {
    const QString reason = QString::fromStdString(octree->GetErrorMessage());
    this->Statistics->setText(QObject::tr("No octree: %1").arg(reason));
    this->Window.reporter().warning("octree: " + octree->GetErrorMessage());
    return false;
  }
  vtkNew<vtkThreshold> visible; // drop white cells unless asked for
  visible->SetInputData(octree->GetLeafBoxesOutput());
  visible->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "state");
  visible->SetLowerThreshold(this->ShowWhite->isChecked() ? 0.0 : 1.0);
  visible->SetUpperThreshold(2.0);
  visible->Update();
  vtkNew<vtkLookupTable> colours;
  colours->SetNumberOfTableValues(3);
  colours->SetTableValue(0, 0.95, 0.95, 0.95, 1.0); // white: outside
  colours->SetTableValue(1, 0.08, 0.08, 0.08, 1.0); // black: inside
  colours->SetTableValue(2, 1.0, 0.55, 0.0, 1.0);   // partial: boundary
  colours->SetTableRange(0, 2);
  colours->Build();
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(visible->GetOutput());
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("state");
  mapper->SetLookupTable(colours);
  mapper->SetScalarRange(0, 2);
  mapper->ScalarVisibilityOn();
  this->Actor = vtkSmartPointer<vtkActor>::New();
  this->Actor->SetMapper(mapper);
  this->Actor->GetProperty()->SetOpacity(0.35);
  this->Actor->GetProperty()->EdgeVisibilityOn();
  this->Actor->GetProperty()->SetEdgeColor(0.3, 0.3, 0.3);
  this->Actor->SetUserMatrix(object->GetMatrix()); // the object's placement in the scene
  this->Actor->PickableOff();
  this->Window.view().renderer()->AddActor(this->Actor);
  this->Window.requestRender();

  const double black = octree->GetBlackVolume();
  const double partial = octree->GetPartialVolume();
  this->Statistics->setText(QObject::tr("Depth %1 (reached %2), %3 nodes\n"
                                        "Leaves: %4 white, %5 black, %6 partial\n"
                                        "Volume: black %7, partial %8\n"
                                        "The true volume lies in [%7, %9].")
                              .arg(depth)
                              .arg(octree->GetDepthReached())
                              .arg(octree->GetNumberOfNodes())
                              .arg(octree->GetNumberOfWhiteLeaves())
                              .arg(octree->GetNumberOfBlackLeaves())
                              .arg(octree->GetNumberOfPartialLeaves())
                              .arg(black, 0, 'g', 6)
                              .arg(partial, 0, 'g', 6)
                              .arg(black + partial, 0, 'g', 6));
  return true;
}
} // namespace gui
} // namespace parallax
