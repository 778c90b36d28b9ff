// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxImageSlice.h"

#include "pxError.h"

#include <vtkCellArray.h>
#include <vtkCutter.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageResliceMapper.h>
#include <vtkImageSlice.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkScalarsToColors.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace parallax
{
namespace
{
const char* const syntax = "expected x|y|z:POSITION such as z:40.5 or "
                           "oblique:OX,OY,OZ:NX,NY,NZ";

double number(const std::string& text, const std::string& whole)
{
  try
  {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v))
    {
      throw std::invalid_argument(text);
    }
    return v;
  }
  catch (const std::exception&)
  {
    throw Error("--slice", std::string(syntax) + ", got '" + whole + "'");
  }
}

std::array<double, 3> triple(const std::string& text, const std::string& whole)
{
  std::array<double, 3> v{ 0, 0, 0 };
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i)
  {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) == (comma == std::string::npos))
    {
      throw Error("--slice", std::string(syntax) + ", got '" + whole + "'");
    }
    v[i] = number(text.substr(start, comma == std::string::npos ? comma : comma - start), whole);
    start = comma + 1;
  }
  return v;
}

/**
 * An axis-aligned slice of image data without vtkCutter (which visits every voxel): the grid
 * of the slice as quads, every point array interpolated linearly between the two voxel layers
 * around the plane (the same values vtkCutter gives, in doubles). Null when the image does not
 * suit (a rotated grid, a slice that would be a line).
 */
vtkSmartPointer<vtkPolyData> axisSlice(vtkImageData* image, int a, double position)
{
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  if (direction && !direction->IsIdentity())
  {
    return nullptr;
  }
  int ext[6];
  image->GetExtent(ext);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  const int p = a == 0 ? 1 : 0;
  const int q = a == 2 ? 1 : 2;
  const vtkIdType np = ext[2 * p + 1] - ext[2 * p] + 1;
  const vtkIdType nq = ext[2 * q + 1] - ext[2 * q] + 1;
  if (np < 2 || nq < 2 || !(spacing[a] > 0.0))
  {
    return nullptr;
  }
  const double u = (position - origin[a]) / spacing[a];
  const int k0 = std::clamp(static_cast<int>(std::floor(u)), ext[2 * a], ext[2 * a + 1]);
  const int k1 = std::min(k0 + 1, ext[2 * a + 1]);
  const double t = k1 > k0 ? std::clamp(u - k0, 0.0, 1.0) : 0.0;

  const vtkIdType nx = ext[1] - ext[0] + 1, ny = ext[3] - ext[2] + 1;
  auto imageId = [&](int i, int j, int k)
  { return (static_cast<vtkIdType>(k - ext[4]) * ny + (j - ext[2])) * nx + (i - ext[0]); };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np * nq);
  std::vector<std::pair<vtkIdType, vtkIdType>> from(static_cast<std::size_t>(np * nq));
  for (vtkIdType jq = 0; jq < nq; ++jq)
  {
    for (vtkIdType ip = 0; ip < np; ++ip)
    {
      int ijk0[3], ijk1[3];
      ijk0[p] = ijk1[p] = ext[2 * p] + static_cast<int>(ip);
      ijk0[q] = ijk1[q] = ext[2 * q] + static_cast<int>(jq);
      ijk0[a] = k0;
      ijk1[a] = k1;
      double x[3];
      x[a] = position;
      x[p] = origin[p] + ijk0[p] * spacing[p];
      x[q] = origin[q] + ijk0[q] * spacing[q];
      const vtkIdType id = jq * np + ip;
      points->SetPoint(id, x);
      from[static_cast<std::size_t>(id)] = { imageId(ijk0[0], ijk0[1], ijk0[2]),
        imageId(ijk1[0], ijk1[1], ijk1[2]) };
    }
  }
  vtkNew<vtkCellArray> quads;
  quads->AllocateExact((np - 1) * (nq - 1), 4 * (np - 1) * (nq - 1));
  for (vtkIdType jq = 0; jq + 1 < nq; ++jq)
  {
    for (vtkIdType ip = 0; ip + 1 < np; ++ip)
    {
      const vtkIdType c[4] = {
        jq * np + ip, jq * np + ip + 1, (jq + 1) * np + ip + 1, (jq + 1) * np + ip
      };
      quads->InsertNextCell(4, c);
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(quads);
  vtkPointData* in = image->GetPointData();
  for (int i = 0; i < in->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* source = in->GetArray(i);
    if (!source)
    {
      continue;
    }
    const int nc = source->GetNumberOfComponents();
    vtkNew<vtkDoubleArray> values;
    values->SetName(source->GetName());
    values->SetNumberOfComponents(nc);
    values->SetNumberOfTuples(np * nq);
    for (vtkIdType id = 0; id < np * nq; ++id)
    {
      const auto& [i0, i1] = from[static_cast<std::size_t>(id)];
      for (int c = 0; c < nc; ++c)
      {
        values->SetComponent(
          id, c, (1.0 - t) * source->GetComponent(i0, c) + t * source->GetComponent(i1, c));
      }
    }
    if (source == in->GetScalars())
    {
      out->GetPointData()->SetScalars(values);
    }
    else
    {
      out->GetPointData()->AddArray(values);
    }
  }
  return out;
}

std::string format(double v)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}
} // namespace

