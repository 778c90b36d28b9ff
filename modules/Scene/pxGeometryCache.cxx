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

vtkSmartPointer<vtkPolyData> GeometryCache::object(const ObjectSpec& object,
  const std::string& absolutePath,
  Reporter* reporter)
{
  if (object.Type == ObjectSpec::Kind::File)
  {
    return this->file(absolutePath, reporter);
  }
  if (object.Type == ObjectSpec::Kind::Source)
  {
    std::ostringstream key;
    key << "source:" << object.Source;
    for (const auto& [name, values] : object.Params)
    {
      key << ';' << name;
      for (double v : values)
      {
        key << ',' << v;
      }
    }
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      auto it = this->Entries.find(key.str());
      if (it != this->Entries.end())
      {
        return it->second;
      }
    }
    auto poly = ProceduralSources::create(object.Source, object.Params);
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
