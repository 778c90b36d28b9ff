// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxOctreePanel.h"

#include "pxAlgorithmMonitor.h"
#include "pxBSPTree.h"
#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxGuiReporter.h"
#include "pxMainWindow.h"
#include "pxPointOctree.h"
#include "pxRenderView.h"
#include "pxSceneDocument.h"
#include "pxSceneRenderer.h"
#include "vtkPxBSPDepthSortFilter.h"
#include "vtkPxBSPTree.h"
#include "vtkPxOctreeFilter.h"
#include "vtkPxPointCloudLODFilter.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDataSetMapper.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkThreshold.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace parallax
{
namespace gui
{
namespace
{
using V3 = std::array<double, 3>;
using Plane = std::array<double, 4>; // n.x + d >= 0 is kept

double eval(const Plane& p, const V3& x)
{
  return p[0] * x[0] + p[1] * x[1] + p[2] * x[2] + p[3];
}

/** Sutherland-Hodgman: the part of a convex polygon with eval(h, x) >= 0. */
std::vector<V3> clip(const std::vector<V3>& poly, const Plane& h)
{
  std::vector<V3> out;
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const V3& a = poly[i];
    const V3& b = poly[(i + 1) % poly.size()];
    const double sa = eval(h, a);
    const double sb = eval(h, b);
    if (sa >= 0)
    {
      out.push_back(a);
    }
    if ((sa >= 0) != (sb >= 0))
    {
      const double t = sa / (sa - sb);
      out.push_back(
        { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) });
    }
  }
  return out;
}

/** The plane's polygon inside the box b (a large square in the plane clipped to the box). */
std::vector<V3> boxSection(const double b[6], const Plane& p)
{
  const V3 c{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  const V3 n{ p[0], p[1], p[2] };
  const double s = eval(p, c);
  const V3 o{ c[0] - s * n[0], c[1] - s * n[1], c[2] - s * n[2] }; // c projected on the plane
  // Two unit vectors in the plane.
  V3 u = std::abs(n[0]) < 0.9 ? V3{ 0, -n[2], n[1] } : V3{ -n[2], 0, n[0] };
  const double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  u = { u[0] / lu, u[1] / lu, u[2] / lu };
  const V3 v{ n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0] };
  std::vector<V3> poly;
  for (int k = 0; k < 4; ++k)
  {
    const double su = (k == 0 || k == 3) ? -diagonal : diagonal;
    const double sv = (k < 2) ? -diagonal : diagonal;
    poly.push_back(
      { o[0] + su * u[0] + sv * v[0], o[1] + su * u[1] + sv * v[1], o[2] + su * u[2] + sv * v[2] });
  }
  const Plane faces[6] = { { 1, 0, 0, -b[0] },
    { -1, 0, 0, b[1] },
    { 0, 1, 0, -b[2] },
    { 0, -1, 0, b[3] },
    { 0, 0, 1, -b[4] },
    { 0, 0, -1, b[5] } };
  for (const Plane& f : faces)
  {
    poly = clip(poly, f);
  }
  return poly;
}

/** The selected node's actor and its polygonal input, if any. */
vtkActor* selectedActor(MainWindow& window, vtkPolyData** surface)
{
  vtkActor* actor = window.sceneRenderer().actor(window.selectedNode());
  *surface = actor && actor->GetMapper() ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())
                                         : nullptr;
  return actor;
}

vtkSmartPointer<vtkMatrix4x4> matrixOf(vtkActor* actor)
{
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  if (actor)
  {
    m->DeepCopy(actor->GetMatrix());
  }
  return m;
}
} // namespace

