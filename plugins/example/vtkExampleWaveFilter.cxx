// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkExampleWaveFilter.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkExampleWaveFilter);

void vtkExampleWaveFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Amplitude: " << this->Amplitude << "\n";
  os << indent << "Wavelength: " << this->Wavelength << "\n";
}

int vtkExampleWaveFilter::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!(this->Wavelength > 0.0))
  {
    vtkErrorMacro(<< "Wavelength must be positive, got " << this->Wavelength);
    return 0;
  }
  output->ShallowCopy(input);
  if (!input->GetPoints())
  {
    return 1;
  }
  vtkNew<vtkPoints> moved;
  moved->SetDataTypeToDouble();
  moved->SetNumberOfPoints(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    p[2] += this->Amplitude * std::sin(2.0 * vtkMath::Pi() * p[0] / this->Wavelength);
    moved->SetPoint(i, p);
  }
  output->SetPoints(moved);
  return 1;
}
