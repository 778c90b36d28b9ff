// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxCollisionPanel.h"

#include "pxBroadPhase.h"
#include "pxCollisionMesh.h"
#include "pxCollisionScene.h"
#include "pxCollisionSimulation.h"
#include "pxMainWindow.h"
#include "pxMeshFile.h"
#include "pxNarrowPhase.h"
#include "pxRenderView.h"
#include "pxReporter.h"
#include "pxSceneDocument.h"
#include "pxSceneRenderer.h"
#include "pxTimeOfImpact.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QWidget>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropPicker.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <set>

namespace parallax
{
namespace gui
{
namespace
{
bool sceneHasCollisionSection(const Scene& scene)
{
  const auto it = scene.Extensions.find("extensions");
  return it != scene.Extensions.end() && it->second.find("\"collision\"") != std::string::npos;
}
/** The matrix as a rigid pose when its 3x3 part is a rotation (orthonormal, det +1). */
bool rigidPose(vtkMatrix4x4* m, Pose& pose)
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      pose.R[static_cast<std::size_t>(3 * r + c)] = m->GetElement(r, c);
    }
    pose.T[static_cast<std::size_t>(r)] = m->GetElement(r, 3);
  }
  if (m->GetElement(3, 0) != 0.0 || m->GetElement(3, 1) != 0.0 || m->GetElement(3, 2) != 0.0 ||
      m->GetElement(3, 3) != 1.0)
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      double d = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        d += m->GetElement(a, k) * m->GetElement(b, k);
      }
      if (std::abs(d - (a == b ? 1.0 : 0.0)) > 1e-12)
      {
        return false;
      }
    }
  }
  return m->Determinant() > 0.0;
}

/** The world box of a mesh under a pose (its local box's corners, transformed). */
Aabb worldBounds(const CollisionMesh& mesh, const Pose& pose)
{
  const Aabb local = mesh.mesh().bounds();
  Aabb world;
  for (int corner = 0; corner < 8; ++corner)
  {
    world.add(pose.apply(std::array<double, 3>{ corner & 1 ? local.Max[0] : local.Min[0],
      corner & 2 ? local.Max[1] : local.Min[1],
      corner & 4 ? local.Max[2] : local.Min[2] }));
  }
  return world;
}
} // namespace

/**
 * An object's surface for detection: in its own coordinates (a rigid placement is its pose),
 * or baked in world coordinates when the placement is not rigid; rebuilt when the surface
 * changes (or such a placement does).
 */
struct CollisionPanel::Cached
{
  vtkPolyData* Data = nullptr;
  vtkMTimeType DataTime = 0;
  std::array<double, 16> Matrix{};
  std::shared_ptr<CollisionMesh> Mesh;
};

