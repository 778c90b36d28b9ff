// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxFilterRegistry.h"

#include "pxAlgorithmMonitor.h"
#include "pxError.h"

#include <vtkAlgorithm.h>
#include <vtkArrowSource.h>
#include <vtkContourFilter.h>
#include <vtkCutter.h>
#include <vtkDataObject.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkElevationFilter.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkOutlineFilter.h>
#include <vtkPlane.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkShrinkFilter.h>
#include <vtkTableBasedClipDataSet.h>
#include <vtkThreshold.h>
#include <vtkTriangleFilter.h>
#include <vtkTrivialProducer.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace parallax
{
double FilterParameters::number(const std::string& name, double fallback) const
{
  auto it = this->Numbers.find(name);
  return it == this->Numbers.end() || it->second.empty() ? fallback : it->second.front();
}

std::vector<double> FilterParameters::numbers(const std::string& name) const
{
  auto it = this->Numbers.find(name);
  return it == this->Numbers.end() ? std::vector<double>{} : it->second;
}

std::string FilterParameters::string(const std::string& name) const
{
  auto it = this->Strings.find(name);
  return it == this->Strings.end() ? std::string() : it->second;
}

const char* filterPropertyTypeName(FilterProperty::Type type)
{
  switch (type)
  {
    case FilterProperty::Type::Number:
      return "number";
    case FilterProperty::Type::Integer:
      return "integer";
    case FilterProperty::Type::Boolean:
      return "boolean";
    case FilterProperty::Type::Vector3:
      return "vector3";
    case FilterProperty::Type::Choice:
      return "choice";
    case FilterProperty::Type::Text:
      return "text";
  }
  return "number";
}

const FilterProperty* FilterEntry::property(const std::string& name) const
{
  for (const auto& p : this->Properties)
  {
    if (p.Name == name)
    {
      return &p;
    }
  }
  return nullptr;
}

FilterProperty FilterProperty::numeric(std::string name,
  std::string label,
  Type kind,
  std::vector<double> value,
  double lo,
  double hi,
  std::string help)
{
  FilterProperty p;
  p.Name = std::move(name);
  p.Label = std::move(label);
  p.Kind = kind;
  p.Default = std::move(value);
  p.Minimum = lo;
  p.Maximum = hi;
  p.Help = std::move(help);
  return p;
}

FilterProperty FilterProperty::textual(std::string name,
  std::string label,
  Type kind,
  std::vector<std::string> choices,
  std::string value,
  std::string help)
{
  FilterProperty p;
  p.Name = std::move(name);
  p.Label = std::move(label);
  p.Kind = kind;
  p.Choices = std::move(choices);
  p.DefaultText = std::move(value);
  p.Help = std::move(help);
  return p;
}

namespace
{
using Type = FilterProperty::Type;
constexpr double Unbounded = std::numeric_limits<double>::infinity();

FilterProperty number(std::string name,
  std::string label,
  double value,
  double lo,
  double hi,
  std::string help)
{
  return FilterProperty::numeric(
    std::move(name), std::move(label), Type::Number, { value }, lo, hi, std::move(help));
}

FilterProperty integer(std::string name,
  std::string label,
  int value,
  int lo,
  int hi,
  std::string help)
{
  return FilterProperty::numeric(std::move(name),
    std::move(label),
    Type::Integer,
    { static_cast<double>(value) },
    lo,
    hi,
    std::move(help));
}

FilterProperty boolean(std::string name, std::string label, bool value, std::string help)
{
  return FilterProperty::numeric(
    std::move(name), std::move(label), Type::Boolean, { value ? 1.0 : 0.0 }, 0, 1, std::move(help));
}

FilterProperty vector3(std::string name,
  std::string label,
  std::vector<double> value,
  std::string help)
{
  return FilterProperty::numeric(std::move(name),
    std::move(label),
    Type::Vector3,
    std::move(value),
    -Unbounded,
    Unbounded,
    std::move(help));
}

FilterProperty text(std::string name, std::string label, std::string value, std::string help)
{
  return FilterProperty::textual(
    std::move(name), std::move(label), Type::Text, {}, std::move(value), std::move(help));
}

FilterProperty choice(std::string name,
  std::string label,
  std::vector<std::string> choices,
  std::string help)
{
  std::string first = choices.front();
  return FilterProperty::textual(std::move(name),
    std::move(label),
    Type::Choice,
    std::move(choices),
    std::move(first),
    std::move(help));
}

vtkSmartPointer<vtkPlane> plane(const FilterParameters& p)
{
  auto plane = vtkSmartPointer<vtkPlane>::New();
  const auto o = p.numbers("origin");
  const auto n = p.numbers("normal");
  plane->SetOrigin(o[0], o[1], o[2]);
  plane->SetNormal(n[0], n[1], n[2]);
  return plane;
}

/** The array to use: "" = the active scalars; "point:NAME" or "cell:NAME" or "NAME" (point). */
void selectArray(vtkAlgorithm* algorithm, const std::string& array)
{
  if (array.empty())
  {
    return;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name = array;
  if (name.rfind("cell:", 0) == 0)
  {
    association = vtkDataObject::FIELD_ASSOCIATION_CELLS;
    name = name.substr(5);
  }
  else if (name.rfind("point:", 0) == 0)
  {
    name = name.substr(6);
  }
  algorithm->SetInputArrayToProcess(0, 0, 0, association, name.c_str());
}
} // namespace

FilterRegistry& FilterRegistry::instance()
{
  static FilterRegistry registry = []
  {
    FilterRegistry r;
    registerBuiltins(r);
    return r;
  }();
  return registry;
}

void FilterRegistry::registerBuiltins(FilterRegistry& registry)
{
  const std::string arrayHelp =
    "Array: empty for the active scalars, NAME or point:NAME for a point array, cell:NAME for a "
    "cell array";
  registry.add({ "clip",
    "Clip by plane",
    "Keep the part of the data on the normal's side of a plane (vtkTableBasedClipDataSet)",
    { vector3("origin", "Origin", { 0, 0, 0 }, "A point on the plane"),
      vector3("normal", "Normal", { 1, 0, 0 }, "The plane's normal (kept side)"),
      boolean("invert", "Invert", false, "Keep the other side") },
    [](const FilterParameters& p)
    {
      vtkNew<vtkTableBasedClipDataSet> clip;
      clip->SetClipFunction(plane(p));
      clip->SetInsideOut(p.number("invert") != 0.0);
      return vtkSmartPointer<vtkAlgorithm>(clip.Get());
    } });
  registry.add({ "slice",
    "Slice",
    "Cut the data with a plane; the result is the intersection (vtkCutter)",
    { vector3("origin", "Origin", { 0, 0, 0 }, "A point on the plane"),
      vector3("normal", "Normal", { 0, 0, 1 }, "The plane's normal") },
    [](const FilterParameters& p)
    {
      vtkNew<vtkCutter> cut;
      cut->SetCutFunction(plane(p));
      return vtkSmartPointer<vtkAlgorithm>(cut.Get());
    } });
  registry.add({ "threshold",
    "Threshold",
    "Keep the cells whose values pass (vtkThreshold; every point of a cell must pass)",
    { choice("method",
        "Method",
        { "between", "below", "above" },
        "between: lower <= v <= upper; below: v <= lower; above: v >= upper"),
      number("lower", "Lower", 0.0, -1e300, 1e300, "Lowest value kept"),
      number("upper", "Upper", 1.0, -1e300, 1e300, "Highest value kept"),
      text("array", "Array", "", arrayHelp) },
    [](const FilterParameters& p)
    {
      vtkNew<vtkThreshold> threshold;
      threshold->SetLowerThreshold(p.number("lower"));
      threshold->SetUpperThreshold(p.number("upper"));
      const std::string method = p.string("method");
      threshold->SetThresholdFunction(method == "below"   ? vtkThreshold::THRESHOLD_LOWER
                                      : method == "above" ? vtkThreshold::THRESHOLD_UPPER
                                                          : vtkThreshold::THRESHOLD_BETWEEN);
      selectArray(threshold, p.string("array"));
      return vtkSmartPointer<vtkAlgorithm>(threshold.Get());
    } });
  registry.add({ "contour",
    "Iso-contour",
    "Iso-surface (volumes: marching cubes by flying edges) or iso-lines at a value",
    { number("value", "Value", 0.5, -1e300, 1e300, "The iso-value"),
      text("array", "Array", "", arrayHelp),
      boolean("normals", "Normals", true, "Compute normals (volumes)") },
    [](const FilterParameters& p)
    {
      // Flying edges needs image data; vtkContourFilter handles every other dataset and
      // itself delegates image data to a fast path, so it is the one factory for both.
      vtkNew<vtkContourFilter> contour;
      contour->SetValue(0, p.number("value"));
      contour->SetComputeNormals(p.number("normals") != 0.0);
      selectArray(contour, p.string("array"));
      return vtkSmartPointer<vtkAlgorithm>(contour.Get());
    } });
  registry.add({ "decimate",
    "Decimate",
    "Reduce the triangle count by quadric error decimation (vtkQuadricDecimation): the seed's "
    "trade-off between polygon count and speed",
    { number("reduction", "Reduction", 0.9, 0.0, 0.999, "Fraction of triangles removed") },
    [](const FilterParameters& p)
    {
      vtkNew<vtkQuadricDecimation> decimate;
      decimate->SetTargetReduction(p.number("reduction"));
      decimate->VolumePreservationOn();
      return vtkSmartPointer<vtkAlgorithm>(decimate.Get());
    } });
  registry.add({ "smooth",
    "Smooth",
    "Windowed-sinc smoothing of a surface (vtkWindowedSincPolyDataFilter)",
    { integer("iterations", "Iterations", 20, 1, 1000, "Smoothing iterations"),
      number("passband", "Pass band", 0.1, 0.0001, 2.0, "Smaller smooths more") },
    [](const FilterParameters& p)
    {
      vtkNew<vtkWindowedSincPolyDataFilter> smooth;
      smooth->SetNumberOfIterations(static_cast<int>(p.number("iterations")));
      smooth->SetPassBand(p.number("passband"));
      smooth->NormalizeCoordinatesOn();
      return vtkSmartPointer<vtkAlgorithm>(smooth.Get());
    } });
  registry.add({ "normals",
    "Normals",
    "Vertex normals (vtkPolyDataNormals), split at sharp edges",
    { number("feature_angle", "Feature angle", 30.0, 0.0, 180.0, "Degrees; sharper edges split"),
      boolean("splitting", "Split sharp edges", true, "Duplicate points along sharp edges") },
    [](const FilterParameters& p)
    {
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetFeatureAngle(p.number("feature_angle"));
      normals->SetSplitting(p.number("splitting") != 0.0);
      return vtkSmartPointer<vtkAlgorithm>(normals.Get());
    } });
  registry.add({ "outline",
    "Outline",
    "The bounding box as lines (vtkOutlineFilter)",
    {},
    [](const FilterParameters&)
    { return vtkSmartPointer<vtkAlgorithm>(vtkSmartPointer<vtkOutlineFilter>::New()); } });
  registry.add({ "extract_surface",
    "Extract surface",
    "The outer surface of any dataset (vtkDataSetSurfaceFilter)",
    {},
    [](const FilterParameters&)
    { return vtkSmartPointer<vtkAlgorithm>(vtkSmartPointer<vtkDataSetSurfaceFilter>::New()); } });
  registry.add({ "shrink",
    "Shrink",
    "Shrink every cell towards its centre (vtkShrinkFilter)",
    { number("factor", "Factor", 0.8, 0.0, 1.0, "1 keeps the cells as they are") },
    [](const FilterParameters& p)
    {
      vtkNew<vtkShrinkFilter> shrink;
      shrink->SetShrinkFactor(p.number("factor"));
      return vtkSmartPointer<vtkAlgorithm>(shrink.Get());
    } });
  registry.add({ "elevation",
    "Elevation",
    "Scalars from the projection onto a line from low to high (vtkElevationFilter), in [0, 1]",
    { vector3("low", "Low point", { 0, 0, 0 }, "Gets the value 0"),
      vector3("high", "High point", { 0, 0, 1 }, "Gets the value 1") },
    [](const FilterParameters& p)
    {
      vtkNew<vtkElevationFilter> elevation;
      const auto lo = p.numbers("low");
      const auto hi = p.numbers("high");
      elevation->SetLowPoint(lo[0], lo[1], lo[2]);
      elevation->SetHighPoint(hi[0], hi[1], hi[2]);
      return vtkSmartPointer<vtkAlgorithm>(elevation.Get());
    } });
  registry.add({ "glyph",
    "Glyphs",
    "Arrows at the points, oriented and scaled by a vector array (vtkGlyph3D)",
    { number("scale", "Scale", 1.0, 0.0, 1e300, "Arrow length for a vector of length 1"),
      text("array", "Vectors", "", "Vector array: empty for the active vectors, or NAME") },
    [](const FilterParameters& p)
    {
      vtkNew<vtkGlyph3D> glyph;
      vtkNew<vtkArrowSource> arrow;
      glyph->SetSourceConnection(arrow->GetOutputPort());
      glyph->SetScaleFactor(p.number("scale"));
      glyph->SetVectorModeToUseVector();
      glyph->SetScaleModeToScaleByVector();
      glyph->OrientOn();
      if (!p.string("array").empty())
      {
        glyph->SetInputArrayToProcess(
          1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, p.string("array").c_str());
      }
      return vtkSmartPointer<vtkAlgorithm>(glyph.Get());
    } });
}

void FilterRegistry::add(FilterEntry entry)
{
  auto it = std::find_if(this->Entries.begin(),
    this->Entries.end(),
    [&](const FilterEntry& e) { return e.Name == entry.Name; });
  if (it != this->Entries.end())
  {
    *it = std::move(entry);
  }
  else
  {
    this->Entries.push_back(std::move(entry));
  }
}

const FilterEntry* FilterRegistry::find(const std::string& name) const
{
  for (const auto& e : this->Entries)
  {
    if (e.Name == name)
    {
      return &e;
    }
  }
  return nullptr;
}

std::string FilterRegistry::validate(const std::string& name,
  const FilterParameters& parameters) const
{
  const FilterEntry* entry = this->find(name);
  if (!entry)
  {
    std::string names;
    for (const auto& e : this->Entries)
    {
      names += (names.empty() ? "" : ", ") + e.Name;
    }
    return "unknown filter '" + name + "' (expected one of: " + names + ")";
  }
  auto known = [&](const std::string& property)
  {
    std::string names;
    for (const auto& p : entry->Properties)
    {
      names += (names.empty() ? "" : ", ") + p.Name;
    }
    return "filter '" + name + "' has no property '" + property + "'" +
           (names.empty() ? " (it has none)" : " (it has: " + names + ")");
  };
  for (const auto& [key, values] : parameters.Numbers)
  {
    const FilterProperty* p = entry->property(key);
    if (!p)
    {
      return known(key);
    }
    if (p->Kind == Type::Text || p->Kind == Type::Choice)
    {
      return "property '" + key + "' of filter '" + name + "' is text, not a number";
    }
    const std::size_t expected = p->Kind == Type::Vector3 ? 3 : 1;
    if (values.size() != expected)
    {
      return "property '" + key + "' of filter '" + name + "' takes " + std::to_string(expected) +
             (expected == 1 ? " number" : " numbers") + ", got " + std::to_string(values.size());
    }
    for (double v : values)
    {
      if (!std::isfinite(v))
      {
        return "property '" + key + "' of filter '" + name + "' must be finite";
      }
      if (v < p->Minimum || v > p->Maximum)
      {
        std::ostringstream s;
        s << "property '" << key << "' of filter '" << name << "' must lie in [" << p->Minimum
          << ", " << p->Maximum << "], got " << v;
        return s.str();
      }
      if ((p->Kind == Type::Integer || p->Kind == Type::Boolean) && v != std::floor(v))
      {
        return "property '" + key + "' of filter '" + name + "' must be a whole number";
      }
    }
    if (p->Kind == Type::Vector3 && key == "normal" &&
        values[0] * values[0] + values[1] * values[1] + values[2] * values[2] == 0.0)
    {
      return "property 'normal' of filter '" + name + "' must not be the zero vector";
    }
  }
  for (const auto& [key, value] : parameters.Strings)
  {
    const FilterProperty* p = entry->property(key);
    if (!p)
    {
      return known(key);
    }
    if (p->Kind != Type::Text && p->Kind != Type::Choice)
    {
      return "property '" + key + "' of filter '" + name + "' is a " +
             filterPropertyTypeName(p->Kind) + ", not text";
    }
    if (p->Kind == Type::Choice &&
        std::find(p->Choices.begin(), p->Choices.end(), value) == p->Choices.end())
    {
      std::string names;
      for (const auto& c : p->Choices)
      {
        names += (names.empty() ? "" : ", ") + c;
      }
      return "property '" + key + "' of filter '" + name + "': '" + value +
             "' is not one of: " + names;
    }
  }
  return "";
}

FilterParameters FilterRegistry::complete(const std::string& name,
  const FilterParameters& parameters) const
{
  FilterParameters out = parameters;
  if (const FilterEntry* entry = this->find(name))
  {
    for (const auto& p : entry->Properties)
    {
      if (p.Kind == Type::Text || p.Kind == Type::Choice)
      {
        out.Strings.emplace(p.Name, p.DefaultText);
      }
      else
      {
        out.Numbers.emplace(p.Name, p.Default);
      }
    }
  }
  return out;
}

void FilterRegistry::parseAssignment(const std::string& filter,
  const std::string& assignment,
  FilterParameters& parameters) const
{
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
  {
    throw Error("--set " + assignment, "expected NAME=VALUE");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const FilterEntry* entry = this->find(filter);
  if (!entry)
  {
    throw Error(filter, this->validate(filter, {}));
  }
  const FilterProperty* p = entry->property(key);
  if (!p)
  {
    FilterParameters probe;
    probe.Strings[key] = value;
    throw Error("--set " + assignment, this->validate(filter, probe));
  }
  if (p->Kind == Type::Text || p->Kind == Type::Choice)
  {
    parameters.Strings[key] = value;
    return;
  }
  if (p->Kind == Type::Boolean)
  {
    if (value == "true" || value == "on" || value == "yes" || value == "1")
    {
      parameters.Numbers[key] = { 1.0 };
      return;
    }
    if (value == "false" || value == "off" || value == "no" || value == "0")
    {
      parameters.Numbers[key] = { 0.0 };
      return;
    }
    throw Error("--set " + assignment, "expected true or false");
  }
  std::vector<double> values;
  std::stringstream in(value);
  std::string item;
  while (std::getline(in, item, ','))
  {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0')
    {
      throw Error("--set " + assignment, "'" + item + "' is not a number");
    }
    values.push_back(v);
  }
  parameters.Numbers[key] = values;
}

vtkSmartPointer<vtkDataObject> FilterRegistry::apply(const std::string& name,
  const FilterParameters& parameters,
  vtkDataObject* input,
  Reporter* reporter) const
{
  const std::string problem = this->validate(name, parameters);
  if (!problem.empty())
  {
    throw Error("filter " + name, problem);
  }
  if (!input)
  {
    throw Error("filter " + name, "no input data");
  }
  const FilterEntry* entry = this->find(name);
  vtkSmartPointer<vtkAlgorithm> algorithm;
  try
  {
    algorithm = entry->Create(this->complete(name, parameters));
  }
  catch (const Error&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    // A plugin's factory (a Python script that fails on first use names itself and the line).
    throw Error("filter " + name, e.what());
  }
  if (!algorithm)
  {
    throw Error("filter " + name, "the filter's factory returned nothing");
  }
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(input);
  // Decimation works on triangles only: triangulate polygonal input first.
  vtkNew<vtkTriangleFilter> triangles;
  if (name == "decimate")
  {
    triangles->SetInputConnection(producer->GetOutputPort());
    algorithm->SetInputConnection(0, triangles->GetOutputPort());
  }
  else
  {
    algorithm->SetInputConnection(0, producer->GetOutputPort());
  }
  AlgorithmMonitor monitor(algorithm, reporter, entry->Label);
  algorithm->Update();
  if (monitor.aborted())
  {
    throw Error("filter " + name, "cancelled");
  }
  if (!monitor.errors().empty())
  {
    throw Error("filter " + name, monitor.firstError());
  }
  vtkDataObject* output = algorithm->GetOutputDataObject(0);
  if (!output)
  {
    throw Error("filter " + name, "the filter produced no output");
  }
  vtkSmartPointer<vtkDataObject> copy;
  copy.TakeReference(output->NewInstance());
  copy->ShallowCopy(output);
  return copy;
}
} // namespace parallax