SliceSpec SliceSpec::parse(const std::string& text)
{
  SliceSpec s;
  const auto colon = text.find(':');
  const std::string axis = text.substr(0, colon);
  if (colon != std::string::npos && axis == "oblique")
  {
    const auto second = text.find(':', colon + 1);
    if (second == std::string::npos)
    {
      throw Error("--slice", std::string(syntax) + ", got '" + text + "'");
    }
    s.Oblique = true;
    s.Origin = triple(text.substr(colon + 1, second - colon - 1), text);
    s.Normal = triple(text.substr(second + 1), text);
    const double n =
      std::sqrt(s.Normal[0] * s.Normal[0] + s.Normal[1] * s.Normal[1] + s.Normal[2] * s.Normal[2]);
    if (!(n > 0.0))
    {
      throw Error("--slice", "the oblique slice's normal is zero in '" + text + "'");
    }
    return s;
  }
  if (colon == std::string::npos || axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z')
  {
    throw Error("--slice", std::string(syntax) + ", got '" + text + "'");
  }
  s.Axis = axis[0] - 'x';
  s.Position = number(text.substr(colon + 1), text);
  return s;
}

std::string SliceSpec::toString() const
{
  if (this->Oblique)
  {
    return "oblique:" + format(this->Origin[0]) + "," + format(this->Origin[1]) + "," +
           format(this->Origin[2]) + ":" + format(this->Normal[0]) + "," + format(this->Normal[1]) +
           "," + format(this->Normal[2]);
  }
  return std::string(1, char('x' + this->Axis)) + ":" + format(this->Position);
}

void SliceSpec::plane(double origin[3], double normal[3]) const
{
  if (this->Oblique)
  {
    const double n =
      std::sqrt(this->Normal[0] * this->Normal[0] + this->Normal[1] * this->Normal[1] +
                this->Normal[2] * this->Normal[2]);
    for (int k = 0; k < 3; ++k)
    {
      origin[k] = this->Origin[k];
      normal[k] = n > 0.0 ? this->Normal[k] / n : (k == 2 ? 1.0 : 0.0);
    }
    return;
  }
  for (int k = 0; k < 3; ++k)
  {
    origin[k] = 0.0;
    normal[k] = 0.0;
  }
  origin[this->Axis] = this->Position;
  normal[this->Axis] = 1.0;
}

void SliceSpec::check(vtkDataSet* data) const
{
  double b[6];
  data->GetBounds(b);
  double origin[3], normal[3];
  this->plane(origin, normal);
  if (!this->Oblique)
  {
    const double lo = b[2 * this->Axis], hi = b[2 * this->Axis + 1];
    if (this->Position < lo || this->Position > hi)
    {
      std::ostringstream what;
      what << "the plane " << char('x' + this->Axis) << " = " << this->Position
           << " misses the data, whose " << char('x' + this->Axis) << " range is " << lo << " .. "
           << hi;
      throw Error("--slice", what.str());
    }
  }
  else
  {
    // The plane misses the box when all eight corners lie on one side.
    int above = 0, below = 0;
    for (int c = 0; c < 8; ++c)
    {
      const double p[3] = { b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)] };
      const double d = (p[0] - origin[0]) * normal[0] + (p[1] - origin[1]) * normal[1] +
                       (p[2] - origin[2]) * normal[2];
      above += d >= 0.0 ? 1 : 0;
      below += d <= 0.0 ? 1 : 0;
    }
    if (above == 0 || below == 0)
    {
      std::ostringstream what;
      what << "the oblique plane " << this->toString().substr(8)
           << " misses the data's bounding box";
      throw Error("--slice", what.str());
    }
  }
}