CollisionPanel::CollisionPanel(MainWindow& window)
  : QDockWidget(QObject::tr("Collision"), &window)
  , Window(window)
{
  this->setObjectName("CollisionPanel");
  auto* body = new QWidget(this);
  auto* form = new QFormLayout(body);
  this->Enabled = new QCheckBox(QObject::tr("Detect collisions"), body);
  this->Enabled->setObjectName("collisionEnabled");
  this->Method = new QComboBox(body);
  this->Method->setObjectName("collisionBroadPhase");
  for (BroadPhase method : allBroadPhases())
  {
    this->Method->addItem(QString::fromLatin1(broadPhaseName(method)));
  }
  this->Method->setCurrentText("grid");
  this->Budget = new QDoubleSpinBox(body);
  this->Budget->setObjectName("collisionBudget");
  this->Budget->setRange(0.0, 1000.0);
  this->Budget->setDecimals(2);
  this->Budget->setSuffix(" ms");
  this->Budget->setSpecialValueText(QObject::tr("none (exact)"));
  this->Statistics = new QLabel(QObject::tr("Off."), body);
  this->Statistics->setObjectName("collisionStatistics");
  this->Statistics->setWordWrap(true);
  form->addRow(this->Enabled);
  form->addRow(QObject::tr("Broad phase"), this->Method);
  form->addRow(QObject::tr("Budget"), this->Budget);
  form->addRow(this->Statistics);
  this->Drag = new QCheckBox(QObject::tr("Drag objects with the mouse"), body);
  this->Drag->setObjectName("collisionDrag");
  this->Drag->setToolTip(QObject::tr("Left drag on an object moves it; with detection on it "
                                     "stops at the first contact"));
  form->addRow(this->Drag);
  this->ViewWidget = window.view().widget();
  this->ViewWidget->installEventFilter(this);
  this->DemoObjects = new QSpinBox(body);
  this->DemoObjects->setObjectName("collisionDemoObjects");
  this->DemoObjects->setRange(2, 5000);
  this->DemoObjects->setValue(200);
  this->DemoButton = new QPushButton(QObject::tr("Run demo"), body);
  this->DemoButton->setObjectName("collisionDemoButton");
  this->DemoStatistics = new QLabel(body);
  this->DemoStatistics->setObjectName("collisionDemoStatistics");
  this->DemoStatistics->setWordWrap(true);
  this->KeepBudget = new QCheckBox(QObject::tr("Keep the budget"), body);
  this->KeepBudget->setObjectName("collisionKeepBudget");
  this->KeepBudget->setToolTip(
    QObject::tr("With a budget: a demo frame whose detection would overrun it advances less "
                "simulated time, so the frame rate holds and the motion slows down"));
  form->addRow(QObject::tr("Demo objects"), this->DemoObjects);
  form->addRow(this->KeepBudget);
  form->addRow(this->DemoButton);
  form->addRow(this->DemoStatistics);
  this->setWidget(body);
  // Edits that move an object into contact are taken back (after the edit has finished).
  QPointer<CollisionPanel> self(this);
  window.document().addListener(
    [self](const SceneChange& change)
    {
      if (self && change.What == SceneChange::Kind::Node && self->Enabled->isChecked() &&
          !self->Reverting)
      {
        const NodeId id = change.Id;
        QTimer::singleShot(0, self, [self, id] { self->nodeChanged(id); });
      }
    });
  this->DemoTimer = new QTimer(this);
  this->DemoTimer->setInterval(16);
  QObject::connect(this->DemoTimer, &QTimer::timeout, this, [this] { this->stepDemo(); });
  QObject::connect(this->DemoButton,
    &QPushButton::clicked,
    this,
    [this]
    {
      if (this->Demo)
      {
        this->stopDemo();
      }
      else if (!sceneHasCollisionSection(this->Window.document().scene()) ||
               !this->startSceneDemo())
      {
        this->startDemo(this->DemoObjects->value());
      }
    });
  QObject::connect(this->Enabled,
    &QCheckBox::toggled,
    this,
    [this](bool on)
    {
      if (on)
      {
        this->detect();
        this->Window.requestRender();
      }
      else
      {
        this->clear();
        this->Statistics->setText(QObject::tr("Off."));
        this->Window.requestRender();
      }
    });
  // Every rendered frame (a drag, an animation, an edit) re-runs detection while it is on;
  // the highlight is shown by one more frame, queued (this signal comes from inside a render).
  QObject::connect(&window,
    &MainWindow::frameRendered,
    this,
    [this]
    {
      if (!this->Enabled->isChecked())
      {
        return;
      }
      if (this->Busy)
      {
        this->Busy = false; // the frame that shows the highlight
        return;
      }
      this->detect();
      this->Busy = true;
      this->Window.requestRender();
    });
}

CollisionPanel::~CollisionPanel() = default;

void CollisionPanel::nodeChanged(NodeId id)
{
  const Node* node = this->Window.document().scene().find(id);
  vtkActor* actor = this->Window.sceneRenderer().actor(id);
  const auto last = this->LastFree.find(id);
  const bool known = last != this->LastFree.end();
  const TransformSpec previous = known ? last->second : TransformSpec{};
  if (!node || !actor || this->detect() == 0 || !this->CollidingActors.count(actor) || !known ||
      previous == node->Xform)
  {
    this->Window.requestRender();
    return;
  }
  // Into contact: back to the last placement where it touched nothing.
  this->Reverting = true;
  this->Window.document().setTransform(id, previous);
  this->Reverting = false;
  this->Window.reporter().info("collision: '" + node->Name + "' stopped at contact");
  this->detect();
  this->Window.requestRender();
}