OctreePanel::OctreePanel(MainWindow& window)
  : QDockWidget(QObject::tr("Spatial"), &window)
  , Window(window)
{
  this->setObjectName("SpatialOctreePanel");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);

  auto* octreeBox = new QGroupBox(QObject::tr("Region octree"), body);
  auto* octreeLayout = new QVBoxLayout(octreeBox);
  auto* form = new QFormLayout;
  this->Depth = new QSpinBox(octreeBox);
  this->Depth->setObjectName("octreeDepth");
  this->Depth->setRange(0, 9);
  this->Depth->setValue(5);
  form->addRow(QObject::tr("Depth"), this->Depth);
  this->Threshold = new QDoubleSpinBox(octreeBox);
  this->Threshold->setObjectName("octreeThreshold");
  this->Threshold->setRange(-1e12, 1e12);
  this->Threshold->setDecimals(4);
  this->Threshold->setValue(0.5);
  this->Threshold->setToolTip(QObject::tr("Images and volumes: voxels >= this are inside"));
  form->addRow(QObject::tr("Threshold"), this->Threshold);
  this->ShowWhite = new QCheckBox(QObject::tr("Show white (outside) cells"), octreeBox);
  this->ShowWhite->setObjectName("octreeShowWhite");
  form->addRow(this->ShowWhite);
  octreeLayout->addLayout(form);
  auto* show = new QPushButton(QObject::tr("Octree of the selection"), octreeBox);
  show->setObjectName("octreeShow");
  auto* clear = new QPushButton(QObject::tr("Clear"), octreeBox);
  clear->setObjectName("octreeClear");
  octreeLayout->addWidget(show);
  octreeLayout->addWidget(clear);
  this->Statistics =
    new QLabel(QObject::tr("Select a closed surface, a volume or a point cloud."), octreeBox);
  this->Statistics->setObjectName("octreeStatistics");
  this->Statistics->setWordWrap(true);
  this->Statistics->setTextInteractionFlags(Qt::TextSelectableByMouse);
  octreeLayout->addWidget(this->Statistics);
  layout->addWidget(octreeBox);

  auto* lodBox = new QGroupBox(QObject::tr("Point-cloud level of detail"), body);
  auto* lodLayout = new QFormLayout(lodBox);
  this->LodEnabled = new QCheckBox(QObject::tr("Draw the selected cloud by its octree"), lodBox);
  this->LodEnabled->setObjectName("lodEnabled");
  lodLayout->addRow(this->LodEnabled);
  this->LodPixels = new QDoubleSpinBox(lodBox);
  this->LodPixels->setObjectName("lodPixels");
  this->LodPixels->setRange(0.0, 1000.0);
  this->LodPixels->setValue(2.0);
  this->LodPixels->setToolTip(
    QObject::tr("Octree nodes smaller than this on screen are one point"));
  lodLayout->addRow(QObject::tr("Pixel threshold"), this->LodPixels);
  this->LodBudget = new QSpinBox(lodBox);
  this->LodBudget->setObjectName("lodBudget");
  this->LodBudget->setRange(0, 100000000);
  this->LodBudget->setSingleStep(50000);
  this->LodBudget->setValue(100000);
  this->LodBudget->setSpecialValueText(QObject::tr("no limit"));
  this->LodBudget->setToolTip(QObject::tr(
    "At most this many points per frame; the nodes largest on screen are refined first"));
  lodLayout->addRow(QObject::tr("Point budget"), this->LodBudget);
  this->LodStatus = new QLabel(lodBox);
  this->LodStatus->setObjectName("lodStatus");
  this->LodStatus->setWordWrap(true);
  lodLayout->addRow(this->LodStatus);
  layout->addWidget(lodBox);

  auto* bspBox = new QGroupBox(QObject::tr("BSP tree"), body);
  auto* bspLayout = new QFormLayout(bspBox);
  this->BspLevels = new QSpinBox(bspBox);
  this->BspLevels->setObjectName("bspLevels");
  this->BspLevels->setRange(1, 8);
  this->BspLevels->setValue(3);
  bspLayout->addRow(QObject::tr("Split-plane levels"), this->BspLevels);
  auto* planes = new QPushButton(QObject::tr("Show split planes"), bspBox);
  planes->setObjectName("bspShowPlanes");
  auto* planesOff = new QPushButton(QObject::tr("Hide split planes"), bspBox);
  planesOff->setObjectName("bspHidePlanes");
  bspLayout->addRow(planes);
  bspLayout->addRow(planesOff);
  this->BspTranslucent =
    new QCheckBox(QObject::tr("Draw the selection translucent in BSP order"), bspBox);
  this->BspTranslucent->setObjectName("bspTranslucent");
  bspLayout->addRow(this->BspTranslucent);
  this->BspStatus = new QLabel(bspBox);
  this->BspStatus->setObjectName("bspStatus");
  this->BspStatus->setWordWrap(true);
  bspLayout->addRow(this->BspStatus);
  layout->addWidget(bspBox);
  layout->addStretch(1);
  this->setWidget(body);

  QObject::connect(
    show, &QPushButton::clicked, this, [this] { this->showOctree(this->Depth->value()); });
  QObject::connect(clear, &QPushButton::clicked, this, [this] { this->clear(); });
  QObject::connect(this->Threshold,
    QOverload<double>::of(&QDoubleSpinBox::valueChanged),
    this,
    [this](double) { this->ThresholdEdited = true; });
  QObject::connect(
    this->LodEnabled, &QCheckBox::toggled, this, [this](bool on) { this->setLevelOfDetail(on); });
  QObject::connect(this->LodBudget,
    QOverload<int>::of(&QSpinBox::valueChanged),
    this,
    [this](int) { this->followCamera(); });
  QObject::connect(this->LodPixels,
    QOverload<double>::of(&QDoubleSpinBox::valueChanged),
    this,
    [this](double)
    {
      this->followCamera();
      this->Window.requestRender();
    });
  QObject::connect(planes,
    &QPushButton::clicked,
    this,
    [this] { this->showSplitPlanes(this->BspLevels->value()); });
  QObject::connect(planesOff, &QPushButton::clicked, this, [this] { this->clearSplitPlanes(); });
  QObject::connect(this->BspTranslucent,
    &QCheckBox::toggled,
    this,
    [this](bool on) { this->setBspTranslucency(on); });
}

