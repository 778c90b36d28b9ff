// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxClipPlane.h"

#include "pxError.h"

#include <cmath>
#include <sstream>

namespace parallax
{
double ClipPlane::value(const Vec3& p) const
{
  return this->Normal[0] * p[0] + this->Normal[1] * p[1] + this->Normal[2] * p[2] + this->D;
}

ClipPlane ClipPlane::flipped() const
{
  ClipPlane f = *this;
  f.Normal = { -this->Normal[0], -this->Normal[1], -this->Normal[2] };
  f.D = -this->D;
  return f;
}

Vec3 ClipPlane::origin() const
{
  const Vec3& n = this->Normal;
  const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  if (nn <= 0.0)
  {
    return { 0, 0, 0 };
  }
  const double s = -this->D / nn;
  return { s * n[0], s * n[1], s * n[2] };
}

std::array<double, 4> ClipPlane::inClipSpace(const Transform& worldToClip) const
{
  // c = M w, so n . w = (n, d) . M^-1 c = (M^-T (n, d)) . c.
  const Transform inv = worldToClip.inverse();
  const double p[4] = { this->Normal[0], this->Normal[1], this->Normal[2], this->D };
  std::array<double, 4> q{ 0, 0, 0, 0 };
  for (int i = 0; i < 4; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      q[static_cast<std::size_t>(i)] += inv(k, i) * p[k];
    }
  }
  return q;
}

ClipPlane ClipPlane::parse(const std::string& text, const std::string& source)
{
  std::istringstream in(text);
  double v[4];
  char comma = 0;
  bool ok = static_cast<bool>(in >> v[0]);
  for (int i = 1; ok && i < 4; ++i)
  {
    ok = (in >> comma) && comma == ',' && (in >> v[i]);
  }
  char extra = 0;
  if (!ok || (in >> extra))
  {
    throw Error(source, "expected a plane nx,ny,nz,d (four numbers), got '" + text + "'");
  }
  for (double x : v)
  {
    if (!std::isfinite(x))
    {
      throw Error(source, "the plane '" + text + "' has a value that is not finite");
    }
  }
  if (v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0)
  {
    throw Error(source, "the plane '" + text + "' has a zero normal");
  }
  ClipPlane p;
  p.Normal = { v[0], v[1], v[2] };
  p.D = v[3];
  return p;
}
} // namespace parallax
