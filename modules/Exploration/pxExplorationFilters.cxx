// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxExplorationFilters.h"

#include "pxFilterRegistry.h"

#include <vtkBox.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkTableBasedClipDataSet.h>

#include <algorithm>
#include <limits>

namespace parallax
{
namespace
{
using Type = FilterProperty::Type;
constexpr double Inf = std::numeric_limits<double>::infinity();

void addFilters()
{
  FilterEntry e;
  e.Name = "clip_box";
  e.Label = "Clip by box";
  e.Help = "Keep the part of the data inside an axis-aligned box (vtkBox with "
           "vtkTableBasedClipDataSet; cells crossing the box are cut)";
  e.Provider = "Parallax::Exploration";
  e.Properties = {
    FilterProperty::numeric(
      "min", "Minimum corner", Type::Vector3, { -0.5, -0.5, -0.5 }, -Inf, Inf, "x, y, z"),
    FilterProperty::numeric(
      "max", "Maximum corner", Type::Vector3, { 0.5, 0.5, 0.5 }, -Inf, Inf, "x, y, z"),
    FilterProperty::numeric(
      "invert", "Invert", Type::Boolean, { 0 }, 0, 1, "Keep the part outside the box"),
  };
  e.Create = [](const FilterParameters& p) -> vtkSmartPointer<vtkAlgorithm>
  {
    const std::vector<double> lo = p.numbers("min"), hi = p.numbers("max");
    vtkNew<vtkBox> box;
    double bounds[6] = { 0, 0, 0, 0, 0, 0 };
    for (int k = 0; k < 3 && lo.size() == 3 && hi.size() == 3; ++k)
    {
      bounds[2 * k] = std::min(lo[k], hi[k]);
      bounds[2 * k + 1] = std::max(lo[k], hi[k]);
    }
    box->SetBounds(bounds);
    auto clip = vtkSmartPointer<vtkTableBasedClipDataSet>::New();
    clip->SetClipFunction(box);
    // vtkBox is negative inside: inside-out keeps the inside.
    clip->SetInsideOut(p.number("invert") == 0.0);
    return clip;
  };
  FilterRegistry::instance().add(std::move(e));
}

const bool registeredOnLoad = (registerExplorationFilters(), true);
} // namespace

void registerExplorationFilters()
{
  static const bool done = []
  {
    addFilters();
    return true;
  }();
  (void)done;
}
} // namespace parallax
