// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxRayPicker.h"

#include <vtkActor.h>
#include <vtkCellLocator.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax
{
struct RayPicker::Cache
{
  struct Entry
  {
    vtkSmartPointer<vtkDataSet> Data;
    vtkMTimeType Time = 0;
    vtkSmartPointer<vtkCellLocator> Locator;
  };
  std::map<vtkDataSet*, Entry> Locators;

  vtkCellLocator* locator(vtkDataSet* data)
  {
    Entry& e = this->Locators[data];
    if (!e.Locator || e.Time != data->GetMTime())
    {
      e.Data = data;
      e.Time = data->GetMTime();
      e.Locator = vtkSmartPointer<vtkCellLocator>::New();
      e.Locator->SetDataSet(data);
      e.Locator->BuildLocator();
    }
    return e.Locator;
  }
};

RayPicker::RayPicker()
  : C(std::make_unique<Cache>())
{
}

RayPicker::~RayPicker() = default;

RayPicker::Hit RayPicker::pick(vtkRenderer* renderer, const Vec3& origin, const Vec3& direction)
{
  Hit best;
  best.Distance = std::numeric_limits<double>::infinity();
  const double length = norm(direction);
  if (!renderer || !(length > 0.0))
  {
    best.Distance = 0.0;
    return best;
  }
  const Vec3 d{ direction[0] / length, direction[1] / length, direction[2] / length };
  std::map<vtkDataSet*, Cache::Entry> used;
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    if (!actor || !actor->GetVisibility() || !actor->GetPickable() || !actor->GetMapper())
    {
      continue;
    }
    vtkDataSet* data = actor->GetMapper()->GetInput();
    if (!data || data->GetNumberOfCells() == 0)
    {
      continue;
    }
    // The ray into the actor's own coordinates, long enough to leave its bounds.
    const Transform toLocal = Transform::fromVtk(actor->GetMatrix()).inverse();
    const double* b = actor->GetBounds();
    double reach = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const Vec3 c{ b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)] };
      reach = std::max(reach, norm(sub(c, origin)));
    }
    reach = 2.0 * reach + 1.0;
    const Vec3 far{ origin[0] + reach * d[0], origin[1] + reach * d[1], origin[2] + reach * d[2] };
    Vec3 p0 = toLocal.applyPoint(origin), p1 = toLocal.applyPoint(far);
    vtkCellLocator* locator = this->C->locator(data);
    used[data] = this->C->Locators[data];
    double t = 0.0, x[3], pcoords[3];
    int subId = 0;
    vtkIdType cellId = -1;
    if (!locator->IntersectWithLine(p0.data(), p1.data(), 0.0, t, x, pcoords, subId, cellId))
    {
      continue;
    }
    const Vec3 world = Transform::fromVtk(actor->GetMatrix()).applyPoint({ x[0], x[1], x[2] });
    const double distance = norm(sub(world, origin));
    if (distance < best.Distance)
    {
      best.Prop = actor;
      best.Position = world;
      best.CellId = cellId;
      best.Distance = distance;
    }
  }
  this->C->Locators.swap(used); // forget data no longer shown
  if (!best.Prop)
  {
    best.Distance = 0.0;
  }
  return best;
}
} // namespace parallax
