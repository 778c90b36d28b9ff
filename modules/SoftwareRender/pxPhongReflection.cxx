// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPhongReflection.h"

#include <cmath>

namespace parallax
{
namespace
{
inline double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline Vec3 unit(const Vec3& v)
{
  const double l = std::sqrt(dot(v, v));
  return l > 0 ? Vec3{ v[0] / l, v[1] / l, v[2] / l } : Vec3{ 0, 0, 0 };
}
} // namespace

PhongReflection::PhongReflection(const std::vector<SoftwareLight>& lights,
  const Transform& view,
  const Color3& ambientLight,
  Highlight highlight,
  bool localViewer,
  const Vec3& eye)
  : Ambient(ambientLight)
  , Mode(highlight)
  , LocalViewer(localViewer)
  , Eye(eye)
{
  for (const SoftwareLight& l : lights)
  {
    ViewLight v;
    v.Directional = l.Kind == SoftwareLight::Type::Directional;
    const bool world = l.Space == SoftwareLight::Frame::World;
    if (v.Directional)
    {
      v.Vector = unit(world ? view.applyDirection(l.Vector) : l.Vector);
    }
    else
    {
      v.Vector = world ? view.applyPoint(l.Vector) : l.Vector;
    }
    for (int c = 0; c < 3; ++c)
    {
      v.Radiance[c] = l.Color[c] * l.Intensity;
    }
    this->Lights.push_back(v);
  }
}

Color3 PhongReflection::shade(const Vec3& p,
  const Vec3& n,
  const Coefficients& k,
  const Color3& color) const
{
  Color3 out;
  for (int c = 0; c < 3; ++c)
  {
    out[c] = this->Ambient[c] * k.Ka * color[c];
  }
  const Vec3 v = this->LocalViewer
                   ? unit({ this->Eye[0] - p[0], this->Eye[1] - p[1], this->Eye[2] - p[2] })
                   : Vec3{ 0, 0, 1 };
  for (const ViewLight& light : this->Lights)
  {
    const Vec3 l =
      light.Directional
        ? light.Vector
        : unit({ light.Vector[0] - p[0], light.Vector[1] - p[1], light.Vector[2] - p[2] });
    const double ln = dot(l, n);
    if (ln <= 0.0)
    {
      continue;
    }
    double s = 0.0;
    if (k.Ks > 0.0)
    {
      double c;
      if (this->Mode == Highlight::ReflectionVector)
      {
        const Vec3 r{ 2 * ln * n[0] - l[0], 2 * ln * n[1] - l[1], 2 * ln * n[2] - l[2] };
        c = dot(r, v);
      }
      else
      {
        c = dot(n, unit({ l[0] + v[0], l[1] + v[1], l[2] + v[2] }));
      }
      s = c > 0.0 ? k.Ks * std::pow(c, k.N) : 0.0;
    }
    for (int ch = 0; ch < 3; ++ch)
    {
      out[ch] += light.Radiance[ch] * (k.Kd * color[ch] * ln + s * k.SpecularColor[ch]);
    }
  }
  return out;
}
} // namespace parallax
