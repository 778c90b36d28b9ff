// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxBvhReader.h"

#include "pxBvhFile.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

vtkStandardNewMacro(vtkPxBvhReader);

struct vtkPxBvhReader::Internals
{
  std::string Loaded;
  parallax::BvhFile File;
  std::vector<double> Times;
};

vtkPxBvhReader::vtkPxBvhReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

vtkPxBvhReader::~vtkPxBvhReader()
{
  this->SetFileName(nullptr);
}

void vtkPxBvhReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Frames: " << this->GetNumberOfFrames() << "\n";
  os << indent << "Joints: " << this->GetNumberOfJoints() << "\n";
}

vtkIdType vtkPxBvhReader::GetNumberOfFrames() const
{
  return static_cast<vtkIdType>(this->Internal->File.Frames);
}

vtkIdType vtkPxBvhReader::GetNumberOfJoints() const
{
  return static_cast<vtkIdType>(this->Internal->File.Joints.size());
}

bool vtkPxBvhReader::Load()
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName set");
    return false;
  }
  if (this->Internal->Loaded == this->FileName)
  {
    return true;
  }
  this->Internal->Loaded.clear();
  try
  {
    this->Internal->File = parallax::readBvh(this->FileName);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return false;
  }
  const auto& bvh = this->Internal->File;
  this->Internal->Times.resize(bvh.Frames);
  for (std::size_t f = 0; f < bvh.Frames; ++f)
  {
    this->Internal->Times[f] = static_cast<double>(f) * bvh.FrameTime;
  }
  this->Internal->Loaded = this->FileName;
  return true;
}

int vtkPxBvhReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (!this->Load())
  {
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  const auto& times = this->Internal->Times;
  if (!times.empty())
  {
    info->Set(
      vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
    const double range[2] = { times.front(), times.back() };
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkPxBvhReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  if (!this->Load())
  {
    return 0;
  }
  const auto& bvh = this->Internal->File;
  const auto& times = this->Internal->Times;
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkPolyData* out = vtkPolyData::GetData(info);
  std::size_t frame = 0;
  if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) && !times.empty())
  {
    const double t = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    const auto it = std::upper_bound(times.begin(), times.end(), t + 1e-6 * bvh.FrameTime);
    frame = it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin() - 1);
  }
  const std::vector<double> positions = bvh.jointPositions(frame);
  const std::size_t n = bvh.Joints.size();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkStringArray> names;
  names->SetName("Joint");
  vtkNew<vtkUnsignedCharArray> endSite;
  endSite->SetName("EndSite");
  for (std::size_t j = 0; j < n; ++j)
  {
    const auto id = static_cast<vtkIdType>(j);
    points->SetPoint(id, &positions[3 * j]);
    names->InsertNextValue(bvh.Joints[j].Name);
    endSite->InsertNextValue(bvh.Joints[j].EndSite ? 1 : 0);
    if (bvh.Joints[j].Parent >= 0)
    {
      const vtkIdType bone[2] = { bvh.Joints[j].Parent, id };
      lines->InsertNextCell(2, bone);
    }
  }
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetPointData()->AddArray(names);
  out->GetPointData()->AddArray(endSite);
  vtkNew<vtkDoubleArray> frameNumber;
  frameNumber->SetName("Frame");
  frameNumber->InsertNextValue(static_cast<double>(frame + 1));
  vtkNew<vtkDoubleArray> time;
  time->SetName("Time");
  time->InsertNextValue(frame < times.size() ? times[frame] : 0.0);
  out->GetFieldData()->AddArray(frameNumber);
  out->GetFieldData()->AddArray(time);
  return 1;
}