void CollisionPanel::surfaces(std::vector<vtkActor*>& actors,
  std::vector<std::shared_ptr<CollisionMesh>>& meshes,
  std::vector<Pose>& poses)
{
  vtkActorCollection* all = this->Window.view().renderer()->GetActors();
  all->InitTraversal();
  std::set<vtkActor*> seen;
  while (vtkActor* actor = all->GetNextActor())
  {
    if (!actor->GetVisibility() || this->Window.sceneRenderer().nodeOf(actor) == NoNode)
    {
      continue;
    }
    auto* surface =
      actor->GetMapper() ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput()) : nullptr;
    if (!surface || surface->GetNumberOfPolys() + surface->GetNumberOfStrips() == 0)
    {
      continue;
    }
    seen.insert(actor);
    vtkMatrix4x4* m = actor->GetMatrix();
    Pose pose;
    const bool rigid = rigidPose(m, pose);
    // A rigid placement is the mesh's pose (a move changes only that); anything else is baked.
    std::array<double, 16> matrix{};
    if (!rigid)
    {
      std::copy(m->GetData(), m->GetData() + 16, matrix.begin());
    }
    auto& cached = this->Cache[actor];
    if (!cached || cached->Data != surface || cached->DataTime != surface->GetMTime() ||
        cached->Matrix != matrix)
    {
      cached = std::make_shared<Cached>();
      cached->Data = surface;
      cached->DataTime = surface->GetMTime();
      cached->Matrix = matrix;
      try
      {
        vtkNew<vtkTriangleFilter> triangles;
        triangles->SetInputData(surface);
        triangles->PassVertsOff();
        triangles->PassLinesOff();
        triangles->Update();
        TriangleMesh mesh = meshFromPolyData(triangles->GetOutput());
        if (!rigid)
        {
          for (auto& p : mesh.Points)
          {
            const double x[4] = { p[0], p[1], p[2], 1.0 };
            double y[4];
            m->MultiplyPoint(x, y);
            p = { y[0], y[1], y[2] };
          }
        }
        cached->Mesh = std::make_shared<CollisionMesh>(std::move(mesh), "object");
        ++this->MeshesBuilt;
      }
      catch (const std::exception&)
      {
        cached->Mesh.reset(); // not a usable surface (all degenerate, NaN, ...): left out
      }
    }
    if (cached->Mesh)
    {
      actors.push_back(actor);
      meshes.push_back(cached->Mesh);
      poses.push_back(rigid ? pose : Pose::identity());
    }
  }
  for (auto it = this->Cache.begin(); it != this->Cache.end();)
  {
    it = seen.count(it->first) ? std::next(it) : this->Cache.erase(it);
  }
}

bool CollisionPanel::worldPointAt(const QPoint& position,
  const std::array<double, 3>& depthOf,
  std::array<double, 3>& world) const
{
  vtkRenderer* renderer = this->Window.view().renderer();
  QWidget* widget = this->Window.view().widget();
  const double ratio = widget->devicePixelRatioF();
  const int* size = renderer->GetRenderWindow()->GetSize();
  if (!size || size[1] <= 0)
  {
    return false;
  }
  renderer->SetWorldPoint(depthOf[0], depthOf[1], depthOf[2], 1.0);
  renderer->WorldToDisplay();
  const double z = renderer->GetDisplayPoint()[2];
  renderer->SetDisplayPoint(position.x() * ratio, size[1] - 1 - position.y() * ratio, z);
  renderer->DisplayToWorld();
  const double* w = renderer->GetWorldPoint();
  if (w[3] == 0.0)
  {
    return false;
  }
  world = { w[0] / w[3], w[1] / w[3], w[2] / w[3] };
  return true;
}

double CollisionPanel::firstContact(vtkActor* moving, const RigidMotion& motion, const Aabb& swept)
{
  std::vector<vtkActor*> actors;
  std::vector<std::shared_ptr<CollisionMesh>> meshes;
  std::vector<Pose> poses;
  this->surfaces(actors, meshes, poses);
  const auto self = std::find(actors.begin(), actors.end(), moving);
  if (self == actors.end())
  {
    return 1.0;
  }
  const CollisionMesh& a = *meshes[static_cast<std::size_t>(self - actors.begin())];
  double fraction = 1.0;
  for (std::size_t k = 0; k < actors.size(); ++k)
  {
    if (actors[k] == moving || !swept.overlaps(worldBounds(*meshes[k], poses[k])))
    {
      continue;
    }
    const TimeOfImpact toi =
      timeOfImpact(a, motion, *meshes[k], RigidMotion::still(poses[k], meshes[k]->sphere().Center));
    if (toi.Hit && !(toi.S == 0.0 && toi.Distance == 0.0)) // an overlap may be left
    {
      fraction = std::min(fraction, toi.S);
    }
  }
  return fraction;
}