OctreePanel::~OctreePanel()
{
  if (this->ObservedRenderer)
  {
    this->ObservedRenderer->RemoveObserver(this->ObserverTag);
  }
}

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
  const NodeId id = this->Window.selectedNode();
  const Scene& scene = this->Window.document().scene();
  const Node* node = scene.find(id);
  vtkPolyData* surface = nullptr;
  vtkActor* object = selectedActor(this->Window, &surface);
  if (!node || node->Object.Type == ObjectSpec::Kind::None)
  {
    this->Statistics->setText(QObject::tr("Select a surface, a volume or a point cloud first."));
    return false;
  }
  // A volume's actor shows its outer surface: use the data itself.
  vtkSmartPointer<vtkDataObject> input;
  try
  {
    vtkSmartPointer<vtkDataObject> raw = GeometryCache::data(node->Object, scene);
    if (vtkImageData::SafeDownCast(raw))
    {
      input = raw;
    }
  }
  catch (const Error& e)
  {
    this->Statistics->setText(QObject::tr("No octree: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  auto* image = vtkImageData::SafeDownCast(input);
  if (!input)
  {
    input = surface;
  }
  if (!input)
  {
    this->Statistics->setText(QObject::tr("Select a surface, a volume or a point cloud first."));
    return false;
  }
  vtkNew<vtkPxOctreeFilter> octree;
  octree->SetInputData(input);
  octree->SetMaxDepth(depth);
  octree->GenerateLeafBoxesOn();
  if (image)
  {
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    if (!this->ThresholdEdited && scalars)
    {
      double range[2];
      scalars->GetRange(range, 0);
      const QSignalBlocker block(this->Threshold);
      this->Threshold->setValue(0.5 * (range[0] + range[1]));
    }
    octree->SetThreshold(this->Threshold->value());
  }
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
  this->Actor->SetUserMatrix(matrixOf(object)); // the object's placement in the scene
  this->Actor->PickableOff();
  this->Window.view().renderer()->AddActor(this->Actor);
  this->Window.requestRender();

  const double black = octree->GetBlackVolume();
  const double partial = octree->GetPartialVolume();
  const bool cloud =
    !image && surface && surface->GetNumberOfPolys() == 0 && surface->GetNumberOfStrips() == 0;
  if (cloud)
  {
    this->Statistics->setText(QObject::tr("Point cloud: depth %1 (reached %2), %3 nodes\n"
                                          "Leaves: %4 empty, %5 occupied\n"
                                          "Occupied volume: %6")
                                .arg(depth)
                                .arg(octree->GetDepthReached())
                                .arg(octree->GetNumberOfNodes())
                                .arg(octree->GetNumberOfWhiteLeaves())
                                .arg(octree->GetNumberOfPartialLeaves())
                                .arg(partial, 0, 'g', 6));
    return true;
  }
  const QString kind =
    image ? QObject::tr("Volume (threshold %1): ").arg(octree->GetThreshold()) : QString();
  this->Statistics->setText(kind + QObject::tr("Depth %1 (reached %2), %3 nodes\n"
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

bool OctreePanel::setLevelOfDetail(bool on)
{
  vtkRenderer* renderer = this->Window.view().renderer();
  if (this->LodActor)
  {
    renderer->RemoveActor(this->LodActor);
    this->LodActor = nullptr;
    this->Lod = nullptr;
  }
  if (this->LodHidden)
  {
    this->LodHidden->SetVisibility(1);
    this->LodHidden = nullptr;
  }
  auto uncheck = [this]
  {
    const QSignalBlocker block(this->LodEnabled);
    this->LodEnabled->setChecked(false);
  };
  if (!on)
  {
    uncheck();
    this->LodStatus->clear();
    this->observeCamera(this->BspActor != nullptr);
    this->Window.requestRender();
    return true;
  }
  vtkPolyData* cloud = nullptr;
  vtkActor* actor = selectedActor(this->Window, &cloud);
  if (!cloud || cloud->GetNumberOfPoints() == 0 ||
      cloud->GetNumberOfPolys() + cloud->GetNumberOfStrips() > 0)
  {
    uncheck();
    this->LodStatus->setText(QObject::tr("Select a point cloud first."));
    return false;
  }
  this->Lod = vtkSmartPointer<vtkPxPointCloudLODFilter>::New();
  this->LodCamera = vtkSmartPointer<vtkCamera>::New();
  this->Lod->SetInputData(cloud);
  this->Lod->SetCamera(this->LodCamera);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(this->Lod->GetOutputPort());
  if (auto* own = vtkPolyDataMapper::SafeDownCast(actor->GetMapper()))
  {
    mapper->SetScalarVisibility(own->GetScalarVisibility());
    mapper->SetColorMode(own->GetColorMode());
    mapper->SetScalarMode(own->GetScalarMode());
    mapper->SetLookupTable(own->GetLookupTable());
    mapper->SetScalarRange(own->GetScalarRange());
  }
  this->LodActor = vtkSmartPointer<vtkActor>::New();
  this->LodActor->SetMapper(mapper);
  this->LodActor->GetProperty()->DeepCopy(actor->GetProperty());
  this->LodActor->SetUserMatrix(matrixOf(actor));
  this->LodActor->PickableOff();
  renderer->AddActor(this->LodActor);
  actor->SetVisibility(0);
  this->LodHidden = actor;
  {
    const QSignalBlocker block(this->LodEnabled);
    this->LodEnabled->setChecked(true);
  }
  this->observeCamera(true);
  this->followCamera();
  this->Window.requestRender();
  return true;
}

bool OctreePanel::showSplitPlanes(int levels)
{
  this->clearSplitPlanes();
  vtkPolyData* surface = nullptr;
  vtkActor* actor = selectedActor(this->Window, &surface);
  if (!surface || surface->GetNumberOfPolys() + surface->GetNumberOfStrips() == 0)
  {
    this->BspStatus->setText(QObject::tr("Select a surface first."));
    return false;
  }
  vtkNew<vtkPxBSPTree> tree;
  if (!tree->BuildTree(surface))
  {
    this->BspStatus->setText(
      QObject::tr("No BSP tree: %1").arg(QString::fromStdString(tree->GetErrorMessage())));
    return false;
  }
  const BSPTree& t = tree->GetTree();
  double b[6];
  surface->GetBounds(b);
  const double pad = 0.02 * std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-12 });
  for (int a = 0; a < 3; ++a)
  {
    b[2 * a] -= pad;
    b[2 * a + 1] += pad;
  }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> level;
  level->SetName("level");
  struct Item
  {
    std::int32_t Node;
    int Level;
    std::vector<Plane> Sides;
  };
  std::vector<Item> stack;
  if (!t.nodes().empty())
  {
    stack.push_back({ 0, 1, {} });
  }
  while (!stack.empty())
  {
    Item item = std::move(stack.back());
    stack.pop_back();
    const BSPTree::Node& n = t.nodes()[static_cast<std::size_t>(item.Node)];
    if (n.Cluster || n.Sorted)
    {
      continue; // cluster and power leaves have no split plane
    }
    std::vector<V3> poly = boxSection(b, n.Plane);
    for (const Plane& side : item.Sides)
    {
      poly = clip(poly, side);
    }
    if (poly.size() >= 3)
    {
      std::vector<vtkIdType> ids;
      for (const V3& p : poly)
      {
        ids.push_back(points->InsertNextPoint(p.data()));
      }
      polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      level->InsertNextValue(static_cast<unsigned char>(item.Level));
    }
    if (item.Level >= levels)
    {
      continue;
    }
    const Plane front = n.Plane;
    const Plane back{ -n.Plane[0], -n.Plane[1], -n.Plane[2], -n.Plane[3] };
    if (n.Front >= 0)
    {
      Item child{ n.Front, item.Level + 1, item.Sides };
      child.Sides.push_back(front);
      stack.push_back(std::move(child));
    }
    if (n.Back >= 0)
    {
      Item child{ n.Back, item.Level + 1, item.Sides };
      child.Sides.push_back(back);
      stack.push_back(std::move(child));
    }
  }
  vtkNew<vtkPolyData> planes;
  planes->SetPoints(points);
  planes->SetPolys(polys);
  planes->GetCellData()->SetScalars(level);
  vtkNew<vtkLookupTable> colours;
  colours->SetHueRange(0.0, 0.7);
  colours->SetTableRange(1, std::max(2, levels));
  colours->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(planes);
  mapper->SetScalarModeToUseCellData();
  mapper->SetLookupTable(colours);
  mapper->SetScalarRange(1, std::max(2, levels));
  mapper->SetColorModeToMapScalars();
  this->PlanesActor = vtkSmartPointer<vtkActor>::New();
  this->PlanesActor->SetMapper(mapper);
  this->PlanesActor->GetProperty()->SetOpacity(0.3);
  this->PlanesActor->GetProperty()->EdgeVisibilityOn();
  this->PlanesActor->GetProperty()->LightingOff();
  this->PlanesActor->SetUserMatrix(matrixOf(actor));
  this->PlanesActor->PickableOff();
  this->Window.view().renderer()->AddActor(this->PlanesActor);
  this->Window.requestRender();
  this->BspStatus->setText(
    QObject::tr("BSP tree: %1 nodes, depth %2, %3 fragments of %4 triangles (%5 split), %8 in "
                "convex clusters and %9 in power leaves; %6 planes shown (levels 1-%7)")
      .arg(tree->GetNumberOfNodes())
      .arg(tree->GetDepth())
      .arg(tree->GetNumberOfFragments())
      .arg(tree->GetNumberOfInputPolygons())
      .arg(tree->GetNumberOfSplitPolygons())
      .arg(planes->GetNumberOfCells())
      .arg(levels)
      .arg(tree->GetTree().numberOfClusterFragments())
      .arg(tree->GetTree().numberOfPowerFragments()));
  return true;
}

void OctreePanel::clearSplitPlanes()
{
  if (this->PlanesActor)
  {
    this->Window.view().renderer()->RemoveActor(this->PlanesActor);
    this->PlanesActor = nullptr;
    this->Window.requestRender();
  }
}

bool OctreePanel::setBspTranslucency(bool on)
{
  vtkRenderer* renderer = this->Window.view().renderer();
  if (this->BspActor)
  {
    renderer->RemoveActor(this->BspActor);
    this->BspActor = nullptr;
    this->Sorter = nullptr;
  }
  if (this->BspHidden)
  {
    this->BspHidden->SetVisibility(1);
    this->BspHidden = nullptr;
  }
  auto uncheck = [this]
  {
    const QSignalBlocker block(this->BspTranslucent);
    this->BspTranslucent->setChecked(false);
  };
  if (!on)
  {
    uncheck();
    this->observeCamera(this->LodActor != nullptr);
    this->Window.requestRender();
    return true;
  }
  vtkPolyData* surface = nullptr;
  vtkActor* actor = selectedActor(this->Window, &surface);
  if (!surface || surface->GetNumberOfPolys() + surface->GetNumberOfStrips() == 0)
  {
    uncheck();
    this->BspStatus->setText(QObject::tr("Select a surface first."));
    return false;
  }
  this->Sorter = vtkSmartPointer<vtkPxBSPDepthSortFilter>::New();
  this->Sorter->SetInputData(surface);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(this->Sorter->GetOutputPort());
  mapper->ScalarVisibilityOff();
  this->BspActor = vtkSmartPointer<vtkActor>::New();
  this->BspActor->SetMapper(mapper);
  this->BspActor->GetProperty()->DeepCopy(actor->GetProperty());
  if (this->BspActor->GetProperty()->GetOpacity() >= 1.0)
  {
    this->BspActor->GetProperty()->SetOpacity(0.5); // an opaque object is shown at 50 %
  }
  this->BspActor->GetProperty()->BackfaceCullingOff();
  // VTK 9.1 blends translucent actors order-independently (weighted OIT, an approximation);
  // drawn in the opaque pass with blending on (after the scene's actors, which were added
  // before it), the triangles composite in their back-to-front order instead.
  this->BspActor->ForceOpaqueOn();
  this->BspActor->SetUserMatrix(matrixOf(actor));
  this->BspActor->PickableOff();
  this->followCamera();
  this->Sorter->Update();
  if (!this->Sorter->GetTree()->GetErrorMessage().empty())
  {
    this->BspStatus->setText(
      QObject::tr("No BSP tree: %1")
        .arg(QString::fromStdString(this->Sorter->GetTree()->GetErrorMessage())));
    this->BspActor = nullptr;
    this->Sorter = nullptr;
    uncheck();
    return false;
  }
  renderer->AddActor(this->BspActor);
  actor->SetVisibility(0);
  this->BspHidden = actor;

  {
    const QSignalBlocker block(this->BspTranslucent);
    this->BspTranslucent->setChecked(true);
  }
  this->observeCamera(true);
  vtkPxBSPTree* tree = this->Sorter->GetTree();
  this->BspStatus->setText(QObject::tr("Translucent in back-to-front order: %1 fragments of %2 "
                                       "triangles, re-sorted as the camera moves")
                             .arg(tree->GetNumberOfFragments())
                             .arg(tree->GetNumberOfInputPolygons()));
  this->Window.requestRender();
  return true;
}

void OctreePanel::observeCamera(bool on)
{
  // The renderer is observed (its StartEvent precedes every frame's drawing); it is held here,
  // so the observer can be removed even while the main window is being destroyed.
  if (this->ObservedRenderer)
  {
    this->ObservedRenderer->RemoveObserver(this->ObserverTag);
    this->ObservedRenderer = nullptr;
  }
  if (!on)
  {
    return;
  }
  if (!this->CameraObserver)
  {
    this->CameraObserver = vtkSmartPointer<vtkCallbackCommand>::New();
    this->CameraObserver->SetClientData(this);
    this->CameraObserver->SetCallback(&OctreePanel::onCameraModified);
  }
  this->ObservedRenderer = this->Window.view().renderer();
  this->ObserverTag =
    this->ObservedRenderer->AddObserver(vtkCommand::StartEvent, this->CameraObserver);
}

void OctreePanel::onCameraModified(vtkObject*, unsigned long, void* client, void*)
{
  static_cast<OctreePanel*>(client)->followCamera();
}

void OctreePanel::followCamera()
{
  vtkRenderer* renderer = this->Window.view().renderer();
  vtkCamera* camera = renderer->GetActiveCamera();
  auto toLocal = [](vtkActor* actor, const double world[3], double local[3], double w)
  {
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(actor->GetUserMatrix(), inverse);
    const double in[4] = { world[0], world[1], world[2], w };
    double out[4];
    inverse->MultiplyPoint(in, out);
    for (int k = 0; k < 3; ++k)
    {
      local[k] = w != 0.0 && out[3] != 0.0 ? out[k] / out[3] : out[k];
    }
  };
  if (this->Lod && this->LodActor)
  {
    double position[3], focal[3], up[3], p[3], f[3], u[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    camera->GetViewUp(up);
    toLocal(this->LodActor, position, p, 1.0);
    toLocal(this->LodActor, focal, f, 1.0);
    toLocal(this->LodActor, up, u, 0.0);
    this->LodCamera->SetPosition(p);
    this->LodCamera->SetFocalPoint(f);
    this->LodCamera->SetViewUp(u);
    this->LodCamera->SetViewAngle(camera->GetViewAngle());
    this->LodCamera->SetClippingRange(camera->GetClippingRange());
    const int* size = renderer->GetSize();
    this->Lod->SetViewportSize(std::max(1, size[0]), std::max(1, size[1]));
    this->Lod->SetPixelThreshold(this->LodPixels->value());
    this->Lod->SetPointBudget(this->LodBudget->value());
    this->Lod->Update();
    vtkDataSet* input = vtkDataSet::SafeDownCast(this->Lod->GetInputDataObject(0, 0));
    this->LodStatus->setText(QObject::tr("%1 of %2 points drawn (octree depth %3)")
                               .arg(this->Lod->GetOutput()->GetNumberOfPoints())
                               .arg(input ? input->GetNumberOfPoints() : 0)
                               .arg(this->Lod->GetOctree() ? this->Lod->GetOctree()->depth() : 0));
  }
  if (this->Sorter && this->BspActor)
  {
    // The sorted surface is drawn in the opaque pass with blending: it must come after every
    // other opaque actor, also those added after it was switched on, or its depth hides them.
    vtkActorCollection* actors = renderer->GetActors();
    if (actors->GetLastActor() != this->BspActor.Get())
    {
      vtkSmartPointer<vtkActor> keep = this->BspActor;
      renderer->RemoveActor(keep);
      renderer->AddActor(keep);
    }
    double position[3], eye[3];
    camera->GetPosition(position);
    toLocal(this->BspActor, position, eye, 1.0);
    this->Sorter->SetEyePosition(eye);
  }
}
} // namespace gui
} // namespace parallax
