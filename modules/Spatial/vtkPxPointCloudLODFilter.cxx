// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxPointCloudLODFilter.h"

#include "pxError.h"
#include "pxPointOctree.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkPxPointCloudLODFilter);
vtkCxxSetObjectMacro(vtkPxPointCloudLODFilter, Camera, vtkCamera);

vtkPxPointCloudLODFilter::vtkPxPointCloudLODFilter() = default;

vtkPxPointCloudLODFilter::~vtkPxPointCloudLODFilter()
{
  this->SetCamera(nullptr);
}

vtkMTimeType vtkPxPointCloudLODFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Camera)
  {
    t = std::max(t, this->Camera->GetMTime());
  }
  return t;
}

int vtkPxPointCloudLODFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkPxPointCloudLODFilter::RequestData(vtkInformation*,
  vtkInformationVector** inInfo,
  vtkInformationVector* outInfo)
{
  vtkPointSet* input = vtkPointSet::GetData(inInfo[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo, 0);
  if (!input || !this->Camera)
  {
    vtkErrorMacro(<< "needs an input point set and a camera");
    return 0;
  }
  output->Initialize();
  if (input->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  try
  {
    if (!this->Octree || input->GetMTime() > this->BuiltFrom ||
        this->BuiltLeafSize != this->LeafSize)
    {
      this->Octree = std::make_unique<parallax::PointOctree>();
      vtkDataArray* data = input->GetPoints()->GetData();
      const auto n = static_cast<std::size_t>(input->GetNumberOfPoints());
      if (auto* f = vtkFloatArray::SafeDownCast(data))
      {
        this->Octree->build(f->GetPointer(0), n, this->LeafSize);
      }
      else if (auto* d = vtkDoubleArray::SafeDownCast(data))
      {
        this->Octree->build(d->GetPointer(0), n, this->LeafSize);
      }
      else
      {
        std::vector<double> xyz(3 * n);
        for (std::size_t i = 0; i < n; ++i)
        {
          input->GetPoint(static_cast<vtkIdType>(i), &xyz[3 * i]);
        }
        this->Octree->build(xyz.data(), n, this->LeafSize);
      }
      this->BuiltFrom = input->GetMTime();
      this->BuiltLeafSize = this->LeafSize;
    }
  }
  catch (const parallax::Error& e)
  {
    this->Octree.reset();
    vtkErrorMacro(<< e.what());
    return 0;
  }

  vtkSmartPointer<vtkCamera> camera = this->Camera;
  if (this->CameraRelativeToBounds)
  {
    double b[6];
    input->GetBounds(b);
    const double diagonal =
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                (b[5] - b[4]) * (b[5] - b[4]));
    double position[3], focal[3];
    this->Camera->GetPosition(position);
    this->Camera->GetFocalPoint(focal);
    for (int a = 0; a < 3; ++a)
    {
      const double c = 0.5 * (b[2 * a] + b[2 * a + 1]);
      position[a] = c + position[a] * diagonal;
      focal[a] = c + focal[a] * diagonal;
    }
    camera = vtkSmartPointer<vtkCamera>::New();
    camera->DeepCopy(this->Camera);
    camera->SetPosition(position);
    camera->SetFocalPoint(focal);
    camera->OrthogonalizeViewUp();
  }
  parallax::PointOctree::View view;
  camera->GetPosition(view.Eye.data());
  const double angle = vtkMath::RadiansFromDegrees(camera->GetViewAngle());
  view.PixelsPerRadian = std::max(1, this->ViewportSize[1]) / std::max(angle, 1e-6);
  view.PixelThreshold = this->PixelThreshold;
  if (this->FrustumCulling)
  {
    double planes[24];
    const double aspect = static_cast<double>(std::max(1, this->ViewportSize[0])) /
                          static_cast<double>(std::max(1, this->ViewportSize[1]));
    camera->GetFrustumPlanes(aspect, planes);
    for (int p = 0; p < 6; ++p)
    {
      view.Planes.push_back(
        { planes[4 * p], planes[4 * p + 1], planes[4 * p + 2], planes[4 * p + 3] });
    }
  }
  const auto selection = this->Octree->selectLevelOfDetail(view);

  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(selection.Points.size()));
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, static_cast<vtkIdType>(selection.Points.size()));
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(static_cast<vtkIdType>(selection.Points.size()),
    static_cast<vtkIdType>(selection.Points.size()));
  for (std::size_t i = 0; i < selection.Points.size(); ++i)
  {
    const auto id = static_cast<vtkIdType>(i);
    const auto src = static_cast<vtkIdType>(selection.Points[i]);
    points->SetPoint(id, input->GetPoint(src));
    outPD->CopyData(inPD, src, id);
    verts->InsertNextCell(1, &id);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  return 1;
}

void vtkPxPointCloudLODFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << this->Camera << "\n";
  os << indent << "ViewportSize: " << this->ViewportSize[0] << " x " << this->ViewportSize[1]
     << "\n";
  os << indent << "PixelThreshold: " << this->PixelThreshold << "\n";
  os << indent << "FrustumCulling: " << this->FrustumCulling << "\n";
  os << indent << "LeafSize: " << this->LeafSize << "\n";
  os << indent << "CameraRelativeToBounds: " << this->CameraRelativeToBounds << "\n";
}
