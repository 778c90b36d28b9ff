// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSelectionHighlight.h"

#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace parallax
{
namespace gui
{
SelectionHighlight::SelectionHighlight(vtkRenderer* renderer)
  : Renderer(renderer)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(this->Outline->GetOutputPort());
  this->Actor->SetMapper(mapper);
  this->Actor->PickableOff();
  this->Actor->DragableOff();
  this->Actor->UseBoundsOff(); // never changes the camera reset or clipping range
  vtkProperty* p = this->Actor->GetProperty();
  p->SetColor(1.0, 0.75, 0.1);
  p->SetLineWidth(2.0f);
  p->LightingOff();
  this->Actor->VisibilityOff();
  this->Renderer->AddActor(this->Actor);
}

SelectionHighlight::~SelectionHighlight()
{
  this->Renderer->RemoveActor(this->Actor);
}

void SelectionHighlight::show(const double bounds[6])
{
  if (bounds[0] > bounds[1] || bounds[2] > bounds[3] || bounds[4] > bounds[5])
  {
    this->hide();
    return;
  }
  const double diagonal =
    std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4], 1e-9 });
  const double pad = 0.02 * diagonal;
  this->Outline->SetBounds(bounds[0] - pad,
    bounds[1] + pad,
    bounds[2] - pad,
    bounds[3] + pad,
    bounds[4] - pad,
    bounds[5] + pad);
  if (!this->Renderer->HasViewProp(this->Actor))
  {
    this->Renderer->AddActor(this->Actor);
  }
  this->Actor->VisibilityOn();
}

void SelectionHighlight::hide()
{
  this->Actor->VisibilityOff();
}

bool SelectionHighlight::isShown() const
{
  return this->Actor->GetVisibility() != 0;
}
} // namespace gui
} // namespace parallax