double CollisionPanel::dragBy(NodeId id, const std::array<double, 3>& d)
{
  const Node* node = this->Window.document().scene().find(id);
  vtkActor* moving = this->Window.sceneRenderer().actor(id);
  if (!node || !moving)
  {
    return 0.0;
  }
  double fraction = 1.0;
  if (this->Enabled->isChecked())
  {
    std::vector<vtkActor*> actors;
    std::vector<std::shared_ptr<CollisionMesh>> meshes;
    std::vector<Pose> poses;
    this->surfaces(actors, meshes, poses);
    const auto self = std::find(actors.begin(), actors.end(), moving);
    if (self != actors.end())
    {
      const std::size_t i = static_cast<std::size_t>(self - actors.begin());
      RigidMotion motion = RigidMotion::still(poses[i], meshes[i]->sphere().Center);
      motion.Displacement = d;
      Aabb swept = worldBounds(*meshes[i], poses[i]);
      Aabb end = swept;
      for (int k = 0; k < 3; ++k)
      {
        end.Min[k] += d[k];
        end.Max[k] += d[k];
      }
      swept.add(end);
      fraction = this->firstContact(moving, motion, swept);
    }
  }
  // The world displacement in the parent's frame (the node's translation lives there).
  std::array<double, 3> local = { fraction * d[0], fraction * d[1], fraction * d[2] };
  const Scene& scene = this->Window.document().scene();
  if (node->Parent != NoNode)
  {
    local = scene.worldTransform(node->Parent).inverse().applyDirection(local);
  }
  TransformSpec spec = node->Xform;
  if (spec.Matrix)
  {
    spec.Matrix = Transform::translation({ local[0], local[1], local[2] }) * *spec.Matrix;
  }
  else
  {
    for (int k = 0; k < 3; ++k)
    {
      spec.Translate[static_cast<std::size_t>(k)] += local[static_cast<std::size_t>(k)];
    }
  }
  if (fraction > 0.0)
  {
    this->Reverting = true; // a placement that is free by construction: no take-back
    this->Window.document().setTransform(id, spec);
    this->Reverting = false;
  }
  if (fraction < 1.0)
  {
    this->Window.reporter().info("collision: '" + node->Name + "' stopped at contact");
  }
  this->Window.requestRender();
  return fraction;
}

double CollisionPanel::rotateBy(NodeId id, const std::array<double, 3>& axis, double angle)
{
  const Node* node = this->Window.document().scene().find(id);
  vtkActor* moving = this->Window.sceneRenderer().actor(id);
  if (!node || !moving || angle == 0.0)
  {
    return 0.0;
  }
  std::vector<vtkActor*> actors;
  std::vector<std::shared_ptr<CollisionMesh>> meshes;
  std::vector<Pose> poses;
  this->surfaces(actors, meshes, poses);
  const auto self = std::find(actors.begin(), actors.end(), moving);
  if (self == actors.end())
  {
    return 0.0; // no surface to turn about
  }
  const std::size_t i = static_cast<std::size_t>(self - actors.begin());
  const BoundingSphere& sphere = meshes[i]->sphere();
  const auto centre = poses[i].apply(sphere.Center);
  double fraction = 1.0;
  if (this->Enabled->isChecked())
  {
    RigidMotion motion = RigidMotion::still(poses[i], sphere.Center);
    motion.Axis = axis;
    motion.Angle = std::abs(angle);
    if (angle < 0.0)
    {
      motion.Axis = { -axis[0], -axis[1], -axis[2] };
    }
    Aabb swept; // every turn about the centre stays in the bounding ball
    swept.add(centre);
    swept.inflate(sphere.Radius * (1.0 + 1e-9));
    fraction = this->firstContact(moving, motion, swept);
  }
  if (fraction > 0.0)
  {
    // world' = T(c) R T(-c) world; the node's local transform = parent^-1 world'.
    const Scene& scene = this->Window.document().scene();
    const Vec3 c{ centre[0], centre[1], centre[2] };
    const Transform turn = Transform::translation(c) *
                           Transform::rotation(fraction * angle * 180.0 / 3.14159265358979323846,
                             { axis[0], axis[1], axis[2] }) *
                           Transform::translation({ -c[0], -c[1], -c[2] });
    Transform world = turn * scene.worldTransform(id);
    if (node->Parent != NoNode)
    {
      world = scene.worldTransform(node->Parent).inverse() * world;
    }
    TransformSpec spec;
    spec.Matrix = world;
    this->Reverting = true;
    this->Window.document().setTransform(id, spec);
    this->Reverting = false;
  }
  if (fraction < 1.0)
  {
    this->Window.reporter().info("collision: '" + node->Name + "' stopped turning at contact");
  }
  this->Window.requestRender();
  return fraction;
}

