// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSoftwareLight.h"

#include <cmath>

namespace parallax
{
SoftwareLight SoftwareLight::headlight(double intensity)
{
  return directional({ 0, 0, 1 }, Frame::Camera, intensity);
}

SoftwareLight SoftwareLight::directional(const Vec3& towardsLight,
  Frame space,
  double intensity,
  const std::array<double, 3>& color)
{
  SoftwareLight l;
  l.Kind = Type::Directional;
  l.Space = space;
  l.Vector = towardsLight;
  l.Intensity = intensity;
  l.Color = color;
  return l;
}

SoftwareLight SoftwareLight::point(const Vec3& position,
  Frame space,
  double intensity,
  const std::array<double, 3>& color)
{
  SoftwareLight l = directional(position, space, intensity, color);
  l.Kind = Type::Point;
  return l;
}

Vec3 SoftwareLight::directionAngle(double elevationDeg, double azimuthDeg)
{
  const double e = elevationDeg * M_PI / 180.0, a = azimuthDeg * M_PI / 180.0;
  return { std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a) };
}

std::vector<SoftwareLight> SoftwareLight::lightKit()
{
  // vtkLightKit's warmth colours, read off its warmth table at 0.6 (key), 0.4 (fill) and 0.5
  // (head and back lights).
  const std::array<double, 3> key{ 1.0, 0.9723, 0.9022 };
  const std::array<double, 3> fill{ 0.9082, 0.9331, 1.0 };
  const std::array<double, 3> neutral{ 0.9998, 0.9998, 0.9998 };
  const double k = 0.75;
  return { directional({ 0, 0, 1 }, Frame::Camera, k / 3.0, neutral),
    directional(directionAngle(50, 10), Frame::Camera, k, key),
    directional(directionAngle(-75, -10), Frame::Camera, k / 3.0, fill),
    directional(directionAngle(0, 110), Frame::Camera, k / 3.5, neutral),
    directional(directionAngle(0, -110), Frame::Camera, k / 3.5, neutral) };
}
} // namespace parallax
