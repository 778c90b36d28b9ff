// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkExamplePointListReader.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkExamplePointListReader);

vtkExamplePointListReader::vtkExamplePointListReader()
{
  this->SetNumberOfInputPorts(0);
}

void vtkExamplePointListReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}

int vtkExamplePointListReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  std::ifstream in(this->FileName);
  if (!in)
  {
    vtkErrorMacro(<< this->FileName << ": cannot open");
    return 0;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> values;
  values->SetName("value");
  int columns = 0;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
  {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
    {
      line.erase(hash);
    }
    std::istringstream fields(line);
    std::vector<double> v;
    double x = 0.0;
    while (fields >> x)
    {
      v.push_back(x);
    }
    const bool garbage = !fields.eof();
    if (v.empty() && !garbage)
    {
      continue; // blank or comment line
    }
    if (garbage || (v.size() != 3 && v.size() != 4) ||
        (columns != 0 && static_cast<int>(v.size()) != columns))
    {
      vtkErrorMacro(<< this->FileName << ": line " << number << ": expected 3 or 4 numbers"
                    << (columns ? " (as many as on the first point line)" : ""));
      return 0;
    }
    columns = static_cast<int>(v.size());
    points->InsertNextPoint(v[0], v[1], v[2]);
    if (columns == 4)
    {
      values->InsertNextValue(v[3]);
    }
  }
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    vertices->InsertNextCell(1, &i);
  }
  output->SetPoints(points);
  output->SetVerts(vertices);
  if (columns == 4)
  {
    output->GetPointData()->SetScalars(values);
  }
  return 1;
}