vtkSmartPointer<vtkPolyData> SliceSpec::cut(vtkDataSet* data) const
{
  this->check(data);
  double origin[3], normal[3];
  this->plane(origin, normal);
  if (auto* image = vtkImageData::SafeDownCast(data); image && !this->Oblique)
  {
    if (vtkSmartPointer<vtkPolyData> fast = axisSlice(image, this->Axis, this->Position))
    {
      return fast;
    }
  }
  vtkNew<vtkPlane> cutPlane;
  cutPlane->SetOrigin(origin);
  cutPlane->SetNormal(normal);
  vtkNew<vtkCutter> cutter;
  cutter->SetInputData(data);
  cutter->SetCutFunction(cutPlane);
  cutter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(cutter->GetOutput());
  return out;
}

vtkSmartPointer<vtkImageSlice> SliceSpec::imageSlice(vtkImageData* image,
  const std::string& array,
  vtkScalarsToColors* table) const
{
  this->check(image);
  vtkSmartPointer<vtkImageData> input = image;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!array.empty() && (!scalars || !scalars->GetName() || array != scalars->GetName()))
  {
    if (!image->GetPointData()->GetArray(array.c_str()))
    {
      throw Error("--slice", "the image has no point array '" + array + "'");
    }
    input = vtkSmartPointer<vtkImageData>::New();
    input->ShallowCopy(image);
    input->GetPointData()->SetActiveScalars(array.c_str());
  }
  vtkNew<vtkImageResliceMapper> mapper;
  mapper->SetInputData(input);
  mapper->SliceFacesCameraOff();
  mapper->SliceAtFocalPointOff();
  mapper->JumpToNearestSliceOff();
  // Reslice at the image's resolution and draw it as a texture (not once per screen pixel):
  // trilinear samples of the plane, 8 times fewer on a 256^3 volume at 800 x 600.
  mapper->ResampleToScreenPixelsOff();
  vtkNew<vtkPlane> plane;
  mapper->SetSlicePlane(plane);
  auto slice = vtkSmartPointer<vtkImageSlice>::New();
  slice->SetMapper(mapper);
  vtkImageProperty* property = slice->GetProperty();
  property->SetLookupTable(table);
  property->UseLookupTableScalarRangeOn();
  property->SetInterpolationTypeToLinear(); // the two voxel layers around the plane
  this->moveImageSlice(slice);
  return slice;
}

void SliceSpec::moveImageSlice(vtkImageSlice* slice) const
{
  auto* mapper = slice ? vtkImageResliceMapper::SafeDownCast(slice->GetMapper()) : nullptr;
  if (!mapper || !mapper->GetSlicePlane())
  {
    return;
  }
  double origin[3], normal[3];
  this->plane(origin, normal);
  mapper->GetSlicePlane()->SetOrigin(origin);
  mapper->GetSlicePlane()->SetNormal(normal);
  mapper->Modified();
}
} // namespace parallax
