// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxShadingPanel.h"

#include "pxClipPlaneDragger.h"
#include "pxExtensionEditCommand.h"
#include "pxGpuShading.h"
#include "pxGuiReporter.h"
#include "pxMainWindow.h"
#include "pxRenderView.h"
#include "pxScene.h"
#include "pxSceneDocument.h"
#include "pxSceneRenderer.h"
#include "pxSceneShading.h"
#include "pxShadingSettings.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkLightCollection.h>
#include <vtkLightKit.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <iterator>
#include <memory>
#include <set>

namespace parallax
{
namespace gui
{
namespace
{
enum Column
{
  EnabledColumn = 0,
  NxColumn = 1,
  NyColumn = 2,
  NzColumn = 3,
  DColumn = 4,
  FlipColumn = 5,
  RemoveColumn = 6,
  DragColumn = 7
};
} // namespace

ShadingPanel::ShadingPanel(MainWindow& window)
  : QDockWidget(tr("Shading"), &window)
  , Window(window)
  , Dragger(std::make_unique<ClipPlaneDragger>())
{
  this->setObjectName("ShadingPanel");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* form = new QFormLayout;
  this->Highlight = new QComboBox(body);
  this->Highlight->setObjectName("HighlightCombo");
  this->Highlight->addItem(tr("Phong: (R.V)^n"), "phong");
  this->Highlight->addItem(tr("Blinn: (N.H)^n"), "blinn");
  this->Highlight->setToolTip(
    tr("The specular term of the reflection model (lecture III.1), for every object"));
  form->addRow(tr("Highlight"), this->Highlight);
  layout->addLayout(form);
  layout->addWidget(new QLabel(tr("Clipping planes (kept: n . x + d >= 0, world units)"), body));
  auto* targetRow = new QFormLayout;
  this->Target = new QComboBox(body);
  this->Target->setObjectName("ClipPlaneTargetCombo");
  this->Target->setToolTip(tr("Planes that cut every object, or only the chosen one"));
  targetRow->addRow(tr("Planes of"), this->Target);
  layout->addLayout(targetRow);
  this->Planes = new QTableWidget(0, 8, body);
  this->Planes->setObjectName("ClipPlaneTable");
  this->Planes->setHorizontalHeaderLabels({ tr("On"), "nx", "ny", "nz", "d", "", "", "" });
  this->Planes->verticalHeader()->hide();
  this->Planes->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(this->Planes, 1);
  auto* buttons = new QHBoxLayout;
  this->Add = new QPushButton(tr("Add plane"), body);
  this->Add->setObjectName("AddClipPlaneButton");
  this->Add->setToolTip(tr("A plane through the centre of the scene, normal +x"));
  buttons->addWidget(this->Add);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  this->Status = new QLabel(body);
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);
  this->setWidget(body);

