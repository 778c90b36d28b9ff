// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkPxHrtfDirectionsSource.h"

#include "pxError.h"
#include "pxHrtfAnalysis.h"
#include "pxHrtfSet.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkPxHrtfDirectionsSource);

vtkPxHrtfDirectionsSource::vtkPxHrtfDirectionsSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkPxHrtfDirectionsSource::~vtkPxHrtfDirectionsSource() = default;

void vtkPxHrtfDirectionsSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
}

int vtkPxHrtfDirectionsSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->LastError.clear();
  try
  {
    const parallax::HrtfSet set = parallax::HrtfSet::load(this->FileName);
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkDoubleArray> az, el, itd, ild;
    az->SetName("azimuth");
    el->SetName("elevation");
    itd->SetName("itd_ms");
    ild->SetName("ild_8k_db");
    const std::vector<double> band{ 8000.0 };
    for (int i = 0; i < set.size(); ++i)
    {
      const auto& d = set.directions()[i];
      double v[3];
      parallax::sofaDirectionVector(d.Azimuth, d.Elevation, v);
      // SOFA (x front, y left, z up) -> head frame (x right, y up, -z forward).
      const vtkIdType id =
        points->InsertNextPoint(-v[1] * this->Radius, v[2] * this->Radius, -v[0] * this->Radius);
      verts->InsertNextCell(1, &id);
      az->InsertNextValue(d.Azimuth);
      el->InsertNextValue(d.Elevation);
      itd->InsertNextValue(1e3 * parallax::HrtfAnalysis::itdCrossCorrelation(
                                   set.ir(i, 0), set.ir(i, 1), set.taps(), set.sampleRate()));
      ild->InsertNextValue(parallax::HrtfAnalysis::ildOctaveBands(
        set.ir(i, 0), set.ir(i, 1), set.taps(), set.sampleRate(), band)[0]);
    }
    output->SetPoints(points);
    output->SetVerts(verts);
    output->GetPointData()->AddArray(az);
    output->GetPointData()->AddArray(el);
    output->GetPointData()->AddArray(itd);
    output->GetPointData()->AddArray(ild);
    output->GetPointData()->SetActiveScalars("itd_ms");
  }
  catch (const parallax::Error& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
