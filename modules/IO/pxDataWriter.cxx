// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDataWriter.h"

#include "pxAtomicFile.h"
#include "pxError.h"
#include "pxReaderRegistry.h"

#include <vtkAppendFilter.h>
#include <vtkCompositeDataGeometryFilter.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkGenericDataObjectWriter.h>
#include <vtkHyperTreeGrid.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLHyperTreeGridWriter.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkXMLWriter.h>

namespace parallax
{
namespace
{
vtkSmartPointer<vtkPolyData> surfaceOf(vtkDataObject* data)
{
  if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    return poly;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkNew<vtkCompositeDataGeometryFilter> geometry;
    geometry->SetInputData(data);
    geometry->Update();
    out->ShallowCopy(geometry->GetOutput());
  }
  else if (vtkDataSet::SafeDownCast(data))
  {
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(data);
    surface->Update();
    out->ShallowCopy(surface->GetOutput());
  }
  else
  {
    return nullptr;
  }
  return out;
}

vtkSmartPointer<vtkPolyData> trianglesOf(vtkPolyData* poly)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(poly);
  triangles->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(triangles->GetOutput());
  return out;
}

template<typename Writer>
void run(Writer* writer, const std::string& path, const std::string& temp)
{
  writer->SetFileName(temp.c_str());
  if (writer->Write() != 1)
  {
    throw Error(path, "the VTK writer failed (disk full or not writable?)");
  }
}

void runXml(vtkXMLWriter* writer, const std::string& path, const std::string& temp)
{
  writer->SetFileName(temp.c_str());
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1)
  {
    throw Error(path, "the VTK writer failed (disk full or not writable?)");
  }
}
} // namespace

std::vector<std::string> DataWriter::extensions()
{
  return { ".htg", ".obj", ".ply", ".stl", ".vti", ".vtk", ".vtp", ".vtu" };
}

void DataWriter::write(vtkDataObject* data, const std::string& path)
{
  if (!data)
  {
    throw Error(path, "nothing to write");
  }
  const std::string ext = ReaderRegistry::extensionOf(path);
  const std::string type = data->GetClassName();
  if (ext == ".vtp" || ext == ".stl" || ext == ".ply" || ext == ".obj")
  {
    vtkSmartPointer<vtkPolyData> poly = surfaceOf(data);
    if (!poly)
    {
      throw Error(path, "a " + type + " has no surface to write as " + ext);
    }
    writeFileAtomically(path,
      [&](const std::string& temp)
      {
        if (ext == ".vtp")
        {
          vtkNew<vtkXMLPolyDataWriter> w;
          w->SetInputData(poly);
          runXml(w, path, temp);
        }
        else if (ext == ".stl")
        {
          vtkNew<vtkSTLWriter> w;
          w->SetInputData(trianglesOf(poly));
          w->SetFileTypeToBinary();
          run(w.Get(), path, temp);
        }
        else if (ext == ".ply")
        {
          vtkNew<vtkPLYWriter> w;
          w->SetInputData(poly);
          w->SetFileTypeToBinary();
          run(w.Get(), path, temp);
        }
        else
        {
          vtkNew<vtkOBJWriter> w;
          w->SetInputData(poly);
          w->SetFileName(temp.c_str());
          if (w->Write() != 1)
          {
            throw Error(path, "the VTK writer failed (disk full or not writable?)");
          }
        }
      });
    return;
  }
  if (ext == ".vtu")
  {
    auto* set = vtkDataSet::SafeDownCast(data);
    if (!set)
    {
      throw Error(path, "a " + type + " cannot be written as an unstructured grid (.vtu)");
    }
    vtkSmartPointer<vtkUnstructuredGrid> grid = vtkUnstructuredGrid::SafeDownCast(data);
    if (!grid)
    {
      vtkNew<vtkAppendFilter> append;
      append->AddInputData(set);
      append->Update();
      grid = append->GetOutput();
    }
    writeFileAtomically(path,
      [&](const std::string& temp)
      {
        vtkNew<vtkXMLUnstructuredGridWriter> w;
        w->SetInputData(grid);
        runXml(w, path, temp);
      });
    return;
  }
  if (ext == ".vti")
  {
    auto* image = vtkImageData::SafeDownCast(data);
    if (!image)
    {
      throw Error(path, "only image data can be written as .vti (this is a " + type + ")");
    }
    writeFileAtomically(path,
      [&](const std::string& temp)
      {
        vtkNew<vtkXMLImageDataWriter> w;
        w->SetInputData(image);
        runXml(w, path, temp);
      });
    return;
  }
  if (ext == ".htg")
  {
    auto* htg = vtkHyperTreeGrid::SafeDownCast(data);
    if (!htg)
    {
      throw Error(
        path, "only hyper tree grids (octrees) can be written as .htg (this is a " + type + ")");
    }
    writeFileAtomically(path,
      [&](const std::string& temp)
      {
        vtkNew<vtkXMLHyperTreeGridWriter> w;
        w->SetInputData(htg);
        w->SetFileName(temp.c_str());
        // Binary, not appended: VTK 9.1's appended hyper tree grid writer corrupts the header.
        w->SetDataModeToBinary();
        if (w->Write() != 1)
        {
          throw Error(path, "the VTK writer failed (disk full or not writable?)");
        }
      });
    return;
  }
  if (ext == ".vtk")
  {
    writeFileAtomically(path,
      [&](const std::string& temp)
      {
        vtkNew<vtkGenericDataObjectWriter> w;
        w->SetInputData(data);
        w->SetFileTypeToBinary();
        run(w.Get(), path, temp);
      });
    return;
  }
  std::string known;
  for (const auto& e : extensions())
  {
    known += (known.empty() ? "" : " ") + e;
  }
  throw Error(path, "cannot write '" + ext + "' files (known: " + known + ")");
}
} // namespace parallax