bool CollisionPanel::eventFilter(QObject* watched, QEvent* event)
{
  const QEvent::Type type = event->type();
  if ((type != QEvent::MouseButtonPress && type != QEvent::MouseMove &&
        type != QEvent::MouseButtonRelease) ||
      !this->ViewWidget || watched != this->ViewWidget || !this->Drag->isChecked())
  {
    return QDockWidget::eventFilter(watched, event);
  }
  auto* mouse = dynamic_cast<QMouseEvent*>(event);
  if (!mouse)
  {
    return QDockWidget::eventFilter(watched, event);
  }
  const bool turnButton =
    mouse->button() == Qt::RightButton ||
    (mouse->button() == Qt::LeftButton && (mouse->modifiers() & Qt::ShiftModifier));
  if (event->type() == QEvent::MouseButtonPress &&
      (mouse->button() == Qt::LeftButton || turnButton))
  {
    vtkRenderer* renderer = this->Window.view().renderer();
    const double ratio = this->Window.view().widget()->devicePixelRatioF();
    const int* size = renderer->GetRenderWindow()->GetSize();
    vtkNew<vtkPropPicker> picker;
    if (!size || !picker->Pick(
                   mouse->pos().x() * ratio, size[1] - 1 - mouse->pos().y() * ratio, 0.0, renderer))
    {
      return QDockWidget::eventFilter(watched, event);
    }
    const NodeId id = this->Window.sceneRenderer().nodeOf(picker->GetViewProp());
    if (id == NoNode)
    {
      return QDockWidget::eventFilter(watched, event);
    }
    const double* p = picker->GetPickPosition();
    this->Dragging.Node = id;
    this->Dragging.Start = { p[0], p[1], p[2] };
    this->Dragging.Applied = { 0, 0, 0 };
    this->Dragging.Rotate = turnButton;
    this->Dragging.Button = mouse->button();
    this->Dragging.Last = mouse->pos();
    return true; // the camera does not turn
  }
  if (this->Dragging.Node == NoNode)
  {
    return QDockWidget::eventFilter(watched, event);
  }
  if (event->type() == QEvent::MouseMove && this->Dragging.Rotate)
  {
    // About the view direction through the object's centre, 0.01 rad per pixel.
    const int dx = mouse->pos().x() - this->Dragging.Last.x();
    this->Dragging.Last = mouse->pos();
    double direction[3];
    this->Window.view().renderer()->GetActiveCamera()->GetDirectionOfProjection(direction);
    this->rotateBy(this->Dragging.Node, { direction[0], direction[1], direction[2] }, 0.01 * dx);
    return true;
  }
  if (event->type() == QEvent::MouseMove)
  {
    std::array<double, 3> target;
    if (this->worldPointAt(mouse->pos(), this->Dragging.Start, target))
    {
      std::array<double, 3> d;
      for (std::size_t k = 0; k < 3; ++k)
      {
        d[k] = target[k] - this->Dragging.Start[k] - this->Dragging.Applied[k];
      }
      const double f = this->dragBy(this->Dragging.Node, d);
      for (std::size_t k = 0; k < 3; ++k)
      {
        this->Dragging.Applied[k] += f * d[k];
      }
    }
    return true;
  }
  if (event->type() == QEvent::MouseButtonRelease && mouse->button() == this->Dragging.Button)
  {
    this->Dragging = DragState{};
    return true;
  }
  return QDockWidget::eventFilter(watched, event);
}

vtkActor* CollisionPanel::demoActor() const
{
  return this->DemoActor;
}

void CollisionPanel::startDemo(int objects)
{
  this->stopDemo();
  SimulationOptions options;
  options.Objects = objects;
  options.Method = parseBroadPhase(this->Method->currentText().toStdString());
  options.BudgetMs = this->Budget->value();
  options.KeepBudget = this->KeepBudget->isChecked();
  this->showDemo(std::make_unique<CollisionSimulation>(options), true);
}

