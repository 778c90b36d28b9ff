// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxOctreeLeavesFilter.h"

#include "vtkPxOctreeFilter.h"

#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkThreshold.h>
#include <vtkUnstructuredGrid.h>

vtkStandardNewMacro(vtkPxOctreeLeavesFilter);

int vtkPxOctreeLeavesFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkPxOctreeLeavesFilter::RequestData(vtkInformation*,
  vtkInformationVector** inInfo,
  vtkInformationVector* outInfo)
{
  vtkDataObject* input = inInfo[0]->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT());
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outInfo, 0);
  vtkSmartPointer<vtkDataObject> copy;
  copy.TakeReference(input->NewInstance());
  copy->ShallowCopy(input);
  vtkNew<vtkPxOctreeFilter> octree;
  octree->SetInputData(copy);
  octree->SetMaxDepth(this->MaxDepth);
  octree->SetThreshold(this->Threshold);
  octree->GenerateLeafBoxesOn();
  octree->Update();
  if (!octree->GetErrorMessage().empty())
  {
    vtkErrorMacro(<< octree->GetErrorMessage());
    return 0;
  }
  vtkUnstructuredGrid* boxes = octree->GetLeafBoxesOutput();
  if (this->KeepWhiteLeaves)
  {
    output->ShallowCopy(boxes);
  }
  else
  {
    vtkNew<vtkThreshold> visible;
    visible->SetInputData(boxes);
    visible->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "state");
    visible->SetLowerThreshold(0.5);
    visible->SetUpperThreshold(2.5);
    visible->Update();
    output->ShallowCopy(visible->GetOutput());
  }
  auto add = [output](const char* name, double value)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  add("white_leaves", static_cast<double>(octree->GetNumberOfWhiteLeaves()));
  add("black_leaves", static_cast<double>(octree->GetNumberOfBlackLeaves()));
  add("partial_leaves", static_cast<double>(octree->GetNumberOfPartialLeaves()));
  add("black_volume", octree->GetBlackVolume());
  add("partial_volume", octree->GetPartialVolume());
  add("depth_reached", octree->GetDepthReached());
  return 1;
}

void vtkPxOctreeLeavesFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxDepth: " << this->MaxDepth << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "KeepWhiteLeaves: " << this->KeepWhiteLeaves << "\n";
}
