// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxImageSlice.h"

#include "pxError.h"

#include <vtkCutter.h>
#include <vtkDataSet.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>

#include <sstream>

namespace parallax
{
SliceSpec SliceSpec::parse(const std::string& text)
{
  SliceSpec s;
  const auto colon = text.find(':');
  const std::string axis = text.substr(0, colon);
  if (colon == std::string::npos || axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z')
  {
    throw Error("--slice", "expected x|y|z:POSITION such as z:40.5, got '" + text + "'");
  }
  s.Axis = axis[0] - 'x';
  try
  {
    std::size_t used = 0;
    const std::string number = text.substr(colon + 1);
    s.Position = std::stod(number, &used);
    if (used != number.size())
    {
      throw std::invalid_argument(number);
    }
  }
  catch (const std::exception&)
  {
    throw Error("--slice", "expected x|y|z:POSITION such as z:40.5, got '" + text + "'");
  }
  return s;
}

vtkSmartPointer<vtkPolyData> SliceSpec::cut(vtkDataSet* data) const
{
  double b[6];
  data->GetBounds(b);
  const double lo = b[2 * this->Axis], hi = b[2 * this->Axis + 1];
  if (this->Position < lo || this->Position > hi)
  {
    std::ostringstream what;
    what << "the plane " << char('x' + this->Axis) << " = " << this->Position
         << " misses the data, whose " << char('x' + this->Axis) << " range is " << lo << " .. "
         << hi;
    throw Error("--slice", what.str());
  }
  vtkNew<vtkPlane> plane;
  double origin[3] = { 0, 0, 0 }, normal[3] = { 0, 0, 0 };
  origin[this->Axis] = this->Position;
  normal[this->Axis] = 1.0;
  plane->SetOrigin(origin);
  plane->SetNormal(normal);
  vtkNew<vtkCutter> cutter;
  cutter->SetInputData(data);
  cutter->SetCutFunction(plane);
  cutter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(cutter->GetOutput());
  return out;
}
} // namespace parallax
