// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxProbe.h"

#include "pxError.h"

#include <vtkCellData.h>
#include <vtkCharArray.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProbeFilter.h>
#include <vtkSmartPointer.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace parallax
{
ProbeResult ProbeResult::atPoint(vtkDataSet* data, const std::array<double, 3>& p)
{
  return atPoints(data, { p });
}

ProbeResult ProbeResult::alongLine(vtkDataSet* data,
  const std::array<double, 3>& a,
  const std::array<double, 3>& b,
  int samples)
{
  if (samples < 2)
  {
    throw Error(
      "--samples", "a line probe needs at least 2 samples, got " + std::to_string(samples));
  }
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < samples; ++i)
  {
    const double t = static_cast<double>(i) / (samples - 1);
    points.push_back(
      { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) });
  }
  ProbeResult r = atPoints(data, points);
  const double length = std::sqrt(
    (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
  for (int i = 0; i < samples; ++i)
  {
    r.Samples[static_cast<std::size_t>(i)].Distance = length * i / (samples - 1);
  }
  return r;
}

ProbeResult ProbeResult::atPoints(vtkDataSet* data,
  const std::vector<std::array<double, 3>>& points)
{
  if (!data || data->GetNumberOfPoints() == 0)
  {
    throw Error("probe", "the data has no points");
  }
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& p : points)
  {
    pts->InsertNextPoint(p.data());
  }
  vtkNew<vtkPolyData> input;
  input->SetPoints(pts);
  // vtkProbeFilter interpolates into arrays of the source's type: integer volumes would round
  // the interpolated values. Probe double copies of integer arrays instead.
  vtkSmartPointer<vtkDataSet> source = data;
  bool integers = false;
  for (vtkFieldData* fd : { static_cast<vtkFieldData*>(data->GetPointData()),
         static_cast<vtkFieldData*>(data->GetCellData()) })
  {
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* a = fd->GetArray(i);
      integers = integers || (a && a->GetDataType() != VTK_FLOAT && a->GetDataType() != VTK_DOUBLE);
    }
  }
  if (integers)
  {
    source.TakeReference(data->NewInstance());
    source->ShallowCopy(data);
    for (vtkFieldData* fd : { static_cast<vtkFieldData*>(source->GetPointData()),
           static_cast<vtkFieldData*>(source->GetCellData()) })
    {
      for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
      {
        vtkDataArray* a = fd->GetArray(i);
        if (a && a->GetName() && a->GetDataType() != VTK_FLOAT && a->GetDataType() != VTK_DOUBLE)
        {
          vtkNew<vtkDoubleArray> copy;
          copy->DeepCopy(a);
          copy->SetName(a->GetName());
          const bool scalars = a == source->GetPointData()->GetScalars();
          fd->RemoveArray(a->GetName());
          fd->AddArray(copy);
          if (scalars)
          {
            source->GetPointData()->SetActiveScalars(copy->GetName());
          }
          i = -1; // the array order changed: start again (converted arrays are skipped)
        }
      }
    }
  }
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(input);
  probe->SetSourceData(source);
  probe->Update();
  vtkDataSet* out = probe->GetOutput();
  vtkPointData* pd = out->GetPointData();
  auto* mask = vtkCharArray::SafeDownCast(pd->GetArray(probe->GetValidPointMaskArrayName()));

  ProbeResult r;
  std::vector<vtkDataArray*> arrays;
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    if (!a || !a->GetName() || std::string(a->GetName()) == probe->GetValidPointMaskArrayName())
    {
      continue;
    }
    arrays.push_back(a);
    r.Columns.push_back({ a->GetName(), a->GetNumberOfComponents() });
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    Sample s;
    s.Position = points[i];
    const auto id = static_cast<vtkIdType>(i);
    s.Valid = mask ? mask->GetValue(id) != 0 : true;
    for (vtkDataArray* a : arrays)
    {
      std::vector<double> v(static_cast<std::size_t>(a->GetNumberOfComponents()));
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        v[static_cast<std::size_t>(c)] =
          s.Valid ? a->GetComponent(id, c) : std::numeric_limits<double>::quiet_NaN();
      }
      s.Values.push_back(std::move(v));
    }
    r.Samples.push_back(std::move(s));
  }
  return r;
}

double ProbeResult::value(std::size_t sample, const std::string& name, int component) const
{
  for (std::size_t c = 0; c < this->Columns.size(); ++c)
  {
    if (this->Columns[c].Name == name)
    {
      if (component < 0 || component >= this->Columns[c].Components)
      {
        throw Error("probe", "array '" + name + "' has no component " + std::to_string(component));
      }
      return this->Samples.at(sample).Values[c][static_cast<std::size_t>(component)];
    }
  }
  throw Error("probe", "no array '" + name + "' at the probe");
}

std::string ProbeResult::toCsv() const
{
  std::ostringstream out;
  out << std::setprecision(10);
  out << "distance,x,y,z,valid";
  for (const Column& c : this->Columns)
  {
    for (int k = 0; k < c.Components; ++k)
    {
      out << ',' << c.Name;
      if (c.Components > 1)
      {
        out << '_' << k;
      }
    }
  }
  out << '\n';
  for (const Sample& s : this->Samples)
  {
    out << s.Distance << ',' << s.Position[0] << ',' << s.Position[1] << ',' << s.Position[2] << ','
        << (s.Valid ? 1 : 0);
    for (const auto& values : s.Values)
    {
      for (double v : values)
      {
        out << ',';
        if (s.Valid)
        {
          out << v;
        }
      }
    }
    out << '\n';
  }
  return out.str();
}

std::string ProbeResult::toJson() const
{
  nlohmann::json samples = nlohmann::json::array();
  for (const Sample& s : this->Samples)
  {
    nlohmann::json values = nlohmann::json::object();
    for (std::size_t c = 0; c < this->Columns.size(); ++c)
    {
      if (!s.Valid)
      {
        values[this->Columns[c].Name] = nullptr;
      }
      else if (this->Columns[c].Components == 1)
      {
        values[this->Columns[c].Name] = s.Values[c][0];
      }
      else
      {
        values[this->Columns[c].Name] = s.Values[c];
      }
    }
    samples.push_back({ { "position", s.Position },
      { "distance", s.Distance },
      { "valid", s.Valid },
      { "values", values } });
  }
  return nlohmann::json{ { "samples", samples } }.dump(2);
}
} // namespace parallax
