// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxColorMapping.h"

#include "pxColorMap.h"
#include "pxError.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkVariant.h>

#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace parallax
{
namespace
{
std::string arrayList(vtkDataSet* data)
{
  std::ostringstream out;
  auto list = [&out](vtkFieldData* fd, const char* where)
  {
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
    {
      if (vtkDataArray* a = fd->GetArray(i); a && a->GetName())
      {
        out << (out.tellp() > 0 ? ", " : "") << where << ":" << a->GetName();
      }
    }
  };
  list(data->GetPointData(), "point");
  list(data->GetCellData(), "cell");
  return out.tellp() > 0 ? out.str() : std::string("none");
}
} // namespace

ColorBy ColorBy::parse(const std::string& spec)
{
  ColorBy c;
  std::string rest = spec;
  if (rest.rfind("point:", 0) == 0)
  {
    c.Where = Association::Point;
    rest = rest.substr(6);
  }
  else if (rest.rfind("cell:", 0) == 0)
  {
    c.Where = Association::Cell;
    rest = rest.substr(5);
  }
  const auto colon = rest.rfind(':');
  if (colon != std::string::npos)
  {
    const std::string comp = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
    if (comp == "magnitude" || comp == "mag")
    {
      c.Component = -1;
    }
    else if (comp == "x" || comp == "y" || comp == "z")
    {
      c.Component = comp[0] - 'x';
    }
    else
    {
      try
      {
        std::size_t used = 0;
        c.Component = std::stoi(comp, &used);
        if (used != comp.size() || c.Component < 0)
        {
          throw std::invalid_argument(comp);
        }
      }
      catch (const std::exception&)
      {
        throw Error("--color-by",
          "expected [point:|cell:]NAME[:COMPONENT] with COMPONENT 0, 1, ..., x, y, z or "
          "magnitude, got '" +
            spec + "'");
      }
    }
  }
  if (rest.empty())
  {
    throw Error("--color-by", "no array name in '" + spec + "'");
  }
  c.Array = rest;
  return c;
}

vtkDataArray* ColorMapping::findArray(vtkDataSet* data, const ColorBy& spec, bool* cellData)
{
  vtkDataArray* a = nullptr;
  bool cell = false;
  if (data && spec.Where != ColorBy::Association::Cell)
  {
    a = data->GetPointData()->GetArray(spec.Array.c_str());
  }
  if (data && !a && spec.Where != ColorBy::Association::Point)
  {
    a = data->GetCellData()->GetArray(spec.Array.c_str());
    cell = a != nullptr;
  }
  if (!a)
  {
    throw Error("--color-by",
      "no " +
        std::string(spec.Where == ColorBy::Association::Point
                      ? "point "
                      : (spec.Where == ColorBy::Association::Cell ? "cell " : "")) +
        "array '" + spec.Array + "' (the data has: " + (data ? arrayList(data) : "none") + ")");
  }
  if (spec.Component >= a->GetNumberOfComponents())
  {
    throw Error("--color-by",
      "array '" + spec.Array + "' has " + std::to_string(a->GetNumberOfComponents()) +
        " component(s); component " + std::to_string(spec.Component) + " does not exist");
  }
  if (cellData)
  {
    *cellData = cell;
  }
  return a;
}

std::array<double, 2> ColorMapping::dataRange(vtkDataArray* array, int component, bool positiveOnly)
{
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const int nc = array->GetNumberOfComponents();
  const vtkIdType n = array->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double v = 0.0;
    if (nc == 1 || component >= 0)
    {
      v = array->GetComponent(i, nc == 1 ? 0 : component);
    }
    else
    {
      double s = 0.0;
      for (int k = 0; k < nc; ++k)
      {
        const double x = array->GetComponent(i, k);
        s += x * x;
      }
      v = std::sqrt(s);
    }
    if (!std::isfinite(v) || (positiveOnly && !(v > 0.0)))
    {
      continue;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi))
  {
    throw Error(array->GetName() ? array->GetName() : "array",
      positiveOnly ? "has no positive value for a log scale" : "has no finite value");
  }
  return { lo, hi };
}

