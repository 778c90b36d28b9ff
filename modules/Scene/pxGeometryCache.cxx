// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxGeometryCache.h"

#include "pxAlgorithmMonitor.h"
#include "pxError.h"
#include "pxProceduralSources.h"
#include "pxReaderRegistry.h"
#include "pxReporter.h"
#include "pxScene.h"

#include <vtkCompositeDataGeometryFilter.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

#include <filesystem>
#include <sstream>

namespace parallax
{
vtkSmartPointer<vtkPolyData> GeometryCache::toSurface(vtkSmartPointer<vtkDataObject> data)
{
  vtkSmartPointer<vtkPolyData> poly = vtkPolyData::SafeDownCast(data);
  if (!poly)
  {
    poly = vtkSmartPointer<vtkPolyData>::New();
    if (vtkCompositeDataSet::SafeDownCast(data))
    {
      vtkNew<vtkCompositeDataGeometryFilter> geometry;
      geometry->SetInputData(data);
      geometry->Update();
      poly->ShallowCopy(geometry->GetOutput());
    }
    else if (vtkDataSet::SafeDownCast(data))
    {
      vtkNew<vtkDataSetSurfaceFilter> surface;
      surface->SetInputData(data);
      surface->Update();
      poly->ShallowCopy(surface->GetOutput());
    }
  }
  // Meshes without normals get smooth ones (sharp edges kept), so Gouraud/Phong looks right;
  // point clouds and line sets need none.
  if (poly->GetNumberOfPolys() + poly->GetNumberOfStrips() > 0 &&
      !poly->GetPointData()->GetNormals())
  {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(poly);
    normals->SetFeatureAngle(60.0);
    normals->SetSplitting(true);
    normals->ConsistencyOff(); // scans are often not consistently oriented; keep their winding
    normals->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(normals->GetOutput());
    poly = out;
  }
  return poly;
}

vtkSmartPointer<vtkPolyData> GeometryCache::file(const std::string& absolutePath,
  Reporter* reporter)
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    auto it = this->Entries.find(absolutePath);
    if (it != this->Entries.end())
    {
      return it->second;
    }
  }
  // Read outside the lock: other files can load (or be looked up) meanwhile.
  vtkSmartPointer<vtkPolyData> surface =
    toSurface(ReaderRegistry::instance().read(absolutePath, reporter));
  if (surface->GetNumberOfPoints() == 0)
  {
    throw Error(absolutePath, "has no surface to show");
  }
  std::lock_guard<std::mutex> lock(this->Mutex);
  return this->Entries.emplace(absolutePath, surface).first->second;
}

std::string GeometryCache::key(const ObjectSpec& object, const Scene& scene)
{
  std::ostringstream key;
  key.precision(17);
  switch (object.Type)
  {
    case ObjectSpec::Kind::None:
      break;
    case ObjectSpec::Kind::File:
      key << scene.resolvePath(object.File);
      break;
    case ObjectSpec::Kind::Source:
      key << "source:" << object.Source;
      if (!object.Description.empty())
      {
        key << '@' << scene.BaseDir << ':' << object.Description;
      }
      for (const auto& [name, values] : object.Params)
      {
        key << ';' << name;
        for (double v : values)
        {
          key << ',' << v;
        }
      }
      break;
    case ObjectSpec::Kind::Filter:
      key << "filter:" << object.Filter;
      for (const auto& [name, values] : object.FilterParams.Numbers)
      {
        key << ';' << name;
        for (double v : values)
        {
          key << ',' << v;
        }
      }
      for (const auto& [name, value] : object.FilterParams.Strings)
      {
        key << ';' << name << '=' << value.size() << ':' << value;
      }
      for (const auto& input : object.Inputs)
      {
        key << "(" << GeometryCache::key(input, scene) << ")";
      }
      break;
  }
  return key.str();
}

vtkSmartPointer<vtkDataObject> GeometryCache::data(const ObjectSpec& object,
  const Scene& scene,
  Reporter* reporter)
{
  switch (object.Type)
  {
    case ObjectSpec::Kind::None:
      return nullptr;
    case ObjectSpec::Kind::File:
      return ReaderRegistry::instance().read(scene.resolvePath(object.File), reporter);
    case ObjectSpec::Kind::Source:
      if (!object.Description.empty())
      {
        return ProceduralSources::createDescribed(object.Source, object.Description, scene.BaseDir);
      }
      return ProceduralSources::create(object.Source, object.Params);
    case ObjectSpec::Kind::Filter:
    {
      if (object.Inputs.empty())
      {
        throw Error("filter " + object.Filter, "has no input");
      }
      vtkSmartPointer<vtkDataObject> input = data(object.Inputs.front(), scene, reporter);
      return FilterRegistry::instance().apply(object.Filter, object.FilterParams, input, reporter);
    }
  }
  return nullptr;
}

vtkSmartPointer<vtkPolyData> GeometryCache::object(const ObjectSpec& object,
  const Scene& scene,
  Reporter* reporter)
{
  if (object.Type == ObjectSpec::Kind::File)
  {
    return this->file(scene.resolvePath(object.File), reporter);
  }
  if (object.Type == ObjectSpec::Kind::Filter)
  {
    const std::string key = GeometryCache::key(object, scene);
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      auto it = this->Entries.find(key);
      if (it != this->Entries.end())
      {
        return it->second;
      }
    }
    vtkSmartPointer<vtkPolyData> surface = toSurface(data(object, scene, reporter));
    std::lock_guard<std::mutex> lock(this->Mutex);
    return this->Entries.emplace(key, surface).first->second;
  }
  if (object.Type == ObjectSpec::Kind::Source)
  {
    std::ostringstream key;
    key << GeometryCache::key(object, scene);
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      auto it = this->Entries.find(key.str());
      if (it != this->Entries.end())
      {
        return it->second;
      }
    }
    vtkSmartPointer<vtkPolyData> poly = object.Description.empty()
                                          ? ProceduralSources::create(object.Source, object.Params)
                                          : toSurface(ProceduralSources::createDescribed(
                                              object.Source, object.Description, scene.BaseDir));
    std::lock_guard<std::mutex> lock(this->Mutex);
    return this->Entries.emplace(key.str(), poly).first->second;
  }
  return nullptr;
}

bool GeometryCache::contains(const std::string& absolutePath) const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  return this->Entries.count(absolutePath) != 0;
}

void GeometryCache::clear()
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  this->Entries.clear();
}
} // namespace parallax
