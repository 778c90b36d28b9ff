// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxCollisionFilter.h"

#include "pxCollisionMesh.h"
#include "pxMeshFile.h"
#include "pxNarrowPhase.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>

#include <exception>

vtkStandardNewMacro(vtkPxCollisionFilter);
vtkCxxSetObjectMacro(vtkPxCollisionFilter, Matrix0, vtkMatrix4x4);
vtkCxxSetObjectMacro(vtkPxCollisionFilter, Matrix1, vtkMatrix4x4);

namespace
{
parallax::Pose poseOf(vtkMatrix4x4* m)
{
  parallax::Pose pose;
  if (!m)
  {
    return pose;
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      pose.R[static_cast<std::size_t>(3 * i + j)] = m->GetElement(i, j);
    }
    pose.T[static_cast<std::size_t>(i)] = m->GetElement(i, 3);
  }
  return pose;
}

/** Triangulated copy of input with polygons only (the cell order the flags refer to). */
vtkSmartPointer<vtkPolyData> triangulate(vtkPolyData* input)
{
  vtkNew<vtkPolyData> polys;
  polys->SetPoints(input->GetPoints());
  polys->SetPolys(input->GetPolys());
  polys->SetStrips(input->GetStrips());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(polys);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkSmartPointer<vtkPolyData> out = triangles->GetOutput();
  return out;
}
} // namespace

vtkPxCollisionFilter::vtkPxCollisionFilter()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
}

vtkPxCollisionFilter::~vtkPxCollisionFilter()
{
  this->SetMatrix0(nullptr);
  this->SetMatrix1(nullptr);
}

vtkMTimeType vtkPxCollisionFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkMatrix4x4* m : { this->Matrix0, this->Matrix1 })
  {
    if (m)
    {
      t = std::max(t, m->GetMTime());
    }
  }
  return t;
}

int vtkPxCollisionFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkPxCollisionFilter::RequestData(vtkInformation*,
  vtkInformationVector** inputs,
  vtkInformationVector* outputs)
{
  vtkPolyData* in[2] = { vtkPolyData::GetData(inputs[0]), vtkPolyData::GetData(inputs[1]) };
  vtkPolyData* out[2] = { vtkPolyData::GetData(outputs, 0), vtkPolyData::GetData(outputs, 1) };
  vtkPolyData* contacts = vtkPolyData::GetData(outputs, 2);
  this->Collide = false;
  this->Contained = false;
  this->NumberOfPairs = 0;
  if (!in[0] || !in[1])
  {
    vtkErrorMacro("two polygonal inputs are required");
    return 0;
  }
  try
  {
    const parallax::Pose pose[2] = { poseOf(this->Matrix0), poseOf(this->Matrix1) };
    for (const auto& p : pose)
    {
      if (p.orthonormalityError() > 1e-6)
      {
        vtkErrorMacro("the matrices must be rigid (rotation and translation)");
        return 0;
      }
    }
    vtkSmartPointer<vtkPolyData> tri[2] = { triangulate(in[0]), triangulate(in[1]) };
    const parallax::CollisionMesh a(parallax::meshFromPolyData(tri[0]), "input 0");
    const parallax::CollisionMesh b(parallax::meshFromPolyData(tri[1]), "input 1");
    parallax::NarrowPhaseOptions options;
    options.ComputeContacts = this->ComputeContacts;
    const parallax::MeshContact c = parallax::collide(a, pose[0], b, pose[1], options);
    this->Collide = c.Collide;
    this->Contained = c.Kind == parallax::ContactKind::FirstInsideSecond ||
                      c.Kind == parallax::ContactKind::SecondInsideFirst;
    this->NumberOfPairs = static_cast<vtkIdType>(c.TrianglePairs.size());
    for (int k = 0; k < 2; ++k)
    {
      out[k]->ShallowCopy(tri[k]);
      vtkNew<vtkUnsignedCharArray> flags;
      flags->SetName("Colliding");
      flags->SetNumberOfTuples(tri[k]->GetNumberOfCells());
      flags->Fill(0);
      for (const auto& pair : c.TrianglePairs)
      {
        flags->SetValue(k == 0 ? pair.first : pair.second, 1);
      }
      out[k]->GetCellData()->AddArray(flags);
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    for (const auto& s : c.Segments)
    {
      const vtkIdType p = points->InsertNextPoint(s.P.data());
      const vtkIdType q = points->InsertNextPoint(s.Q.data());
      const vtkIdType ids[2] = { p, q };
      lines->InsertNextCell(2, ids);
    }
    contacts->SetPoints(points);
    contacts->SetLines(lines);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkPxCollisionFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeContacts: " << this->ComputeContacts << "\n";
  os << indent << "Collide: " << this->Collide << "\n";
  os << indent << "Contained: " << this->Contained << "\n";
  os << indent << "NumberOfPairs: " << this->NumberOfPairs << "\n";
}
