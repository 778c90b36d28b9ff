// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSceneRenderer.h"

#include "pxError.h"
#include "pxGeometryCache.h"
#include "pxReporter.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkLightCollection.h>
#include <vtkLightKit.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace
{
SceneRenderer::NodeDecorator& nodeDecorator()
{
  static SceneRenderer::NodeDecorator decorator;
  return decorator;
}
} // namespace

void SceneRenderer::setNodeDecorator(NodeDecorator decorator)
{
  nodeDecorator() = std::move(decorator);
}

std::vector<vtkProp*> SceneRenderer::decorations(NodeId id) const
{
  std::vector<vtkProp*> props;
  auto it = this->Decorations.find(id);
  if (it != this->Decorations.end())
  {
    for (const auto& prop : it->second)
    {
      props.push_back(prop);
    }
  }
  return props;
}

void SceneRenderer::removeDecorations(NodeId id)
{
  auto it = this->Decorations.find(id);
  if (it == this->Decorations.end())
  {
    return;
  }
  for (const auto& prop : it->second)
  {
    this->Renderer->RemoveViewProp(prop);
  }
  this->Decorations.erase(it);
}

bool parseCameraPreset(const std::string& text, CameraPreset& out)
{
  static const std::pair<const char*, CameraPreset> names[] = { { "default",
                                                                  CameraPreset::Default },
    { "front", CameraPreset::Front },
    { "back", CameraPreset::Back },
    { "left", CameraPreset::Left },
    { "right", CameraPreset::Right },
    { "top", CameraPreset::Top },
    { "bottom", CameraPreset::Bottom },
    { "iso", CameraPreset::Isometric },
    { "isometric", CameraPreset::Isometric } };
  for (const auto& [name, preset] : names)
  {
    if (text == name)
    {
      out = preset;
      return true;
    }
  }
  return false;
}

SceneRenderer::SceneRenderer(vtkRenderer* renderer, GeometryCache& cache, Reporter* reporter)
  : Renderer(renderer)
  , Cache(cache)
  , Target(reporter)
{
  // A key/fill/back/head light kit (as in ParaView) instead of VTK's single headlight, so
  // surfaces seen at grazing angles (floors, the tops of objects) are not left dark.
  if (renderer->GetLights()->GetNumberOfItems() == 0)
  {
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(renderer);
  }
}

SceneRenderer::~SceneRenderer()
{
  for (auto& [id, actor] : this->Actors)
  {
    this->Renderer->RemoveActor(actor);
  }
  while (!this->Decorations.empty())
  {
    this->removeDecorations(this->Decorations.begin()->first);
  }
}

