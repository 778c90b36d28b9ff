// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxBooleanFilter.h"

#include "pxError.h"
#include "pxMeshBoolean.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPxBooleanFilter);

vtkPxBooleanFilter::vtkPxBooleanFilter()
{
  this->SetNumberOfInputPorts(2);
}

vtkPxBooleanFilter::~vtkPxBooleanFilter() = default;

int vtkPxBooleanFilter::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* first = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* second = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  this->ResultVolume = 0.0;
  this->ResultClosed = false;
  if (!first || !second)
  {
    this->LastError = "vtkPxBooleanFilter needs two input meshes (ports 0 and 1)";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  parallax::BooleanOptions options;
  options.CheckSelfIntersections = this->CheckSelfIntersections;
  options.ExactConstructions = this->ExactConstructions;
  const auto operation = this->Operation == INTERSECTION
                           ? parallax::BooleanOperation::Intersection
                           : (this->Operation == DIFFERENCE ? parallax::BooleanOperation::Difference
                                                            : parallax::BooleanOperation::Union);
  try
  {
    this->UpdateProgress(0.05);
    parallax::BooleanResult result =
      parallax::booleanOperation(first, second, operation, options, "input 0", "input 1");
    output->ShallowCopy(result.Mesh);
    this->ResultVolume = result.Volume;
    this->ResultClosed = result.Closed;
    this->UpdateProgress(1.0);
  }
  catch (const parallax::Error& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  return 1;
}

void vtkPxBooleanFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Operation: " << this->Operation << "\n";
  os << indent << "CheckSelfIntersections: " << this->CheckSelfIntersections << "\n";
  os << indent << "ExactConstructions: " << this->ExactConstructions << "\n";
  os << indent << "ResultVolume: " << this->ResultVolume << "\n";
  os << indent << "ResultClosed: " << this->ResultClosed << "\n";
}
