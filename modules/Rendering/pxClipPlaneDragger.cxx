// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxClipPlaneDragger.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <cmath>

namespace parallax
{
struct ClipPlaneDragger::Internals
{
  vtkNew<vtkImplicitPlaneRepresentation> Representation;
  vtkNew<vtkImplicitPlaneWidget2> Widget;
  vtkNew<vtkCallbackCommand> Observer;
  // Held while shown: the widget keeps raw pointers to them, and hide() (also from the
  // destructor, perhaps after the view) must find them alive.
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkRenderer> Renderer;
  Callback Report;
  bool Enabled = true;
  bool Shown = false;

  ClipPlane current() const
  {
    double o[3], n[3];
    this->Representation->GetOrigin(o);
    this->Representation->GetNormal(n);
    return ClipPlaneDragger::through({ o[0], o[1], o[2] }, { n[0], n[1], n[2] }, this->Enabled);
  }

  static void onEvent(vtkObject*, unsigned long event, void* self, void*)
  {
    auto* p = static_cast<Internals*>(self);
    if (p->Report)
    {
      p->Report(p->current(), event == vtkCommand::EndInteractionEvent);
    }
  }
};

ClipPlaneDragger::ClipPlaneDragger()
  : P(std::make_unique<Internals>())
{
  vtkImplicitPlaneRepresentation* rep = this->P->Representation;
  rep->SetPlaceFactor(1.0);
  rep->OutlineTranslationOff(); // the outline stays around the objects
  rep->ScaleEnabledOff();
  rep->OutsideBoundsOn(); // the plane may leave the box (it clips all of it then)
  rep->ConstrainToWidgetBoundsOff();
  rep->DrawPlaneOn();
  rep->TubingOff();
  this->P->Widget->SetRepresentation(rep);
  this->P->Observer->SetClientData(this->P.get());
  this->P->Observer->SetCallback(&Internals::onEvent);
  this->P->Widget->AddObserver(vtkCommand::InteractionEvent, this->P->Observer);
  this->P->Widget->AddObserver(vtkCommand::EndInteractionEvent, this->P->Observer);
}

ClipPlaneDragger::~ClipPlaneDragger()
{
  this->hide();
  this->P->Widget->RemoveObserver(this->P->Observer);
}

void ClipPlaneDragger::show(vtkRenderWindowInteractor* interactor,
  vtkRenderer* renderer,
  const double bounds[6],
  const ClipPlane& plane)
{
  this->P->Enabled = plane.Enabled;
  double b[6];
  for (int i = 0; i < 6; ++i)
  {
    b[i] = bounds[i];
  }
  if (!(b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5]))
  {
    b[0] = b[2] = b[4] = -1.0; // nothing visible: a unit box about the origin
    b[1] = b[3] = b[5] = 1.0;
  }
  this->hide();
  this->P->Interactor = interactor;
  this->P->Renderer = renderer;
  this->P->Widget->SetInteractor(interactor);
  this->P->Widget->SetCurrentRenderer(renderer);
  this->P->Representation->SetRenderer(renderer);
  this->P->Representation->PlaceWidget(b);
  this->setPlane(plane);
  this->P->Widget->On();
  this->P->Shown = true;
}

void ClipPlaneDragger::hide()
{
  if (this->P->Shown)
  {
    this->P->Widget->Off();
    this->P->Shown = false;
    this->P->Widget->SetInteractor(nullptr);
    this->P->Representation->SetRenderer(nullptr);
    this->P->Interactor = nullptr;
    this->P->Renderer = nullptr;
  }
}

bool ClipPlaneDragger::visible() const
{
  return this->P->Shown;
}

void ClipPlaneDragger::setPlane(const ClipPlane& plane)
{
  this->P->Enabled = plane.Enabled;
  double b[6];
  this->P->Representation->GetWidgetBounds(b);
  const Vec3 centre{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const Vec3 o = nearestPoint(plane, centre);
  const Vec3& n = plane.Normal;
  this->P->Representation->SetNormal(n[0], n[1], n[2]);
  this->P->Representation->SetOrigin(o[0], o[1], o[2]);
}

ClipPlane ClipPlaneDragger::plane() const
{
  return this->P->current();
}

void ClipPlaneDragger::setCallback(Callback callback)
{
  this->P->Report = std::move(callback);
}

void ClipPlaneDragger::dragTo(const Vec3& origin, const Vec3& normal)
{
  this->P->Widget->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  this->P->Representation->SetNormal(normal[0], normal[1], normal[2]);
  this->P->Representation->SetOrigin(origin[0], origin[1], origin[2]);
  this->P->Widget->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  this->P->Widget->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
}

ClipPlane ClipPlaneDragger::through(const Vec3& origin, const Vec3& normal, bool enabled)
{
  const double len =
    std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  ClipPlane p;
  p.Enabled = enabled;
  if (len > 0)
  {
    p.Normal = { normal[0] / len, normal[1] / len, normal[2] / len };
  }
  p.D = -(p.Normal[0] * origin[0] + p.Normal[1] * origin[1] + p.Normal[2] * origin[2]);
  return p;
}

Vec3 ClipPlaneDragger::nearestPoint(const ClipPlane& plane, const Vec3& p)
{
  const Vec3& n = plane.Normal;
  const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  if (nn <= 0)
  {
    return p;
  }
  const double t = plane.value(p) / nn;
  return { p[0] - t * n[0], p[1] - t * n[1], p[2] - t * n[2] };
}
} // namespace parallax
