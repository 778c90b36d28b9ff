// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxBSPDepthSortFilter.h"

#include "pxBSPTree.h"
#include "vtkPxBSPTree.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkPxBSPDepthSortFilter);
vtkCxxSetObjectMacro(vtkPxBSPDepthSortFilter, Camera, vtkCamera);

vtkPxBSPDepthSortFilter::vtkPxBSPDepthSortFilter()
  : Tree(vtkPxBSPTree::New())
{
}

vtkPxBSPDepthSortFilter::~vtkPxBSPDepthSortFilter()
{
  this->SetCamera(nullptr);
  this->Tree->Delete();
}

vtkMTimeType vtkPxBSPDepthSortFilter::GetMTime()
{
  vtkMTimeType t = std::max(this->Superclass::GetMTime(), this->Tree->GetMTime());
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  return t;
}

int vtkPxBSPDepthSortFilter::RequestData(vtkInformation*,
  vtkInformationVector** inInfo,
  vtkInformationVector* outInfo)
{
  vtkPolyData* input = vtkPolyData::GetData(inInfo[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo, 0);
  if (!input)
  {
    return 0;
  }
  // Rebuild when the input changed or a tree parameter was set since the last build (the
  // tree's MTime moves on every build, so compare with the time stamped after building).
  if (input->GetMTime() > this->BuiltFromInput || this->Tree->GetMTime() > this->BuiltFromTree ||
      this->BuiltFromInput == 0)
  {
    if (!this->Tree->BuildTree(input))
    {
      vtkErrorMacro(<< this->Tree->GetErrorMessage());
      return 0;
    }
    this->BuiltFromInput = input->GetMTime();
    this->BuiltFromTree = this->Tree->GetMTime();
  }
  double eye[3] = { this->EyePosition[0], this->EyePosition[1], this->EyePosition[2] };
  if (this->EyeRelativeToBounds)
  {
    double b[6];
    input->GetBounds(b);
    const double diagonal =
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                (b[5] - b[4]) * (b[5] - b[4]));
    for (int a = 0; a < 3; ++a)
    {
      eye[a] = 0.5 * (b[2 * a] + b[2 * a + 1]) + this->EyePosition[a] * diagonal;
    }
  }
  if (this->Camera)
  {
    this->Camera->GetPosition(eye);
  }
  const parallax::BSPTree& tree = this->Tree->GetTree();
  std::vector<std::uint32_t> order;
  tree.backToFront(eye, order);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIdTypeArray> source;
  source->SetName("SourceCellId");
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  output->Initialize();
  outCD->CopyNormalsOff();
  outCD->CopyAllocate(inCD, static_cast<vtkIdType>(order.size()));
  vtkIdType outCell = 0;
  for (std::uint32_t f : order)
  {
    const auto& fr = tree.fragments()[f];
    const vtkIdType first = points->GetNumberOfPoints();
    double n[3] = { 0, 0, 0 }; // Newell's normal keeps the source polygon's orientation
    for (std::uint32_t k = 0; k < fr.Count; ++k)
    {
      const auto& a = tree.vertices()[fr.First + k];
      const auto& b = tree.vertices()[fr.First + (k + 1) % fr.Count];
      points->InsertNextPoint(a.data());
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0)
    {
      n[0] /= len;
      n[1] /= len;
      n[2] /= len;
    }
    const vtkIdType sourceCell = this->Tree->GetSourceCell(f);
    for (std::uint32_t k = 1; k + 1 < fr.Count; ++k)
    {
      const vtkIdType ids[3] = { first, first + k, first + k + 1 };
      triangles->InsertNextCell(3, ids);
      source->InsertNextValue(sourceCell);
      normals->InsertNextTuple(n);
      outCD->CopyData(inCD, sourceCell, outCell++);
    }
  }
  output->SetPoints(points);
  output->SetPolys(triangles);
  outCD->AddArray(source);
  outCD->SetNormals(normals);
  return 1;
}

void vtkPxBSPDepthSortFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EyePosition: " << this->EyePosition[0] << ", " << this->EyePosition[1] << ", "
     << this->EyePosition[2] << "\n";
  os << indent << "EyeRelativeToBounds: " << this->EyeRelativeToBounds << "\n";
  os << indent << "Camera: " << this->Camera << "\n";
  this->Tree->PrintSelf(os, indent.GetNextIndent());
}
