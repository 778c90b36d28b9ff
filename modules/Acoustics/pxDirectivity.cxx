// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxDirectivity.h"

#include "pxError.h"

#include <cmath>
#include <utility>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

const std::vector<std::pair<std::string, double>>& patterns()
{
  static const std::vector<std::pair<std::string, double>> list{ { "omni", 1.0 },
    { "subcardioid", 0.7 },
    { "cardioid", 0.5 },
    { "supercardioid", 0.37 },
    { "hypercardioid", 0.25 },
    { "figure8", 0.0 } };
  return list;
}
}

double Directivity::gain(const Vec3& source, const Vec3& listener) const
{
  if (this->Alpha == 1.0)
  {
    return 1.0;
  }
  const Vec3 d{ listener[0] - source[0], listener[1] - source[1], listener[2] - source[2] };
  const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (r == 0.0)
  {
    return 1.0;
  }
  const double c = (d[0] * this->Axis[0] + d[1] * this->Axis[1] + d[2] * this->Axis[2]) / r;
  return this->Alpha + (1.0 - this->Alpha) * c;
}

double Directivity::gainAt(double thetaDeg) const
{
  return this->Alpha + (1.0 - this->Alpha) * std::cos(thetaDeg * Pi / 180.0);
}

Directivity Directivity::firstOrder(double alpha, const Vec3& axis)
{
  if (!(alpha >= 0.0 && alpha <= 1.0))
  {
    throw Error("directivity", "alpha must be between 0 and 1, got " + std::to_string(alpha));
  }
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!(n > 1e-12) || !std::isfinite(n))
  {
    throw Error("directivity", "the axis must be a finite, non-zero vector");
  }
  Directivity d;
  d.Alpha = alpha;
  d.Axis = { axis[0] / n, axis[1] / n, axis[2] / n };
  return d;
}

Directivity Directivity::pattern(const std::string& name, const Vec3& axis)
{
  for (const auto& [key, alpha] : patterns())
  {
    if (key == name)
    {
      return firstOrder(alpha, axis);
    }
  }
  std::string known;
  for (const auto& p : patterns())
  {
    known += (known.empty() ? "" : ", ") + p.first;
  }
  throw Error("directivity", "unknown pattern '" + name + "' (known: " + known + ")");
}

std::vector<std::string> Directivity::patternNames()
{
  std::vector<std::string> names;
  for (const auto& p : patterns())
  {
    names.push_back(p.first);
  }
  return names;
}
} // namespace parallax
