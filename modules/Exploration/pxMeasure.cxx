// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxMeasure.h"

#include "pxError.h"

#include <vtkDataSet.h>
#include <vtkMath.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace parallax
{
Measure::Point Measure::point(vtkDataSet* data, const std::string& text, const std::string& option)
{
  std::string idText;
  if (text.rfind("id:", 0) == 0)
  {
    idText = text.substr(3);
  }
  else if (!text.empty() && text.find(',') == std::string::npos)
  {
    idText = text;
  }
  if (!idText.empty() || text == "id:")
  {
    long long id = -1;
    std::size_t used = 0;
    try
    {
      id = std::stoll(idText, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used == 0 || used != idText.size() || id < 0)
    {
      throw Error(option, "expected x,y,z or a point id (id:N), got '" + text + "'");
    }
    if (!data)
    {
      throw Error(option, "point id " + idText + " needs an input file");
    }
    if (id >= data->GetNumberOfPoints())
    {
      throw Error(option,
        "point id " + idText + " does not exist (the data has " +
          std::to_string(data->GetNumberOfPoints()) + " points)");
    }
    Point p{};
    data->GetPoint(static_cast<vtkIdType>(id), p.data());
    return p;
  }
  Point p{};
  std::istringstream in(text);
  char c1 = 0, c2 = 0, extra = 0;
  if (!(in >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || (in >> extra) ||
      !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
  {
    throw Error(option, "expected x,y,z or a point id (id:N), got '" + text + "'");
  }
  return p;
}

double Measure::distance(const Point& a, const Point& b)
{
  return std::sqrt(vtkMath::Distance2BetweenPoints(a.data(), b.data()));
}

double Measure::angleDegrees(const Point& a, const Point& vertex, const Point& c)
{
  double u[3], v[3];
  for (int i = 0; i < 3; ++i)
  {
    u[i] = a[i] - vertex[i];
    v[i] = c[i] - vertex[i];
  }
  const double nu = vtkMath::Norm(u), nv = vtkMath::Norm(v);
  if (!(nu > 0.0) || !(nv > 0.0))
  {
    throw Error("angle", "an end point coincides with the vertex; the angle is undefined");
  }
  // atan2 of |u x v| and u . v is accurate for small and near-180-degree angles alike.
  double cross[3];
  vtkMath::Cross(u, v, cross);
  return vtkMath::DegreesFromRadians(std::atan2(vtkMath::Norm(cross), vtkMath::Dot(u, v)));
}
} // namespace parallax
