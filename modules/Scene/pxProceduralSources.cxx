// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxProceduralSources.h"

#include "pxError.h"

#include <vtkArrowSource.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkDiskSource.h>
#include <vtkNew.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSphereSource.h>
#include <vtkSuperquadricSource.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace parallax
{
namespace
{
using Params = std::map<std::string, std::vector<double>>;

std::vector<double> get(const ProceduralSources::SourceInfo& info,
  const Params& p,
  const std::string& name)
{
  auto it = p.find(name);
  if (it != p.end())
  {
    return it->second;
  }
  for (const auto& d : info.Params)
  {
    if (d.Name == name)
    {
      return d.Default;
    }
  }
  return {};
}
} // namespace

namespace
{
std::vector<ProceduralSources::SourceInfo>& sourceList();

std::map<std::string, ProceduralSources::Factory>& addedFactories()
{
  static std::map<std::string, ProceduralSources::Factory> factories;
  return factories;
}

std::vector<ProceduralSources::DescribedSource>& describedList()
{
  static std::vector<ProceduralSources::DescribedSource> list;
  return list;
}
} // namespace

const std::vector<ProceduralSources::SourceInfo>& ProceduralSources::all()
{
  return sourceList();
}

void ProceduralSources::add(SourceInfo info, Factory factory)
{
  auto& list = sourceList();
  auto same = [&](const SourceInfo& s) { return s.Name == info.Name; };
  list.erase(std::remove_if(list.begin(), list.end(), same), list.end());
  addedFactories()[info.Name] = std::move(factory);
  list.push_back(std::move(info));
}

void ProceduralSources::addDescribed(DescribedSource source)
{
  auto& list = describedList();
  auto same = [&](const DescribedSource& s) { return s.Key == source.Key; };
  list.erase(std::remove_if(list.begin(), list.end(), same), list.end());
  list.push_back(std::move(source));
}

const std::vector<ProceduralSources::DescribedSource>& ProceduralSources::described()
{
  return describedList();
}

const ProceduralSources::DescribedSource* ProceduralSources::findDescribed(const std::string& key)
{
  for (const auto& s : describedList())
  {
    if (s.Key == key)
    {
      return &s;
    }
  }
  return nullptr;
}

vtkSmartPointer<vtkPolyData> ProceduralSources::createDescribed(const std::string& key,
  const std::string& description,
  const std::string& baseDir)
{
  const DescribedSource* source = findDescribed(key);
  if (!source)
  {
    throw Error("source " + key,
      "unknown described source (\"" + key +
        "\" objects need the feature module that provides them, e.g. Parallax::Modeling for csg)");
  }
  return source->Create(description, key, baseDir);
}

namespace
{
std::vector<ProceduralSources::SourceInfo>& sourceList()
{
  static std::vector<ProceduralSources::SourceInfo> sources = {
    { "sphere",
      "UV sphere (vtkSphereSource)",
      { { "radius", { 0.5 }, "radius", 0.0 },
        { "center", { 0, 0, 0 }, "centre", -HUGE_VAL },
        { "theta_resolution", { 48 }, "segments around the axis", 3 },
        { "phi_resolution", { 24 }, "segments from pole to pole", 3 } } },
    { "cube",
      "axis-aligned box (vtkCubeSource)",
      { { "size", { 1, 1, 1 }, "edge lengths x y z", 0.0 },
        { "center", { 0, 0, 0 }, "centre", -HUGE_VAL } } },
    { "cone",
      "cone along +X (vtkConeSource)",
      { { "radius", { 0.5 }, "base radius", 0.0 },
        { "height", { 1 }, "height", 0.0 },
        { "resolution", { 48 }, "segments", 3 } } },
    { "cylinder",
      "cylinder along +Y (vtkCylinderSource)",
      { { "radius", { 0.5 }, "radius", 0.0 },
        { "height", { 1 }, "height", 0.0 },
        { "resolution", { 48 }, "segments", 3 } } },
    { "plane",
      "rectangle in the XY plane, centred (vtkPlaneSource)",
      { { "size", { 1, 1 }, "width and height", 0.0 },
        { "resolution", { 1, 1 }, "subdivisions along x and y", 1 } } },
    { "disk",
      "annulus in the XY plane (vtkDiskSource)",
      { { "inner_radius", { 0.25 }, "inner radius", 0.0 },
        { "outer_radius", { 0.5 }, "outer radius", 0.0 },
        { "resolution", { 48 }, "segments around", 3 } } },
    { "torus",
      "torus around Z (vtkParametricTorus)",
      { { "ring_radius", { 0.5 }, "ring radius", 0.0 },
        { "cross_section_radius", { 0.15 }, "tube radius", 0.0 },
        { "resolution", { 64, 32 }, "segments around ring and tube", 3 } } },
    { "arrow",
      "unit arrow along +X (vtkArrowSource)",
      { { "tip_length", { 0.35 }, "tip length (fraction)", 0.0 },
        { "tip_radius", { 0.1 }, "tip radius (fraction)", 0.0 },
        { "shaft_radius", { 0.03 }, "shaft radius (fraction)", 0.0 },
        { "resolution", { 32 }, "segments", 3 } } },
    { "superquadric",
      "superquadric (vtkSuperquadricSource, Barr 1981)",
      { { "size", { 0.5 }, "overall size", 0.0 },
        { "roundness", { 1, 1 }, "theta and phi roundness", 0.01 },
        { "toroidal", { 0 }, "1 for a toroidal superquadric", 0.0 },
        { "resolution", { 48, 24 }, "theta and phi segments", 3 } } },
  };
  return sources;
}
} // namespace

const ProceduralSources::SourceInfo* ProceduralSources::find(const std::string& name)
{
  for (const auto& s : all())
  {
    if (s.Name == name)
    {
      return &s;
    }
  }
  return nullptr;
}

std::string ProceduralSources::validate(const std::string& name, const Params& params)
{
  const SourceInfo* info = find(name);
  if (!info)
  {
    return "unknown source '" + name + "'";
  }
  for (const auto& [key, value] : params)
  {
    const Param* decl = nullptr;
    for (const auto& d : info->Params)
    {
      if (d.Name == key)
      {
        decl = &d;
      }
    }
    if (!decl)
    {
      std::string names;
      for (const auto& d : info->Params)
      {
        names += (names.empty() ? "" : ", ") + d.Name;
      }
      return "unknown parameter '" + key + "' for " + name + " (expected " + names + ")";
    }
    if (value.size() != decl->Default.size())
    {
      return key + ": expects " + std::to_string(decl->Default.size()) + " value" +
             (decl->Default.size() == 1 ? "" : "s");
    }
    for (double v : value)
    {
      if (v < decl->Min)
      {
        std::ostringstream msg;
        msg << key << ": must be at least " << decl->Min << " (is " << v << ")";
        return msg.str();
      }
    }
  }
  if (name == "disk" &&
      get(*info, params, "inner_radius")[0] >= get(*info, params, "outer_radius")[0])
  {
    return "inner_radius must be smaller than outer_radius";
  }
  return {};
}

vtkSmartPointer<vtkPolyData> ProceduralSources::create(const std::string& name, const Params& p)
{
  const std::string problem = validate(name, p);
  if (!problem.empty())
  {
    throw Error("source " + name, problem);
  }
  const SourceInfo& info = *find(name);
  auto added = addedFactories().find(name);
  if (added != addedFactories().end())
  {
    Params complete;
    for (const auto& d : info.Params)
    {
      complete[d.Name] = get(info, p, d.Name);
    }
    vtkSmartPointer<vtkPolyData> out = added->second(complete);
    if (!out)
    {
      throw Error("source " + name, "the source produced nothing");
    }
    return out;
  }
  auto g = [&](const char* key) { return get(info, p, key); };
  auto res = [&](const char* key, std::size_t i = 0) { return static_cast<int>(g(key)[i]); };
  vtkSmartPointer<vtkPolyDataAlgorithm> source;
  if (name == "sphere")
  {
    vtkNew<vtkSphereSource> s;
    s->SetRadius(g("radius")[0]);
    s->SetCenter(g("center").data());
    s->SetThetaResolution(res("theta_resolution"));
    s->SetPhiResolution(res("phi_resolution"));
    source = s;
  }
  else if (name == "cube")
  {
    vtkNew<vtkCubeSource> s;
    s->SetXLength(g("size")[0]);
    s->SetYLength(g("size")[1]);
    s->SetZLength(g("size")[2]);
    s->SetCenter(g("center").data());
    source = s;
  }
  else if (name == "cone")
  {
    vtkNew<vtkConeSource> s;
    s->SetRadius(g("radius")[0]);
    s->SetHeight(g("height")[0]);
    s->SetResolution(res("resolution"));
    source = s;
  }
  else if (name == "cylinder")
  {
    vtkNew<vtkCylinderSource> s;
    s->SetRadius(g("radius")[0]);
    s->SetHeight(g("height")[0]);
    s->SetResolution(res("resolution"));
    source = s;
  }
  else if (name == "plane")
  {
    vtkNew<vtkPlaneSource> s;
    const double w = g("size")[0] / 2, h = g("size")[1] / 2;
    s->SetOrigin(-w, -h, 0);
    s->SetPoint1(w, -h, 0);
    s->SetPoint2(-w, h, 0);
    s->SetResolution(res("resolution", 0), res("resolution", 1));
    source = s;
  }
  else if (name == "disk")
  {
    vtkNew<vtkDiskSource> s;
    s->SetInnerRadius(g("inner_radius")[0]);
    s->SetOuterRadius(g("outer_radius")[0]);
    s->SetCircumferentialResolution(res("resolution"));
    source = s;
  }
  else if (name == "torus")
  {
    vtkNew<vtkParametricTorus> torus;
    torus->SetRingRadius(g("ring_radius")[0]);
    torus->SetCrossSectionRadius(g("cross_section_radius")[0]);
    vtkNew<vtkParametricFunctionSource> s;
    s->SetParametricFunction(torus);
    s->SetUResolution(res("resolution", 0));
    s->SetVResolution(res("resolution", 1));
    s->SetScalarModeToNone();
    source = s;
  }
  else if (name == "arrow")
  {
    vtkNew<vtkArrowSource> s;
    s->SetTipLength(g("tip_length")[0]);
    s->SetTipRadius(g("tip_radius")[0]);
    s->SetShaftRadius(g("shaft_radius")[0]);
    s->SetTipResolution(res("resolution"));
    s->SetShaftResolution(res("resolution"));
    source = s;
  }
  else
  {
    vtkNew<vtkSuperquadricSource> s;
    s->SetSize(g("size")[0]);
    s->SetThetaRoundness(g("roundness")[0]);
    s->SetPhiRoundness(g("roundness")[1]);
    s->SetToroidal(g("toroidal")[0] != 0.0);
    s->SetThetaResolution(res("resolution", 0));
    s->SetPhiResolution(res("resolution", 1));
    source = s;
  }
  // Smooth normals with feature edges kept sharp (cube, cone base), as users expect.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(source->GetOutputPort());
  normals->SetFeatureAngle(50.0);
  normals->Update();
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(normals->GetOutput());
  return out;
}
} // namespace parallax
