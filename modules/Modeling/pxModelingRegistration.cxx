// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxModelingRegistration.h"

#include "pxCsgTree.h"
#include "pxError.h"
#include "pxFilterRegistry.h"
#include "pxImplicitShape.h"
#include "pxProceduralSources.h"
#include "pxReaderRegistry.h"
#include "pxSplineSurface.h"
#include "vtkPxBooleanFilter.h"
#include "vtkPxImplicitShapeFunction.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTableBasedClipDataSet.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace parallax
{
namespace
{
using Type = FilterProperty::Type;
using Params = std::map<std::string, std::vector<double>>;

constexpr double Inf = std::numeric_limits<double>::infinity();

vtkSmartPointer<vtkPolyData> triangulate(vtkPolyData* mesh)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(mesh);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(triangles->GetOutput());
  return out;
}

/** The second solid of the "boolean" filter, from its properties. */
vtkSmartPointer<vtkPolyData> booleanOperand(const FilterParameters& p)
{
  const std::string shape = p.string("operand");
  const std::vector<double> c = p.numbers("center");
  const double center[3] = { c[0], c[1], c[2] };
  const int resolution = static_cast<int>(p.number("resolution"));
  if (shape == "sphere")
  {
    return makeCsgSphere(center, p.number("radius"), resolution);
  }
  if (shape == "box")
  {
    const std::vector<double> s = p.numbers("size");
    if (!(s[0] > 0 && s[1] > 0 && s[2] > 0))
    {
      throw Error("filter boolean", "size: the box's edges must be positive");
    }
    const double size[3] = { s[0], s[1], s[2] };
    return makeCsgBox(center, size);
  }
  if (shape == "cylinder")
  {
    return makeCsgCylinder(center, p.number("radius"), p.number("height"), resolution);
  }
  const std::string file = p.string("file");
  if (file.empty())
  {
    throw Error("filter boolean", "operand 'file' needs the property file (a closed mesh)");
  }
  vtkSmartPointer<vtkDataObject> data = ReaderRegistry::instance().read(file);
  auto* poly = vtkPolyData::SafeDownCast(data);
  if (!poly || poly->GetNumberOfPolys() + poly->GetNumberOfStrips() == 0)
  {
    throw Error(file, "holds no surface polygons (a boolean needs a closed mesh)");
  }
  return triangulate(poly);
}

void addFilters()
{
  FilterRegistry& registry = FilterRegistry::instance();
  {
    FilterEntry e;
    e.Name = "boolean";
    e.Label = "Boolean (CSG)";
    e.Help = "Union, intersection or difference of the input (a closed surface) with a second "
             "solid: a sphere, box or cylinder, or a closed mesh file; CGAL corefinement, the "
             "result is closed (Parallax::Modeling). For two scene objects use a \"csg\" object "
             "or Tools > Boolean operation.";
    e.Provider = "Parallax::Modeling";
    e.Properties = {
      FilterProperty::textual("operation",
        "Operation",
        Type::Choice,
        { "union", "intersection", "difference" },
        "union",
        "difference is the input minus the operand"),
      FilterProperty::textual("operand",
        "Second solid",
        Type::Choice,
        { "sphere", "box", "cylinder", "file" },
        "sphere",
        "a primitive or the mesh in 'file'"),
      FilterProperty::numeric(
        "center", "Centre", Type::Vector3, { 0, 0, 0 }, -Inf, Inf, "primitive centre"),
      FilterProperty::numeric(
        "radius", "Radius", Type::Number, { 0.5 }, 1e-12, Inf, "sphere, cylinder"),
      FilterProperty::numeric(
        "size", "Box size", Type::Vector3, { 1, 1, 1 }, -Inf, Inf, "box edges x y z"),
      FilterProperty::numeric(
        "height", "Height", Type::Number, { 1 }, 1e-12, Inf, "cylinder (along z)"),
      FilterProperty::numeric(
        "resolution", "Resolution", Type::Integer, { 48 }, 3, 4096, "sphere, cylinder"),
      FilterProperty::textual("file",
        "Mesh file",
        Type::Text,
        {},
        "",
        "operand 'file': a closed mesh (absolute, or relative to the working folder)"),
      FilterProperty::numeric("exact",
        "Exact constructions",
        Type::Boolean,
        { 1 },
        0,
        1,
        "CGAL Epeck (off: Epick, faster, less robust)"),
      FilterProperty::numeric("check_inputs",
        "Check inputs for self-intersections",
        Type::Boolean,
        { 1 },
        0,
        1,
        "whole-mesh test (off: only near the intersection curve)"),
    };
    e.Create = [](const FilterParameters& p) -> vtkSmartPointer<vtkAlgorithm>
    {
      auto filter = vtkSmartPointer<vtkPxBooleanFilter>::New();
      const std::string op = p.string("operation");
      filter->SetOperation(op == "intersection" ? vtkPxBooleanFilter::INTERSECTION
                           : op == "difference" ? vtkPxBooleanFilter::DIFFERENCE
                                                : vtkPxBooleanFilter::UNION);
      filter->SetExactConstructions(p.number("exact") != 0.0);
      filter->SetCheckSelfIntersections(p.number("check_inputs") != 0.0);
      filter->SetInputDataObject(1, booleanOperand(p));
      return filter;
    };
    registry.add(std::move(e));
  }
  {
    FilterEntry e;
    e.Name = "implicit_clip";
    e.Label = "Clip by implicit shape";
    e.Help = "Keep the part of any dataset inside (or outside) a functional shape given as "
             "JSON (primitives, union/intersection/difference, smooth blends; "
             "docs/user/modeling.md) (Parallax::Modeling).";
    e.Provider = "Parallax::Modeling";
    e.Properties = {
      FilterProperty::textual("shape",
        "Shape (JSON)",
        Type::Text,
        {},
        R"({"primitive": "sphere", "center": [0, 0, 0], "radius": 0.5})",
        "the implicit shape, negative inside"),
      FilterProperty::numeric(
        "inside", "Keep inside", Type::Boolean, { 1 }, 0, 1, "off: keep the outside"),
    };
    e.Create = [](const FilterParameters& p) -> vtkSmartPointer<vtkAlgorithm>
    {
      vtkNew<vtkPxImplicitShapeFunction> function;
      function->SetShape(ImplicitShape::parse(p.string("shape"), "implicit_clip shape"));
      auto clip = vtkSmartPointer<vtkTableBasedClipDataSet>::New();
      clip->SetClipFunction(function);
      clip->SetValue(0.0);
      clip->SetInsideOut(p.number("inside") != 0.0); // keep f < 0, the inside
      return clip;
    };
    registry.add(std::move(e));
  }
}

int resolutionOf(const Params& p, const std::string& source, int most)
{
  const double r = p.at("resolution")[0];
  if (r != std::floor(r) || r > most)
  {
    throw Error("source " + source,
      "resolution: must be a whole number up to " + std::to_string(most) + " (is " +
        std::to_string(r) + ")");
  }
  return static_cast<int>(r);
}

void addSources()
{
  ProceduralSources::add({ "teapot",
                           "Utah teapot: Newell's 32 bicubic Bezier patches, tessellated "
                           "(Parallax::Modeling)",
                           { { "resolution", { 12 }, "quads per patch side", 1 },
                             { "scale", { 1 }, "uniform scale", 1e-9 } } },
    [](const Params& p)
    {
      std::vector<SplinePatch> patches = utahTeapotPatches();
      const double s = p.at("scale")[0];
      for (auto& patch : patches)
      {
        for (auto& q : patch.Points)
        {
          q = { s * q[0], s * q[1], s * q[2] };
        }
      }
      return tessellatePatches(patches, resolutionOf(p, "teapot", 256));
    });
  ProceduralSources::add(
    { "implicit_blend",
      "implicit shape: a sphere smoothly united with a torus around z (polynomial smooth "
      "minimum), contoured (Parallax::Modeling)",
      { { "sphere_radius", { 0.6 }, "sphere radius", 1e-9 },
        { "ring_radius", { 0.8 }, "torus ring radius", 0.0 },
        { "tube_radius", { 0.2 }, "torus tube radius", 1e-9 },
        { "blend", { 0.3 }, "blend radius k (0: sharp union)", 0.0 },
        { "resolution", { 64 }, "grid cells along the longest side", 8 } } },
    [](const Params& p)
    {
      const ImplicitShape sphere = ImplicitShape::sphere({ 0, 0, 0 }, p.at("sphere_radius")[0]);
      const ImplicitShape torus =
        ImplicitShape::torus({ 0, 0, 0 }, p.at("ring_radius")[0], p.at("tube_radius")[0]);
      const double k = p.at("blend")[0];
      const ImplicitShape shape =
        k > 0 ? ImplicitShape::combine(ImplicitShape::Kind::SmoothUnion, sphere, torus, k)
              : ImplicitShape::combine(ImplicitShape::Kind::Union, sphere, torus);
      return contourImplicitShape(shape, resolutionOf(p, "implicit_blend", 1024));
    });
  ProceduralSources::add(
    { "rounded_box",
      "implicit shape: an axis-aligned box with rounded edges (exact signed distance), "
      "contoured (Parallax::Modeling)",
      { { "size", { 1, 1, 1 }, "edge lengths x y z", 1e-9 },
        { "rounding", { 0.1 }, "edge radius (below half the smallest edge)", 0.0 },
        { "resolution", { 48 }, "grid cells along the longest side", 8 } } },
    [](const Params& p)
    {
      const auto& s = p.at("size");
      const double r = p.at("rounding")[0];
      if (2 * r >= std::min({ s[0], s[1], s[2] }))
      {
        throw Error("source rounded_box", "rounding must be below half the smallest edge");
      }
      const ImplicitShape box =
        ImplicitShape::box({ 0, 0, 0 }, { s[0] / 2, s[1] / 2, s[2] / 2 }, r);
      return contourImplicitShape(box, resolutionOf(p, "rounded_box", 1024));
    });
  ProceduralSources::addDescribed({ "csg",
    "a CSG tree (union, intersection, difference of files, primitives, sources and implicit "
    "shapes), evaluated with CGAL's corefinement (Parallax::Modeling)",
    [](const std::string& description, const std::string& subject, const std::string& baseDir)
    { CsgTree::fromJson(description, subject, baseDir); },
    [](const std::string& description, const std::string& subject, const std::string& baseDir)
    { return CsgTree::fromJson(description, subject, baseDir).evaluate(); },
    [](const std::string& description, const std::string& fromDir, const std::string& toDir)
    { return CsgTree::rebaseFiles(description, fromDir, toDir); } });
}
} // namespace

void registerModelingExtensions()
{
  static const bool done = []
  {
    addFilters();
    addSources();
    return true;
  }();
  (void)done;
}

namespace
{
// Also when the library is loaded (Python's "import parallax" loads every module's library):
// vtkPxRegistryFilter and scene files there see these entries without a call.
const bool registeredOnLoad = (registerModelingExtensions(), true);
} // namespace
} // namespace parallax
