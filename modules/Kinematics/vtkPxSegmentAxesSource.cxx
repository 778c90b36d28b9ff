// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxSegmentAxesSource.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

vtkStandardNewMacro(vtkPxSegmentAxesSource);

vtkPxSegmentAxesSource::vtkPxSegmentAxesSource()
{
  this->SetNumberOfInputPorts(0);
}

void vtkPxSegmentAxesSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AxisLength: " << this->AxisLength << "\n";
  os << indent << "Poses: " << this->Poses.size() << "\n";
}

void vtkPxSegmentAxesSource::ClearPoses()
{
  this->Poses.clear();
  this->Modified();
}

int vtkPxSegmentAxesSource::AddPose(const std::array<double, 9>& r,
  const std::array<double, 3>& p,
  bool valid)
{
  this->Poses.push_back({ r, p, valid });
  this->Modified();
  return static_cast<int>(this->Poses.size()) - 1;
}

int vtkPxSegmentAxesSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> segment;
  segment->SetName("Segment");
  const unsigned char rgb[3][3] = { { 230, 40, 40 }, { 40, 200, 40 }, { 50, 90, 240 } };
  for (std::size_t i = 0; i < this->Poses.size(); ++i)
  {
    const Pose& pose = this->Poses[i];
    if (!pose.Valid)
    {
      continue;
    }
    const vtkIdType origin = points->InsertNextPoint(pose.p.data());
    for (int axis = 0; axis < 3; ++axis)
    {
      const double tip[3] = { pose.p[0] + this->AxisLength * pose.R[axis],
        pose.p[1] + this->AxisLength * pose.R[3 + axis],
        pose.p[2] + this->AxisLength * pose.R[6 + axis] };
      const vtkIdType end = points->InsertNextPoint(tip);
      const vtkIdType ids[2] = { origin, end };
      lines->InsertNextCell(2, ids);
      colors->InsertNextTypedTuple(rgb[axis]);
      segment->InsertNextValue(static_cast<int>(i));
    }
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->SetScalars(colors);
  output->GetCellData()->AddArray(segment);
  return 1;
}
