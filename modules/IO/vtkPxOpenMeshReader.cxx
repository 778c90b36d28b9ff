// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxOpenMeshReader.h"

// MeshIO must be included before any mesh kernel (OpenMesh's documented rule).
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <mutex>

vtkStandardNewMacro(vtkPxOpenMeshReader);

namespace
{
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;
// OpenMesh's IO manager and its log streams are process-wide singletons.
std::mutex openMeshMutex;
}

vtkPxOpenMeshReader::vtkPxOpenMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkPxOpenMeshReader::~vtkPxOpenMeshReader() = default;

void vtkPxOpenMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}

int vtkPxOpenMeshReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (this->FileName.empty())
  {
    vtkErrorMacro("No file name was set");
    return 0;
  }

  PolyMesh mesh;
  mesh.request_vertex_normals();
  mesh.request_vertex_colors();
  OpenMesh::IO::Options options;
  options += OpenMesh::IO::Options::VertexNormal;
  options += OpenMesh::IO::Options::VertexColor;
  bool ok = false;
  {
    std::lock_guard<std::mutex> lock(openMeshMutex);
    omerr().disable();
    omlog().disable();
    ok = OpenMesh::IO::read_mesh(mesh, this->FileName, options);
    omerr().enable();
    omlog().enable();
  }
  if (!ok)
  {
    vtkErrorMacro("OpenMesh could not parse " << this->FileName);
    return 0;
  }
  this->UpdateProgress(0.5);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.n_vertices()));
  for (const auto vh : mesh.vertices())
  {
    const auto& p = mesh.point(vh);
    points->SetPoint(vh.idx(), p[0], p[1], p[2]);
  }

  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(static_cast<vtkIdType>(mesh.n_faces()), 3);
  std::vector<vtkIdType> ids;
  for (const auto fh : mesh.faces())
  {
    ids.clear();
    for (const auto vh : mesh.fv_range(fh))
    {
      ids.push_back(vh.idx());
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }

  output->SetPoints(points);
  output->SetPolys(polys);

  if (options.check(OpenMesh::IO::Options::VertexNormal))
  {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.n_vertices()));
    for (const auto vh : mesh.vertices())
    {
      const auto& n = mesh.normal(vh);
      normals->SetTuple3(vh.idx(), n[0], n[1], n[2]);
    }
    output->GetPointData()->SetNormals(normals);
  }
  if (options.check(OpenMesh::IO::Options::VertexColor))
  {
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("Colors");
    colors->SetNumberOfComponents(3);
    colors->SetNumberOfTuples(static_cast<vtkIdType>(mesh.n_vertices()));
    for (const auto vh : mesh.vertices())
    {
      const auto& c = mesh.color(vh);
      colors->SetTuple3(vh.idx(), c[0], c[1], c[2]);
    }
    output->GetPointData()->SetScalars(colors);
  }
  this->UpdateProgress(1.0);
  return 1;
}
