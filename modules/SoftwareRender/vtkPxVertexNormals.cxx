// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxVertexNormals.h"

#include "pxError.h"
#include "pxVertexNormals.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkPxVertexNormals);

void vtkPxVertexNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weighting: " << this->Weighting << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
}

int vtkPxVertexNormals::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    return 0;
  }
  parallax::VertexNormals normals;
  normals.Weights = static_cast<parallax::VertexNormals::Weighting>(this->Weighting);
  normals.FeatureAngle = this->FeatureAngle;
  try
  {
    output->ShallowCopy(normals.compute(input));
  }
  catch (const parallax::Error& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