vtkSmartPointer<vtkActor> SceneRenderer::makeActor(const Scene& scene, const Node& node)
{
  vtkSmartPointer<vtkPolyData> poly = this->Cache.object(node.Object, scene, this->Target);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

void SceneRenderer::applyNode(const Scene& scene, const Node& node, vtkActor* actor)
{
  // The previous decorations go after the decorator ran: a prop it returns again (a volume
  // kept with its GPU resources) stays in the renderer.
  std::vector<vtkSmartPointer<vtkProp>> previous;
  auto found = this->Decorations.find(node.Id);
  if (found != this->Decorations.end())
  {
    previous = std::move(found->second);
    this->Decorations.erase(found);
  }
  if (this->Decorated.erase(node.Id))
  {
    // Back to the plain surface: the decorator may have changed the mapper (colouring, an
    // outline instead of the surface) and the lighting.
    try
    {
      vtkSmartPointer<vtkActor> fresh = this->makeActor(scene, node);
      actor->SetMapper(fresh->GetMapper());
    }
    catch (const Error&)
    {
      // It was built before; a file that vanished since keeps the mapper it has.
    }
    actor->GetProperty()->LightingOn();
  }
  vtkNew<vtkMatrix4x4> matrix;
  scene.worldTransform(node.Id).toVtk(matrix);
  actor->SetUserMatrix(matrix);
  actor->SetVisibility(scene.visibleInWorld(node.Id));

  const Material& m = node.Look;
  vtkProperty* p = actor->GetProperty();
  p->SetColor(m.Color[0], m.Color[1], m.Color[2]);
  p->SetOpacity(m.Opacity);
  p->SetSpecular(m.Specular);
  p->SetSpecularPower(m.SpecularPower);
  p->SetPointSize(static_cast<float>(m.PointSize));
  p->SetLineWidth(static_cast<float>(m.LineWidth));
  p->SetInterpolationToPhong();
  p->SetEdgeVisibility(m.Style == Representation::SurfaceWithEdges);
  p->SetEdgeColor(0.1, 0.1, 0.1);
  switch (m.Style)
  {
    case Representation::Points:
      p->SetRepresentationToPoints();
      break;
    case Representation::Wireframe:
      p->SetRepresentationToWireframe();
      break;
    default:
      p->SetRepresentationToSurface();
      break;
  }
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  if (mapper)
  {
    vtkPolyData* poly = mapper->GetInput();
    vtkDataArray* scalars = poly ? poly->GetPointData()->GetScalars() : nullptr;
    const bool useScalars = m.ScalarColoring && scalars;
    mapper->SetScalarVisibility(useScalars);
    if (useScalars)
    {
      // 8-bit RGB(A) (scans, PCD rgb) is shown as it is; any other scalars, an 8-bit volume's
      // single component (ironProt.vtk) included, are measurements and go through the map.
      const int n = scalars->GetNumberOfComponents();
      const bool colours = scalars->GetDataType() == VTK_UNSIGNED_CHAR && (n == 3 || n == 4);
      mapper->SetColorMode(colours ? VTK_COLOR_MODE_DIRECT_SCALARS : VTK_COLOR_MODE_MAP_SCALARS);
      mapper->SetScalarRange(scalars->GetRange(colours ? -1 : 0));
    }
  }
  if (!node.Sections.empty() && nodeDecorator())
  {
    this->Decorated.insert(node.Id);
    try
    {
      std::vector<vtkSmartPointer<vtkProp>> props =
        nodeDecorator()(this->Renderer, scene, node, actor);
      if (!props.empty())
      {
        this->Decorations[node.Id] = std::move(props);
      }
    }
    catch (const Error& e)
    {
      const std::string text = "'" + node.Name + "': " + e.what();
      if (std::find(this->Errors.begin(), this->Errors.end(), text) == this->Errors.end())
      {
        this->Errors.push_back(text);
        if (this->Target)
        {
          this->Target->error(text);
        }
      }
    }
  }
  const std::vector<vtkProp*> kept = this->decorations(node.Id);
  for (const auto& prop : previous)
  {
    if (std::find(kept.begin(), kept.end(), prop.Get()) == kept.end())
    {
      this->Renderer->RemoveViewProp(prop);
    }
  }
}

void SceneRenderer::build(const Scene& scene)
{
  for (auto& [id, actor] : this->Actors)
  {
    this->Renderer->RemoveActor(actor);
  }
  while (!this->Decorations.empty())
  {
    this->removeDecorations(this->Decorations.begin()->first);
  }
  this->Decorated.clear();
  this->Actors.clear();
  this->BuiltFrom.clear();
  this->Errors.clear();
  this->sync(scene);
}

void SceneRenderer::sync(const Scene& scene)
{
  // Drop actors whose node is gone or whose object changed.
  for (auto it = this->Actors.begin(); it != this->Actors.end();)
  {
    const Node* n = scene.find(it->first);
    if (!n || !(n->Object == this->BuiltFrom[it->first]))
    {
      this->Renderer->RemoveActor(it->second);
      this->removeDecorations(it->first);
      this->Decorated.erase(it->first);
      this->BuiltFrom.erase(it->first);
      it = this->Actors.erase(it);
    }
    else
    {
      ++it;
    }
  }
  for (NodeId id : scene.depthFirst())
  {
    const Node& node = scene.at(id);
    if (node.Object.Type == ObjectSpec::Kind::None)
    {
      continue;
    }
    auto it = this->Actors.find(id);
    if (it == this->Actors.end())
    {
      try
      {
        auto actor = this->makeActor(scene, node);
        this->Renderer->AddActor(actor);
        it = this->Actors.emplace(id, actor).first;
        this->BuiltFrom[id] = node.Object;
      }
      catch (const Error& e)
      {
        const std::string text = "'" + node.Name + "': " + e.what();
        if (std::find(this->Errors.begin(), this->Errors.end(), text) == this->Errors.end())
        {
          this->Errors.push_back(text);
          if (this->Target)
          {
            this->Target->error(text);
          }
        }
        continue;
      }
    }
    this->applyNode(scene, node, it->second);
  }
}

void SceneRenderer::updateNode(const Scene& scene, NodeId id)
{
  if (!scene.find(id))
  {
    return;
  }
  std::vector<NodeId> stack{ id };
  while (!stack.empty())
  {
    const NodeId n = stack.back();
    stack.pop_back();
    const Node& node = scene.at(n);
    auto it = this->Actors.find(n);
    if (it != this->Actors.end())
    {
      this->applyNode(scene, node, it->second);
    }
    stack.insert(stack.end(), node.Children.begin(), node.Children.end());
  }
}

void SceneRenderer::applySettings(const Scene& scene)
{
  const Background& b = scene.Back;
  this->Renderer->SetBackground(b.Bottom[0], b.Bottom[1], b.Bottom[2]);
  this->Renderer->SetBackground2(b.Top[0], b.Top[1], b.Top[2]);
  this->Renderer->SetGradientBackground(b.Gradient);
  if (scene.Camera)
  {
    this->applyCamera(*scene.Camera);
  }
  else
  {
    this->resetCamera(CameraPreset::Default);
  }
}

void SceneRenderer::applyCamera(const CameraSpec& c)
{
  vtkCamera* cam = this->Renderer->GetActiveCamera();
  cam->SetPosition(c.Position.data());
  cam->SetFocalPoint(c.FocalPoint.data());
  cam->SetViewUp(c.ViewUp.data());
  cam->SetViewAngle(c.ViewAngle);
  cam->OrthogonalizeViewUp();
  this->Renderer->ResetCameraClippingRange();
}

void SceneRenderer::resetCamera(CameraPreset preset)
{
  vtkCamera* cam = this->Renderer->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  Vec3 dir{ 0, 0, 1 }; // from the focal point towards the camera
  Vec3 up{ 0, 1, 0 };
  switch (preset)
  {
    case CameraPreset::Back:
      dir = { 0, 0, -1 };
      break;
    case CameraPreset::Left:
      dir = { -1, 0, 0 };
      break;
    case CameraPreset::Right:
      dir = { 1, 0, 0 };
      break;
    case CameraPreset::Top:
      dir = { 0, 1, 0 };
      up = { 0, 0, -1 };
      break;
    case CameraPreset::Bottom:
      dir = { 0, -1, 0 };
      up = { 0, 0, 1 };
      break;
    case CameraPreset::Isometric:
      dir = { 1, 1, 1 };
      break;
    default:
      break;
  }
  cam->SetPosition(dir.data());
  cam->SetViewUp(up.data());
  if (preset == CameraPreset::Default)
  {
    cam->Azimuth(30.0);
    cam->Elevation(20.0);
    cam->OrthogonalizeViewUp();
  }
  double bounds[6];
  this->visibleBounds(bounds);
  if (bounds[0] <= bounds[1])
  {
    this->Renderer->ResetCamera(bounds);
  }
  else
  {
    this->Renderer->ResetCamera();
  }
  this->Renderer->ResetCameraClippingRange();
}

CameraSpec SceneRenderer::currentCamera() const
{
  vtkCamera* cam = this->Renderer->GetActiveCamera();
  CameraSpec c;
  cam->GetPosition(c.Position.data());
  cam->GetFocalPoint(c.FocalPoint.data());
  cam->GetViewUp(c.ViewUp.data());
  c.ViewAngle = cam->GetViewAngle();
  return c;
}

vtkActor* SceneRenderer::actor(NodeId id) const
{
  auto it = this->Actors.find(id);
  return it == this->Actors.end() ? nullptr : it->second.Get();
}

NodeId SceneRenderer::nodeOf(vtkProp* prop) const
{
  for (const auto& [id, actor] : this->Actors)
  {
    if (actor.Get() == prop)
    {
      return id;
    }
  }
  for (const auto& [id, props] : this->Decorations)
  {
    for (const auto& p : props)
    {
      if (p.Get() == prop)
      {
        return id;
      }
    }
  }
  return NoNode;
}

void SceneRenderer::visibleBounds(double bounds[6]) const
{
  bounds[0] = bounds[2] = bounds[4] = VTK_DOUBLE_MAX;
  bounds[1] = bounds[3] = bounds[5] = -VTK_DOUBLE_MAX;
  for (const auto& [id, actor] : this->Actors)
  {
    if (!actor->GetVisibility())
    {
      continue;
    }
    const double* b = actor->GetBounds();
    if (!b || b[0] > b[1])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
    }
  }
}
} // namespace parallax
