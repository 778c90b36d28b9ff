// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxPointCloudLODFilter.h"

#include "pxError.h"
#include "pxPointOctree.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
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
  view.PointBudget = static_cast<std::size_t>(this->PointBudget);
  const auto selection = this->Octree->selectLevelOfDetail(view);

  // The output in bulk: typed gathers of the coordinates, the vertex cells as two arrays,
  // the point data through id lists.
  const auto m = static_cast<vtkIdType>(selection.Points.size());
  vtkNew<vtkPoints> points;
  vtkDataArray* inData = input->GetPoints()->GetData();
  points->SetDataType(inData->GetDataType());
  points->SetNumberOfPoints(m);
  auto gather = [&](auto* from, auto* to)
  {
    for (vtkIdType i = 0; i < m; ++i)
    {
      const std::size_t src =
        3 * static_cast<std::size_t>(selection.Points[static_cast<std::size_t>(i)]);
      to[3 * i] = from[src];
      to[3 * i + 1] = from[src + 1];
      to[3 * i + 2] = from[src + 2];
    }
  };
  auto* inFloat = vtkFloatArray::SafeDownCast(inData);
  auto* outFloat = vtkFloatArray::SafeDownCast(points->GetData());
  auto* inDouble = vtkDoubleArray::SafeDownCast(inData);
  auto* outDouble = vtkDoubleArray::SafeDownCast(points->GetData());
  if (inFloat && outFloat && inFloat->GetNumberOfComponents() == 3)
  {
    gather(inFloat->GetPointer(0), outFloat->GetPointer(0));
  }
  else if (inDouble && outDouble && inDouble->GetNumberOfComponents() == 3)
  {
    gather(inDouble->GetPointer(0), outDouble->GetPointer(0));
  }
  else
  {
    for (vtkIdType i = 0; i < m; ++i)
    {
      points->SetPoint(
        i, input->GetPoint(static_cast<vtkIdType>(selection.Points[static_cast<std::size_t>(i)])));
    }
  }
  vtkPointData* inPD = input->GetPointData();
  if (inPD->GetNumberOfArrays() > 0)
  {
    vtkPointData* outPD = output->GetPointData();
    outPD->CopyAllocate(inPD, m);
    vtkNew<vtkIdList> from;
    vtkNew<vtkIdList> to;
    from->SetNumberOfIds(m);
    to->SetNumberOfIds(m);
    for (vtkIdType i = 0; i < m; ++i)
    {
      from->SetId(i, static_cast<vtkIdType>(selection.Points[static_cast<std::size_t>(i)]));
      to->SetId(i, i);
    }
    outPD->CopyData(inPD, from, to);
  }
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(m + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(m);
  vtkIdType* o = offsets->GetPointer(0);
  vtkIdType* c = connectivity->GetPointer(0);
  for (vtkIdType i = 0; i < m; ++i)
  {
    o[i] = i;
    c[i] = i;
  }
  o[m] = m;
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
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
  os << indent << "PointBudget: " << this->PointBudget << "\n";
  os << indent << "CameraRelativeToBounds: " << this->CameraRelativeToBounds << "\n";
}
