// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMeasureWidgets.h"

#include <vtkAngleRepresentation3D.h>
#include <vtkAngleWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkDistanceRepresentation2D.h>
#include <vtkDistanceWidget.h>
#include <vtkMath.h>
#include <vtkPointHandleRepresentation2D.h>
#include <vtkPointHandleRepresentation3D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

namespace parallax
{
MeasureWidgets::MeasureWidgets()
  : Observer(vtkSmartPointer<vtkCallbackCommand>::New())
{
  this->Observer->SetClientData(this);
  this->Observer->SetCallback(&MeasureWidgets::onInteraction);
  this->DeleteObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->DeleteObserver->SetClientData(this);
  this->DeleteObserver->SetCallback(&MeasureWidgets::onInteractorDeleted);
}

void MeasureWidgets::onInteractorDeleted(vtkObject*, unsigned long, void* self, void*)
{
  // The interactor is still alive during its DeleteEvent: switch the widgets off now.
  static_cast<MeasureWidgets*>(self)->clear();
}

void MeasureWidgets::watch(vtkRenderWindowInteractor* interactor)
{
  if (this->Watched == interactor)
  {
    return;
  }
  if (this->Watched)
  {
    this->Watched->RemoveObserver(this->DeleteObserver);
  }
  this->Watched = interactor;
  if (interactor)
  {
    interactor->AddObserver(vtkCommand::DeleteEvent, this->DeleteObserver);
  }
}

MeasureWidgets::~MeasureWidgets()
{
  this->clear();
  this->watch(nullptr);
}

void MeasureWidgets::onInteraction(vtkObject*, unsigned long, void* self, void*)
{
  auto* me = static_cast<MeasureWidgets*>(self);
  if (me->OnChange)
  {
    me->OnChange();
  }
}

namespace
{
vtkRenderer* firstRenderer(vtkRenderWindowInteractor* interactor)
{
  vtkRenderWindow* window = interactor ? interactor->GetRenderWindow() : nullptr;
  vtkRenderer* renderer = window ? window->GetRenderers()->GetFirstRenderer() : nullptr;
  if (renderer)
  {
    renderer->GetActiveCamera(); // the representations convert world <-> display through it
  }
  return renderer;
}
} // namespace

void MeasureWidgets::showDistance(vtkRenderWindowInteractor* interactor,
  const Measure::Point& a,
  const Measure::Point& b)
{
  if (this->Distance)
  {
    this->Distance->Off();
    this->Distance->RemoveObserver(this->Observer);
  }
  this->watch(interactor);
  this->Distance = vtkSmartPointer<vtkDistanceWidget>::New();
  this->Distance->SetInteractor(interactor);
  this->Distance->SetCurrentRenderer(firstRenderer(interactor));
  vtkNew<vtkPointHandleRepresentation2D> handle;
  handle->GetProperty()->SetColor(1.0, 0.8, 0.1);
  vtkNew<vtkDistanceRepresentation2D> rep;
  rep->SetHandleRepresentation(handle);
  rep->SetLabelFormat("%-#8.6g");
  this->Distance->SetRepresentation(rep);
  this->Distance->On();
  this->Distance->SetWidgetStateToManipulate();
  this->Distance->AddObserver(vtkCommand::InteractionEvent, this->Observer);
  this->Distance->AddObserver(vtkCommand::EndInteractionEvent, this->Observer);
  this->setDistancePoints(a, b);
}

void MeasureWidgets::showAngle(vtkRenderWindowInteractor* interactor,
  const Measure::Point& a,
  const Measure::Point& vertex,
  const Measure::Point& c)
{
  if (this->Angle)
  {
    this->Angle->Off();
    this->Angle->RemoveObserver(this->Observer);
  }
  this->watch(interactor);
  this->Angle = vtkSmartPointer<vtkAngleWidget>::New();
  this->Angle->SetInteractor(interactor);
  this->Angle->SetCurrentRenderer(firstRenderer(interactor));
  vtkNew<vtkPointHandleRepresentation3D> handle;
  handle->GetProperty()->SetColor(0.2, 0.9, 1.0);
  vtkNew<vtkAngleRepresentation3D> rep;
  rep->SetHandleRepresentation(handle);
  this->Angle->SetRepresentation(rep);
  this->Angle->On();
  this->Angle->SetWidgetStateToManipulate();
  this->Angle->AddObserver(vtkCommand::InteractionEvent, this->Observer);
  this->Angle->AddObserver(vtkCommand::EndInteractionEvent, this->Observer);
  this->setAnglePoints(a, vertex, c);
}

void MeasureWidgets::setDistancePoints(const Measure::Point& a, const Measure::Point& b)
{
  if (!this->Distance)
  {
    return;
  }
  auto* rep = vtkDistanceRepresentation2D::SafeDownCast(this->Distance->GetRepresentation());
  Measure::Point pa = a, pb = b;
  rep->SetPoint1WorldPosition(pa.data());
  rep->SetPoint2WorldPosition(pb.data());
  rep->BuildRepresentation();
  onInteraction(nullptr, 0, this, nullptr);
}

void MeasureWidgets::setAnglePoints(const Measure::Point& a,
  const Measure::Point& vertex,
  const Measure::Point& c)
{
  if (!this->Angle)
  {
    return;
  }
  auto* rep = vtkAngleRepresentation3D::SafeDownCast(this->Angle->GetRepresentation());
  Measure::Point pa = a, pv = vertex, pc = c;
  rep->SetPoint1WorldPosition(pa.data());
  rep->SetCenterWorldPosition(pv.data());
  rep->SetPoint2WorldPosition(pc.data());
  rep->BuildRepresentation();
  onInteraction(nullptr, 0, this, nullptr);
}

void MeasureWidgets::clear()
{
  for (vtkAbstractWidget* w : { static_cast<vtkAbstractWidget*>(this->Distance),
         static_cast<vtkAbstractWidget*>(this->Angle) })
  {
    if (w)
    {
      w->RemoveObserver(this->Observer);
      if (this->Watched && w->GetInteractor() == this->Watched)
      {
        w->Off();
        w->SetInteractor(nullptr);
      }
    }
  }
  this->Distance = nullptr;
  this->Angle = nullptr;
}

double MeasureWidgets::distance() const
{
  if (!this->Distance)
  {
    return -1.0;
  }
  return vtkDistanceRepresentation2D::SafeDownCast(this->Distance->GetRepresentation())
    ->GetDistance();
}

double MeasureWidgets::angleDegrees() const
{
  if (!this->Angle)
  {
    return -1.0;
  }
  auto* rep = vtkAngleRepresentation3D::SafeDownCast(this->Angle->GetRepresentation());
  rep->BuildRepresentation();
  return vtkMath::DegreesFromRadians(rep->GetAngle());
}

std::array<Measure::Point, 2> MeasureWidgets::distancePoints() const
{
  std::array<Measure::Point, 2> p{};
  if (this->Distance)
  {
    auto* rep = vtkDistanceRepresentation2D::SafeDownCast(this->Distance->GetRepresentation());
    rep->GetPoint1WorldPosition(p[0].data());
    rep->GetPoint2WorldPosition(p[1].data());
  }
  return p;
}

std::array<Measure::Point, 3> MeasureWidgets::anglePoints() const
{
  std::array<Measure::Point, 3> p{};
  if (this->Angle)
  {
    auto* rep = vtkAngleRepresentation3D::SafeDownCast(this->Angle->GetRepresentation());
    rep->GetPoint1WorldPosition(p[0].data());
    rep->GetCenterWorldPosition(p[1].data());
    rep->GetPoint2WorldPosition(p[2].data());
  }
  return p;
}

vtkRenderWindowInteractor* MeasureWidgets::interactor() const
{
  if (this->Distance)
  {
    return this->Distance->GetInteractor();
  }
  return this->Angle ? this->Angle->GetInteractor() : nullptr;
}
} // namespace parallax