ColorMapping ColorMapping::make(vtkDataSet* data, const ColorBy& spec)
{
  ColorMapping m;
  vtkDataArray* a = findArray(data, spec, &m.CellData);
  m.Array = spec.Array;
  m.Components = a->GetNumberOfComponents();
  m.Component = m.Components == 1 ? 0 : spec.Component;
  const ColorMap& map = ColorMap::preset(spec.Map);
  if (spec.Range)
  {
    m.Range = *spec.Range;
    if (!(m.Range[0] < m.Range[1]))
    {
      std::ostringstream what;
      what << "the custom range must have min < max, got " << m.Range[0] << " .. " << m.Range[1];
      throw Error("--range", what.str());
    }
  }
  else
  {
    m.Range = dataRange(a, m.Components == 1 ? 0 : spec.Component, spec.LogScale);
  }
  m.Table = map.makeLookupTable(m.Range[0], m.Range[1], spec.LogScale);
  if (map.Categorical)
  {
    // One colour per distinct value (class labels), in increasing order.
    std::map<double, vtkVariant> values;
    const int comp = m.Component >= 0 ? m.Component : 0;
    for (vtkIdType i = 0; i < a->GetNumberOfTuples() && values.size() <= 256; ++i)
    {
      const double v = a->GetComponent(i, comp);
      if (!values.count(v))
      {
        values.emplace(v, a->GetVariantValue(i * a->GetNumberOfComponents() + comp));
      }
    }
    if (values.size() > 256)
    {
      throw Error("--colormap",
        "categorical colours need at most 256 distinct values; array '" + spec.Array +
          "' has more");
    }
    m.Table->IndexedLookupOn();
    for (const auto& [v, variant] : values)
    {
      std::ostringstream label;
      label << v;
      m.Table->SetAnnotation(variant, label.str());
    }
  }
  return m;
}

ColorMapping ColorMapping::apply(vtkMapper* mapper, vtkDataSet* data, const ColorBy& spec)
{
  ColorMapping m = make(data, spec);
  mapper->SetScalarVisibility(true);
  mapper->SetColorModeToMapScalars();
  mapper->SetScalarMode(
    m.CellData ? VTK_SCALAR_MODE_USE_CELL_FIELD_DATA : VTK_SCALAR_MODE_USE_POINT_FIELD_DATA);
  mapper->SelectColorArray(m.Array.c_str());
  if (m.Components > 1)
  {
    if (m.Component < 0)
    {
      m.Table->SetVectorModeToMagnitude();
    }
    else
    {
      m.Table->SetVectorModeToComponent();
      m.Table->SetVectorComponent(m.Component);
    }
  }
  mapper->SetLookupTable(m.Table);
  mapper->UseLookupTableScalarRangeOn();
  mapper->InterpolateScalarsBeforeMappingOn();
  return m;
}

std::string ColorMapping::title() const
{
  if (this->Components <= 1)
  {
    return this->Array;
  }
  return this->Array + "[" +
         (this->Component < 0 ? std::string("magnitude") : std::to_string(this->Component)) + "]";
}

vtkSmartPointer<vtkScalarBarActor> ColorMapping::makeScalarBar() const
{
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(this->Table);
  bar->SetTitle(this->title().c_str());
  bar->SetNumberOfLabels(5);
  bar->SetOrientationToVertical();
  bar->SetLabelFormat("%.4g");
  bar->SetPosition(0.84, 0.1);
  bar->SetWidth(0.14);
  bar->SetHeight(0.8);
  bar->SetMaximumWidthInPixels(110);
  bar->SetTextPad(4);
  bar->GetTitleTextProperty()->SetFontSize(12);
  bar->GetTitleTextProperty()->SetJustificationToRight();
  bar->GetLabelTextProperty()->SetFontSize(11);
  bar->GetTitleTextProperty()->ItalicOff();
  bar->GetLabelTextProperty()->ItalicOff();
  bar->UnconstrainedFontSizeOn();
  return bar;
}
} // namespace parallax