bool CollisionPanel::startSceneDemo()
{
  this->stopDemo();
  CollisionScene scene;
  try
  {
    scene = CollisionScene::fromScene(this->Window.document().scene(), "scene");
  }
  catch (const std::exception& e)
  {
    this->Window.reporter().error(std::string("collision: ") + e.what());
    return false;
  }
  SimulationOptions options = scene.Options;
  options.Method = parseBroadPhase(this->Method->currentText().toStdString());
  options.BudgetMs = this->Budget->value();
  options.KeepBudget = this->KeepBudget->isChecked();
  // The scene's own actors hide while its bodies move (the document is not changed).
  for (NodeId id : this->Window.document().scene().depthFirst())
  {
    if (vtkActor* actor = this->Window.sceneRenderer().actor(id))
    {
      if (actor->GetVisibility())
      {
        actor->VisibilityOff();
        this->Hidden.push_back(actor);
      }
    }
  }
  this->showDemo(std::make_unique<CollisionSimulation>(scene.Bodies, scene.World, options), false);
  return true;
}

void CollisionPanel::showDemo(std::unique_ptr<CollisionSimulation> simulation, bool resetCamera)
{
  this->Demo = std::move(simulation);
  this->DemoActor = vtkSmartPointer<vtkActor>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  this->DemoActor->SetMapper(mapper);
  this->DemoActor->PickableOff();
  this->Window.view().renderer()->AddActor(this->DemoActor);
  this->stepDemo();
  if (resetCamera)
  {
    this->Window.view().renderer()->ResetCamera();
  }
  this->DemoButton->setText(QObject::tr("Stop demo"));
  this->DemoTimer->start();
}

void CollisionPanel::stopDemo()
{
  this->DemoTimer->stop();
  if (this->DemoActor)
  {
    this->Window.view().renderer()->RemoveActor(this->DemoActor);
    this->DemoActor = nullptr;
  }
  this->Demo.reset();
  for (vtkActor* actor : this->Hidden)
  {
    actor->VisibilityOn();
  }
  this->Hidden.clear();
  this->DemoButton->setText(QObject::tr("Run demo"));
  this->Window.requestRender();
}