  connect(this->Highlight,
    QOverload<int>::of(&QComboBox::activated),
    this,
    [this](int)
    {
      ShadingSettings s = this->current();
      PhongReflection::Highlight h = PhongReflection::Highlight::ReflectionVector;
      ShadingSettings::parseHighlight(this->Highlight->currentData().toString().toStdString(), h);
      if (h == PhongReflection::Highlight::ReflectionVector)
      {
        s.Highlight.reset();
      }
      else
      {
        s.Highlight = h;
      }
      ++this->Gesture;
      this->store(s, "Change highlight term");
    });
  connect(this->Target,
    QOverload<int>::of(&QComboBox::activated),
    this,
    [this](int)
    {
      this->setDragged(-1);
      this->refresh();
    });
  this->Dragger->setCallback(
    [this](const ClipPlane& p, bool finished) { this->draggedTo(p, finished); });
  connect(this->Add,
    &QPushButton::clicked,
    this,
    [this]
    {
      double b[6];
      this->Window.sceneRenderer().visibleBounds(b);
      const double cx = b[0] <= b[1] ? 0.5 * (b[0] + b[1]) : 0.0;
      this->addPlane(1, 0, 0, -cx);
    });
  this->ListenerHandle = window.document().addListener(
    [this](const SceneChange&)
    {
      this->refresh();
      this->applyToView();
    });
  this->refresh();
}

ShadingPanel::~ShadingPanel()
{
  this->Window.document().removeListener(this->ListenerHandle);
}

std::string ShadingPanel::target() const
{
  return this->Target->currentData().toString().toStdString();
}

bool ShadingPanel::setTarget(const std::string& name)
{
  this->refreshTargets();
  const int i = this->Target->findData(QString::fromStdString(name));
  if (i < 0)
  {
    return false;
  }
  this->setDragged(-1);
  this->Target->setCurrentIndex(i);
  this->refresh();
  return true;
}

std::vector<ClipPlane>& ShadingPanel::planesOf(ShadingSettings& s) const
{
  const std::string name = this->target();
  return name.empty() ? s.ClipPlanes : s.Objects[name].ClipPlanes;
}

int ShadingPanel::room(const ShadingSettings& s) const
{
  const std::string name = this->target();
  std::size_t used = s.ClipPlanes.size();
  if (!name.empty())
  {
    const ShadingSettings::Object* o = s.object(name);
    used += o ? o->ClipPlanes.size() : 0;
  }
  else
  {
    for (const auto& [key, o] : s.Objects)
    {
      used = std::max(used, s.ClipPlanes.size() + o.ClipPlanes.size());
    }
  }
  return ShadingSettings::MaxClipPlanes - static_cast<int>(used);
}

bool ShadingPanel::setDragged(int row)
{
  if (row < 0)
  {
    this->DraggedRow = -1;
    this->Dragger->hide();
    this->Dragging = false;
  }
  else
  {
    ShadingSettings s = this->current();
    const std::vector<ClipPlane>& planes = this->planesOf(s);
    if (row >= static_cast<int>(planes.size()))
    {
      return false;
    }
    double b[6];
    this->Window.sceneRenderer().visibleBounds(b);
    this->Dragger->show(this->Window.view().interactor(),
      this->Window.view().renderer(),
      b,
      planes[static_cast<std::size_t>(row)]);
    this->DraggedRow = row;
  }
  for (int r = 0; r < this->Planes->rowCount(); ++r)
  {
    if (auto* drag = qobject_cast<QPushButton*>(this->Planes->cellWidget(r, DragColumn)))
    {
      const QSignalBlocker block(drag);
      drag->setChecked(r == this->DraggedRow);
    }
  }
  this->Window.requestRender();
  return true;
}

void ShadingPanel::draggedTo(const ClipPlane& plane, bool finished)
{
  ShadingSettings s = this->current();
  std::vector<ClipPlane>& planes = this->planesOf(s);
  if (this->DraggedRow < 0 || this->DraggedRow >= static_cast<int>(planes.size()))
  {
    return;
  }
  if (!this->Dragging)
  {
    ++this->Gesture; // one undo step per drag
    this->LastKey = -1;
    this->Dragging = true;
  }
  planes[static_cast<std::size_t>(this->DraggedRow)] = plane;
  this->store(s, "Drag clipping plane");
  if (finished)
  {
    this->Dragging = false;
  }
}

ShadingSettings ShadingPanel::current() const
{
  try
  {
    return ShadingSettings::fromScene(this->Window.document().scene(), "scene");
  }
  catch (const std::exception&)
  {
    return {};
  }
}

bool ShadingPanel::store(ShadingSettings settings, const std::string& what)
{
  // An object entry without planes and coefficients is no entry.
  for (auto it = settings.Objects.begin(); it != settings.Objects.end();)
  {
    it = it->second.empty() ? settings.Objects.erase(it) : std::next(it);
  }
  const Scene& scene = this->Window.document().scene();
  const std::optional<std::string> section = settings.extensionsSection(scene);
  const auto it = scene.Extensions.find("extensions");
  const std::optional<std::string> before =
    it == scene.Extensions.end() ? std::nullopt : std::optional<std::string>(it->second);
  if (section == before)
  {
    return false;
  }
  this->Window.document().execute(std::make_unique<ExtensionEditCommand>(
    ExtensionEditCommand::Sections{ { "extensions", section } }, what, this->Gesture));
  return true;
}

bool ShadingPanel::addPlane(double nx, double ny, double nz, double d)
{
  ShadingSettings s = this->current();
  if (this->room(s) <= 0)
  {
    this->Status->setText(tr("At most %1 clipping planes for an object, the scene's included.")
                            .arg(ShadingSettings::MaxClipPlanes));
    return false;
  }
  ClipPlane p;
  p.Normal = { nx, ny, nz };
  p.D = d;
  this->planesOf(s).push_back(p);
  ++this->Gesture;
  this->LastKey = -1;
  return this->store(s, "Add clipping plane");
}

void ShadingPanel::removePlane(int row)
{
  ShadingSettings s = this->current();
  std::vector<ClipPlane>& planes = this->planesOf(s);
  if (row < 0 || row >= static_cast<int>(planes.size()))
  {
    return;
  }
  planes.erase(planes.begin() + row);
  ++this->Gesture;
  this->store(s, "Remove clipping plane");
}

void ShadingPanel::flipPlane(int row)
{
  ShadingSettings s = this->current();
  std::vector<ClipPlane>& planes = this->planesOf(s);
  if (row < 0 || row >= static_cast<int>(planes.size()))
  {
    return;
  }
  planes[static_cast<std::size_t>(row)] = planes[static_cast<std::size_t>(row)].flipped();
  ++this->Gesture;
  this->store(s, "Flip clipping plane");
}

void ShadingPanel::setPlaneEnabled(int row, bool on)
{
  ShadingSettings s = this->current();
  std::vector<ClipPlane>& planes = this->planesOf(s);
  if (row < 0 || row >= static_cast<int>(planes.size()))
  {
    return;
  }
  planes[static_cast<std::size_t>(row)].Enabled = on;
  ++this->Gesture;
  this->store(s, on ? "Enable clipping plane" : "Disable clipping plane");
}

void ShadingPanel::setPlaneValue(int row, int column, double value)
{
  ShadingSettings s = this->current();
  std::vector<ClipPlane>& planes = this->planesOf(s);
  if (row < 0 || row >= static_cast<int>(planes.size()))
  {
    return;
  }
  ClipPlane& p = planes[static_cast<std::size_t>(row)];
  if (column == DColumn)
  {
    p.D = value;
  }
  else if (column >= NxColumn && column <= NzColumn)
  {
    p.Normal[static_cast<std::size_t>(column - NxColumn)] = value;
    if (p.Normal[0] == 0 && p.Normal[1] == 0 && p.Normal[2] == 0)
    {
      this->Status->setText(tr("A plane needs a normal that is not zero."));
      this->refresh();
      return;
    }
  }
  // One undo step per spin-box gesture (same row and column in a row).
  const int key = row * 8 + column;
  if (key != this->LastKey)
  {
    ++this->Gesture;
    this->LastKey = key;
  }
  this->store(s, "Move clipping plane");
}

void ShadingPanel::refresh()
{
  if (this->Refreshing)
  {
    return;
  }
  this->Refreshing = true;
  ShadingSettings s;
  try
  {
    s = ShadingSettings::fromScene(this->Window.document().scene(), "scene");
    this->Status->clear();
  }
  catch (const std::exception& e)
  {
    this->Status->setText(QString::fromStdString(e.what()));
  }
  this->Highlight->setCurrentIndex(s.highlight() == PhongReflection::Highlight::HalfVector ? 1 : 0);
  this->refreshTargets();
  const std::vector<ClipPlane>& planes = this->planesOf(s);
  const int rows = static_cast<int>(planes.size());
  // Rebuild the rows only when their number changes (keeps a spin box being edited alive).
  if (this->Planes->rowCount() != rows)
  {
    this->Planes->setRowCount(rows);
    for (int r = 0; r < rows; ++r)
    {
      auto* on = new QCheckBox(this->Planes);
      connect(on, &QCheckBox::toggled, this, [this, r](bool v) { this->setPlaneEnabled(r, v); });
      this->Planes->setCellWidget(r, EnabledColumn, on);
      for (int c = NxColumn; c <= DColumn; ++c)
      {
        auto* box = new QDoubleSpinBox(this->Planes);
        box->setRange(-1e6, 1e6);
        box->setDecimals(3);
        box->setSingleStep(c == DColumn ? 0.05 : 0.1);
        box->setKeyboardTracking(false);
        connect(box,
          QOverload<double>::of(&QDoubleSpinBox::valueChanged),
          this,
          [this, r, c](double v) { this->setPlaneValue(r, c, v); });
        this->Planes->setCellWidget(r, c, box);
      }
      auto* flip = new QPushButton(tr("Flip"), this->Planes);
      connect(flip, &QPushButton::clicked, this, [this, r] { this->flipPlane(r); });
      this->Planes->setCellWidget(r, FlipColumn, flip);
      auto* remove = new QPushButton(tr("Remove"), this->Planes);
      connect(remove, &QPushButton::clicked, this, [this, r] { this->removePlane(r); });
      this->Planes->setCellWidget(r, RemoveColumn, remove);
      auto* drag = new QPushButton(tr("Drag"), this->Planes);
      drag->setCheckable(true);
      drag->setToolTip(tr("Move and turn this plane with the mouse in the 3D view"));
      connect(drag,
        &QPushButton::toggled,
        this,
        [this, r](bool checked) { this->setDragged(checked ? r : -1); });
      this->Planes->setCellWidget(r, DragColumn, drag);
    }
  }
  for (int r = 0; r < rows; ++r)
  {
    const ClipPlane& p = planes[static_cast<std::size_t>(r)];
    auto* on = qobject_cast<QCheckBox*>(this->Planes->cellWidget(r, EnabledColumn));
    const QSignalBlocker block(on);
    on->setChecked(p.Enabled);
    const double values[4] = { p.Normal[0], p.Normal[1], p.Normal[2], p.D };
    for (int c = NxColumn; c <= DColumn; ++c)
    {
      auto* box = qobject_cast<QDoubleSpinBox*>(this->Planes->cellWidget(r, c));
      const QSignalBlocker blockBox(box);
      box->setValue(values[c - NxColumn]);
    }
  }
  this->Add->setEnabled(this->room(s) > 0);
  // The widget follows edits made elsewhere (spin boxes, undo); it goes with its row.
  if (this->DraggedRow >= rows)
  {
    this->setDragged(-1);
  }
  else if (this->DraggedRow >= 0 && !this->Dragging)
  {
    this->Dragger->setPlane(planes[static_cast<std::size_t>(this->DraggedRow)]);
  }
  this->Refreshing = false;
}

void ShadingPanel::refreshTargets()
{
  const QString chosen = this->Target->currentData().toString();
  const QSignalBlocker block(this->Target);
  this->Target->clear();
  this->Target->addItem(tr("Whole scene"), QString());
  const Scene& scene = this->Window.document().scene();
  std::set<std::string> names;
  for (NodeId id : scene.depthFirst())
  {
    const Node& node = scene.at(id);
    if (node.Object.Type != ObjectSpec::Kind::None && names.insert(node.Name).second)
    {
      this->Target->addItem(QString::fromStdString(node.Name), QString::fromStdString(node.Name));
    }
  }
  // A renamed or deleted object: back to the whole scene.
  this->Target->setCurrentIndex(std::max(0, this->Target->findData(chosen)));
}

void ShadingPanel::applyToView()
{
  ShadingSettings s;
  try
  {
    s = ShadingSettings::fromScene(this->Window.document().scene(), "scene");
  }
  catch (const std::exception&)
  {
    return; // the status line says why
  }
  vtkRenderer* renderer = this->Window.view().renderer();
  if (!renderer)
  {
    return;
  }
  if (s.empty() && !this->Applied)
  {
    return; // VTK's look, untouched
  }
  const Scene& scene = this->Window.document().scene();
  if (this->LightsReplaced && s.Lights.empty())
  {
    // Back to the view's light kit.
    renderer->RemoveAllLights();
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(renderer);
  }
  if (s.empty())
  {
    // Back to VTK's look exactly: no planes, no replacements, the material as SceneRenderer
    // sets it (its highlight colour is the object's colour, not white).
    SceneRenderer& staged = this->Window.sceneRenderer();
    for (NodeId id : scene.depthFirst())
    {
      if (vtkActor* actor = staged.actor(id))
      {
        applyClipPlanes(actor, {});
        applyShadingModel(actor, ShadingModel::Phong);
        staged.updateNode(scene, id);
      }
    }
  }
  else
  {
    applySceneShading(renderer, this->Window.sceneRenderer(), scene, s, ShadingModel::Phong);
  }
  this->Applied = !s.empty();
  this->LightsReplaced = !s.Lights.empty();
  this->Window.requestRender();
}
} // namespace gui
} // namespace parallax
