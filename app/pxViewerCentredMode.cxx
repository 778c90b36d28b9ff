// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxViewerCentredMode.h"

#include "pxVectorMath.h"

#include "pxRayPicker.h"
#include "pxRenderView.h"
#include "vtkPxStereoPass.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace parallax
{
namespace gui
{
namespace
{
bool validBounds(const double b[6])
{
  return b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5];
}
} // namespace

ViewerCentredMode::ViewerCentredMode()
  : Pass(vtkSmartPointer<vtkPxStereoPass>::New())
  , Picker(std::make_unique<RayPicker>())
  , Navigation(vtkSmartPointer<vtkMatrix4x4>::New())
  , StartObserver(vtkCallbackCommand::New())
  , Current(ViewerSettings::defaults())
{
  this->StartObserver->SetClientData(this);
  this->StartObserver->SetCallback(&ViewerCentredMode::onStart);
  this->Pass->SetNavigation(this->Navigation);
  for (auto& bar : this->Bars)
  {
    bar = vtkSmartPointer<vtkRenderer>::New();
    bar->SetBackground(0.0, 0.0, 0.0);
    bar->InteractiveOff();
  }
}

ViewerCentredMode::~ViewerCentredMode()
{
  this->attach(nullptr, nullptr);
  this->StartObserver->Delete();
}

void ViewerCentredMode::attach(RenderView* view, SceneRenderer* scene)
{
  if (this->Enabled)
  {
    this->disable();
  }
  if (this->Window)
  {
    this->Window->RemoveObserver(this->StartTag);
    this->Pass->ReleaseGraphicsResources(this->Window);
  }
  this->View = view;
  this->Scene = scene;
  this->Renderer = view ? view->renderer() : nullptr;
  this->Window = view ? view->renderWindow() : nullptr;
  if (this->Window)
  {
    // The window's StartEvent comes before any of its renderers renders.
    this->StartTag = this->Window->AddObserver(vtkCommand::StartEvent, this->StartObserver);
  }
  this->FitDirty = true;
}

void ViewerCentredMode::enable(const ViewerSettings& settings)
{
  this->Current = settings;
  this->configurePass();
  if (this->Enabled || !this->Renderer)
  {
    return;
  }
  this->Normal = this->Scene->currentCamera();
  this->Enabled = true;
  this->updateFit();
  this->makeReferenceCamera();
  this->updateNavigation();
  this->Renderer->SetPass(this->Pass);
  for (vtkRenderer* bar : this->Bars)
  {
    this->Window->AddRenderer(bar);
  }
  this->updateViewports();
  this->updateWindowStereo();
}

void ViewerCentredMode::disable()
{
  if (!this->Enabled)
  {
    return;
  }
  this->Enabled = false;
  this->Renderer->SetPass(nullptr);
  this->Renderer->SetViewport(0.0, 0.0, 1.0, 1.0);
  this->Renderer->SetDraw(1);
  for (vtkRenderer* bar : this->Bars)
  {
    this->Window->RemoveRenderer(bar);
  }
  this->Pass->ReleaseGraphicsResources(this->Window);
  this->updateWindowStereo();
  this->Scene->applyCamera(this->Normal);
}

void ViewerCentredMode::apply(const ViewerSettings& settings)
{
  const bool newDisplay = !this->Current.sameConfiguration(settings) ||
                          this->Current.Display.Screens.size() != settings.Display.Screens.size();
  this->Current = settings;
  this->configurePass();
  if (this->Enabled)
  {
    if (newDisplay)
    {
      this->updateFit();
      this->makeReferenceCamera();
    }
    this->updateNavigation();
    this->updateWindowStereo();
  }
}

void ViewerCentredMode::configurePass()
{
  const ViewerSettings& s = this->Current;
  if (!s.Display.Screens.empty())
  {
    this->Pass->SetScreen(s.screen());
  }
  this->Pass->SetHeadPose(s.Head);
  this->Pass->SetIpd(s.Ipd);
  this->Pass->SetClippingDistances(s.Near, s.Far);
  this->Pass->SetStereoMode(s.Mode);
}

void ViewerCentredMode::resetNavigation()
{
  if (!this->Enabled)
  {
    return;
  }
  this->updateFit();
  this->makeReferenceCamera();
  this->updateNavigation();
}

Transform ViewerCentredMode::navigation() const
{
  return Transform::fromVtk(this->Navigation);
}

vtkProp* ViewerCentredMode::pick(double x, double y, Vec3* position)
{
  if (!this->Enabled || !this->Renderer || !this->Window)
  {
    return nullptr;
  }
  const int* size = this->Window->GetSize();
  double vp[4];
  this->Renderer->GetViewport(vp);
  const double x0 = vp[0] * size[0], y0 = vp[1] * size[1];
  const double w = (vp[2] - vp[0]) * size[0], h = (vp[3] - vp[1]) * size[1];
  if (!(w > 0 && h > 0))
  {
    return nullptr;
  }
  // The pixel's centre in [0, 1] across the renderer's viewport; the bars are outside it.
  const double u = (x + 0.5 - x0) / w, v = (y + 0.5 - y0) / h;
  if (u < 0 || u > 1 || v < 0 || v > 1)
  {
    return nullptr;
  }
  Vec3 origin, direction;
  if (!this->Pass->GetPickRay(u, v, origin.data(), direction.data()))
  {
    return nullptr;
  }
  const RayPicker::Hit hit = this->Picker->pick(this->Renderer, origin, direction);
  if (position && hit.Prop)
  {
    *position = hit.Position;
  }
  return hit.Prop;
}

bool ViewerCentredMode::windowHasQuadBuffer() const
{
  vtkRenderWindow* window = this->Renderer ? this->Renderer->GetRenderWindow() : nullptr;
  return window && window->GetStereoCapableWindow();
}

StereoMode ViewerCentredMode::expectedMode(StereoMode requested) const
{
  return requested == StereoMode::QuadBuffer && !this->windowHasQuadBuffer()
           ? StereoMode::AnaglyphRedCyan
           : requested;
}

void ViewerCentredMode::updateWindowStereo()
{
  vtkRenderWindow* window = this->Renderer ? this->Renderer->GetRenderWindow() : nullptr;
  if (!window)
  {
    return;
  }
  const bool quad = this->Enabled && this->Current.Mode == StereoMode::QuadBuffer &&
                    window->GetStereoCapableWindow();
  if (quad)
  {
    window->SetStereoTypeToCrystalEyes();
  }
  window->SetStereoRender(quad);
}

Transform ViewerCentredMode::fitToDisplay(const double bounds[6],
  const DisplayConfiguration& display)
{
  // The library's rule, shared with the headless renderer.
  return validBounds(bounds) ? display.fitToDisplay(bounds) : Transform();
}

Transform ViewerCentredMode::lookAt(const Vec3& position, const Vec3& focal, const Vec3& up)
{
  const Vec3 f = normalized(sub(focal, position));
  Vec3 r = normalized(cross(f, up));
  if (norm(r) < 1e-9)
  {
    r = normalized(cross(f, std::abs(f[1]) < 0.9 ? Vec3{ 0, 1, 0 } : Vec3{ 0, 0, -1 }));
  }
  const Vec3 u = cross(r, f);
  Transform v;
  for (int k = 0; k < 3; ++k)
  {
    v(0, k) = r[k];
    v(1, k) = u[k];
    v(2, k) = -f[k];
  }
  v(0, 3) = -dot(r, position);
  v(1, 3) = -dot(u, position);
  v(2, 3) = dot(f, position);
  return v;
}

void ViewerCentredMode::updateFit()
{
  if (this->Scene)
  {
    this->Scene->visibleBounds(this->Bounds);
  }
  this->Fit = fitToDisplay(this->Bounds, this->Current.Display);
  this->FitDirty = false;
}

void ViewerCentredMode::makeReferenceCamera()
{
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  const double* b = this->Bounds;
  Vec3 mid{ 0, 0, 0 };
  double radius = 1.0;
  if (validBounds(b))
  {
    mid = { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 };
    const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
    radius = std::max(1e-6, 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  // Look from the head towards the screens' centre: the fit neither turns nor mirrors, so
  // this direction is the same in the room and in the scene.
  Vec3 centroid{ 0, 0, 0 };
  for (const Screen& s : this->Current.Display.Screens)
  {
    const Vec3 c = s.centre();
    for (int k = 0; k < 3; ++k)
    {
      centroid[k] += c[k] / static_cast<double>(this->Current.Display.Screens.size());
    }
  }
  Vec3 direction = sub(centroid, this->Current.Head.Position);
  if (norm(direction) < 1e-6 && !this->Current.Display.Screens.empty())
  {
    const Vec3 n = this->Current.screen().normal();
    direction = { -n[0], -n[1], -n[2] };
  }
  direction = normalized(norm(direction) > 0 ? direction : Vec3{ 0, 0, -1 });
  Vec3 up{ 0, 1, 0 };
  if (norm(cross(direction, up)) < 0.1)
  {
    up = { 0, 0, -1 }; // looking straight down or up
  }
  const double distance = radius / std::sin(vtkMath::RadiansFromDegrees(15.0));
  const Vec3 position{ mid[0] - distance * direction[0],
    mid[1] - distance * direction[1],
    mid[2] - distance * direction[2] };
  camera->SetFocalPoint(mid.data());
  camera->SetPosition(position.data());
  camera->SetViewUp(up.data());
  camera->OrthogonalizeViewUp();
  this->Renderer->ResetCameraClippingRange();
  this->ReferenceInverse = lookAt(position, mid, up).inverse();
}

void ViewerCentredMode::updateNavigation()
{
  if (!this->Renderer)
  {
    return;
  }
  if (this->FitDirty)
  {
    this->updateFit();
  }
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  Vec3 position, focal, up;
  camera->GetPosition(position.data());
  camera->GetFocalPoint(focal.data());
  camera->GetViewUp(up.data());
  const Transform navigation = this->Fit * this->ReferenceInverse * lookAt(position, focal, up);
  navigation.toVtk(this->Navigation);
  this->Navigation->Modified();
}

bool ViewerCentredMode::eyesInFront() const
{
  if (this->Current.Display.Screens.empty())
  {
    return false;
  }
  const Screen& screen = this->Current.screen();
  auto inFront = [&](Eye eye)
  { return screen.distance(this->Current.Head.eye(eye, this->Current.Ipd)) > 1e-9; };
  switch (this->Current.Mode)
  {
    case StereoMode::Mono:
      return inFront(Eye::Centre);
    case StereoMode::Left:
      return inFront(Eye::Left);
    case StereoMode::Right:
      return inFront(Eye::Right);
    default:
      return inFront(Eye::Left) && inFront(Eye::Right);
  }
}

void ViewerCentredMode::updateViewports()
{
  const int* size = this->Window->GetSize();
  if (this->Current.Display.Screens.empty() || size[0] <= 0 || size[1] <= 0)
  {
    return;
  }
  // Nothing can be seen through the screen from behind it: black, not the last frame.
  const bool visible = this->eyesInFront();
  this->Renderer->SetDraw(visible);
  this->Bars[1]->SetDraw(visible);
  if (!visible)
  {
    this->Bars[0]->SetViewport(0.0, 0.0, 1.0, 1.0);
    return;
  }
  const Screen& screen = this->Current.screen();
  int w = 0, h = 0;
  stereoImageSize(this->Current.Mode,
    static_cast<int>(std::lround(1000.0 * screen.width() / screen.height())),
    1000,
    w,
    h);
  const double want = static_cast<double>(w) / h;
  const double have = static_cast<double>(size[0]) / size[1];
  if (want >= have)
  {
    // Bars above and below.
    const double f = have / want, m = (1.0 - f) / 2.0;
    this->Renderer->SetViewport(0.0, m, 1.0, 1.0 - m);
    this->Bars[0]->SetViewport(0.0, 0.0, 1.0, m);
    this->Bars[1]->SetViewport(0.0, 1.0 - m, 1.0, 1.0);
  }
  else
  {
    // Bars left and right.
    const double f = want / have, m = (1.0 - f) / 2.0;
    this->Renderer->SetViewport(m, 0.0, 1.0 - m, 1.0);
    this->Bars[0]->SetViewport(0.0, 0.0, m, 1.0);
    this->Bars[1]->SetViewport(1.0 - m, 0.0, 1.0, 1.0);
  }
}

void ViewerCentredMode::onStart(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<ViewerCentredMode*>(clientData);
  if (self->Enabled)
  {
    self->updateViewports();
    self->updateNavigation();
  }
}
} // namespace gui
} // namespace parallax