bool CollisionPanel::stepDemo()
{
  if (!this->Demo || !this->DemoActor)
  {
    return false;
  }
  const FrameStats stats = this->Demo->frame();
  // All bodies as one surface, colliding ones red.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("Colours");
  std::size_t colliding = 0;
  for (const RigidBody& body : this->Demo->bodies())
  {
    const vtkIdType offset = points->GetNumberOfPoints();
    for (const auto& p : body.Mesh->mesh().Points)
    {
      points->InsertNextPoint(body.Where.apply(p).data());
    }
    const unsigned char red[3] = { 230, 40, 40 };
    const unsigned char grey[3] = { 170, 175, 185 };
    colliding += body.Colliding ? 1 : 0;
    for (const auto& t : body.Mesh->mesh().Triangles)
    {
      const vtkIdType ids[3] = { offset + t[0], offset + t[1], offset + t[2] };
      cells->InsertNextCell(3, ids);
      colours->InsertNextTypedTuple(body.Colliding ? red : grey);
    }
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(cells);
  surface->GetCellData()->SetScalars(colours);
  vtkPolyDataMapper::SafeDownCast(this->DemoActor->GetMapper())->SetInputData(surface);
  this->DemoStatistics->setText(
    QObject::tr("Demo: %1 objects, %2 ms per frame (detection %3 ms, motion %4 ms), %5 "
                "detection steps, %6 pairs tested, %7 collisions (%8 maybe), %9 objects in "
                "contact; simulated time %10 % of real time")
      .arg(this->Demo->bodies().size())
      .arg(stats.Milliseconds, 0, 'f', 2)
      .arg(stats.detectionMilliseconds(), 0, 'f', 2)
      .arg(stats.MotionMilliseconds, 0, 'f', 2)
      .arg(stats.DetectionSteps)
      .arg(stats.PairsTested)
      .arg(stats.Collisions)
      .arg(stats.Maybe)
      .arg(colliding)
      .arg(stats.FrameSeconds > 0.0 ? 100.0 * stats.SimulatedSeconds / stats.FrameSeconds : 100.0,
        0,
        'f',
        0));
  this->Window.requestRender();
  return true;
}

void CollisionPanel::clear()
{
  for (const auto& actor : this->Highlights)
  {
    this->Window.view().renderer()->RemoveActor(actor);
  }
  this->Highlights.clear();
}

int CollisionPanel::detect()
{
  const auto start = std::chrono::steady_clock::now();
  this->clear();
  std::vector<vtkActor*> actors;
  std::vector<std::shared_ptr<CollisionMesh>> meshes;
  std::vector<Pose> poses;
  this->surfaces(actors, meshes, poses);
  // Broad phase over the world boxes, then the narrow phase per candidate pair.
  std::vector<Aabb> boxes;
  for (std::size_t k = 0; k < meshes.size(); ++k)
  {
    boxes.push_back(worldBounds(*meshes[k], poses[k]));
  }
  const BroadPhase method = parseBroadPhase(this->Method->currentText().toStdString());
  const auto candidates = findOverlappingPairs(boxes, method);
  const double budget = this->Budget->value();
  const auto deadline = budget > 0.0
                          ? start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double, std::milli>(budget))
                          : std::chrono::steady_clock::time_point::max();
  std::map<std::size_t, std::set<int>> hitTriangles;
  int colliding = 0;
  int maybe = 0;
  for (const auto& [i, j] : candidates)
  {
    const CollisionMesh& a = *meshes[static_cast<std::size_t>(i)];
    const CollisionMesh& b = *meshes[static_cast<std::size_t>(j)];
    if (budget > 0.0)
    {
      RefinementBudget limit;
      limit.Deadline = deadline;
      const InterruptibleResult r = collideInterruptible(
        a, poses[static_cast<std::size_t>(i)], b, poses[static_cast<std::size_t>(j)], limit);
      if (r.Result == Answer::No)
      {
        continue;
      }
      if (r.Result == Answer::Maybe)
      {
        ++maybe;
        ++colliding;
        hitTriangles[static_cast<std::size_t>(i)];
        hitTriangles[static_cast<std::size_t>(j)];
        continue;
      }
    }
    const MeshContact c =
      collide(a, poses[static_cast<std::size_t>(i)], b, poses[static_cast<std::size_t>(j)]);
    if (!c.Collide)
    {
      continue;
    }
    ++colliding;
    auto& ta = hitTriangles[static_cast<std::size_t>(i)];
    auto& tb = hitTriangles[static_cast<std::size_t>(j)];
    for (const auto& pair : c.TrianglePairs)
    {
      ta.insert(pair.first);
      tb.insert(pair.second);
    }
  }
  this->CollidingActors.clear();
  for (const auto& entry : hitTriangles)
  {
    this->CollidingActors.insert(actors[entry.first]);
  }
  for (vtkActor* actor : actors)
  {
    const NodeId id = this->Window.sceneRenderer().nodeOf(actor);
    const Node* node = this->Window.document().scene().find(id);
    if (node && !this->CollidingActors.count(actor))
    {
      this->LastFree[id] = node->Xform;
    }
  }
  // Highlights: the intersecting triangles in red (the whole object when contained or maybe).
  for (const auto& [index, triangles] : hitTriangles)
  {
    const TriangleMesh& mesh = meshes[index]->mesh();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const auto& p : mesh.Points)
    {
      points->InsertNextPoint(poses[index].apply(p).data());
    }
    vtkNew<vtkCellArray> cells;
    auto add = [&cells, &mesh](int t)
    {
      const auto& tri = mesh.Triangles[static_cast<std::size_t>(t)];
      const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
      cells->InsertNextCell(3, ids);
    };
    if (triangles.empty())
    {
      for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
      {
        add(static_cast<int>(t));
      }
    }
    for (int t : triangles)
    {
      add(t);
    }
    vtkNew<vtkPolyData> overlay;
    overlay->SetPoints(points);
    overlay->SetPolys(cells);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(overlay);
    mapper->SetResolveCoincidentTopologyToPolygonOffset();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1.0, 0.1, 0.1);
    actor->GetProperty()->SetLighting(false);
    actor->PickableOff();
    this->Window.view().renderer()->AddActor(actor);
    this->Highlights.push_back(actor);
  }
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  this->Statistics->setText(
    QObject::tr("Broad phase %1: %2 objects, %3 pairs tested, %4 colliding (%5 maybe), "
                "%6 ms per frame%7")
      .arg(this->Method->currentText())
      .arg(meshes.size())
      .arg(candidates.size())
      .arg(colliding)
      .arg(maybe)
      .arg(ms, 0, 'f', 2)
      .arg(budget > 0.0 ? QObject::tr(", budget %1 ms").arg(budget) : QString()));
  return colliding;
}
} // namespace gui
} // namespace parallax
