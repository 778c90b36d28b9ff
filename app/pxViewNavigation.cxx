// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxViewNavigation.h"

#include "pxRenderView.h"

#include <QMouseEvent>
#include <QPointer>
#include <QTimer>
#include <QWidget>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstring>

namespace parallax
{
namespace gui
{
namespace
{
/** VTK style keys that would bypass the document or misbehave inside Qt. */
bool swallowed(char key)
{
  return key != '\0' && std::strchr("wWsS3eEqQpPrRuUjJtTcCaA", key) != nullptr;
}

/** A click is a press and release this close together (pixels); more is a drag. */
constexpr int ClickSlop = 3;
} // namespace

ViewNavigation::ViewNavigation(RenderView& view, QObject* parent)
  : QObject(parent)
  , View(view)
  , KeyFilter(vtkCallbackCommand::New())
{
  double up[3] = { 0.0, 1.0, 0.0 }; // Parallax scenes are Y-up
  this->Flight->SetDefaultUpVector(up);
  this->Flight->RestoreUpVectorOn();
  this->Picker->PickFromListOff();

  this->KeyFilter->SetClientData(this);
  this->KeyFilter->SetCallback(&ViewNavigation::onChar);
  if (vtkRenderWindowInteractor* interactor = this->View.interactor())
  {
    // Higher priority than the style's observers, so the filter sees keys first.
    this->KeyTag = interactor->AddObserver(vtkCommand::CharEvent, this->KeyFilter, 10.0f);
  }
  this->View.widget()->installEventFilter(this);
  this->setMode(Mode::Trackball);
}

ViewNavigation::~ViewNavigation()
{
  this->View.widget()->removeEventFilter(this);
  if (vtkRenderWindowInteractor* interactor = this->View.interactor())
  {
    interactor->RemoveObserver(this->KeyTag);
    interactor->SetInteractorStyle(nullptr);
  }
  this->KeyFilter->Delete();
}

void ViewNavigation::setMode(Mode mode)
{
  this->Current = mode;
  vtkRenderWindowInteractor* interactor = this->View.interactor();
  if (!interactor)
  {
    return;
  }
  if (mode == Mode::Fly)
  {
    interactor->SetInteractorStyle(this->Flight);
  }
  else
  {
    interactor->SetInteractorStyle(this->Trackball);
  }
}

QString ViewNavigation::modeName(Mode mode)
{
  return mode == Mode::Fly ? QStringLiteral("fly") : QStringLiteral("trackball");
}

ViewNavigation::Mode ViewNavigation::parseMode(const QString& text, Mode fallback)
{
  if (text == QLatin1String("fly"))
  {
    return Mode::Fly;
  }
  if (text == QLatin1String("trackball"))
  {
    return Mode::Trackball;
  }
  return fallback;
}

vtkProp* ViewNavigation::pickAt(const QPoint& widgetPosition)
{
  vtkRenderer* renderer = this->View.renderer();
  QWidget* widget = this->View.widget();
  if (!renderer || !widget)
  {
    return nullptr;
  }
  // Qt: logical pixels from the top; VTK: device pixels from the bottom.
  const double ratio = widget->devicePixelRatioF();
  const double x = std::floor(widgetPosition.x() * ratio);
  const double y = std::floor((widget->height() - 1 - widgetPosition.y()) * ratio);
  if (this->Pick)
  {
    if (const std::optional<vtkProp*> picked = this->Pick(x, y))
    {
      return *picked;
    }
  }
  if (!this->Picker->Pick(x, y, 0.0, renderer))
  {
    return nullptr;
  }
  return this->Picker->GetViewProp();
}

bool ViewNavigation::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == this->View.widget())
  {
    if (event->type() == QEvent::MouseButtonPress)
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      this->Pressed = mouse->button() == Qt::LeftButton;
      this->PressPosition = mouse->pos();
    }
    else if (event->type() == QEvent::MouseButtonRelease && this->Pressed)
    {
      auto* mouse = static_cast<QMouseEvent*>(event);
      this->Pressed = false;
      const QPoint at = mouse->pos();
      if (this->Picking && mouse->button() == Qt::LeftButton &&
          (at - this->PressPosition).manhattanLength() <= ClickSlop)
      {
        // Pick after VTK has seen the release (its style ends the interaction first).
        QPointer<ViewNavigation> self(this);
        QTimer::singleShot(0,
          this,
          [self, at]()
          {
            if (self)
            {
              emit self->propClicked(self->pickAt(at));
            }
          });
      }
    }
    else if (event->type() == QEvent::MouseButtonDblClick)
    {
      this->Pressed = false;
    }
  }
  return QObject::eventFilter(watched, event);
}

void ViewNavigation::onChar(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<ViewNavigation*>(clientData);
  auto* interactor = vtkRenderWindowInteractor::SafeDownCast(caller);
  self->KeyFilter->SetAbortFlag(interactor && swallowed(interactor->GetKeyCode()) ? 1 : 0);
}
} // namespace gui
} // namespace parallax
