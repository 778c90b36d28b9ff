// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxVectorMath_h
#define pxVectorMath_h

#include "pxTransform.h" // for parallax::Vec3

#include <cmath>

namespace parallax
{
// Small 3-vector helpers shared by the projection, perception and view code.
inline Vec3 sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 add(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
/** a + s d */
inline Vec3 addScaled(const Vec3& a, const Vec3& d, double s)
{
  return { a[0] + s * d[0], a[1] + s * d[1], a[2] + s * d[2] };
}
inline double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double norm(const Vec3& a)
{
  return std::sqrt(dot(a, a));
}
/** a / |a|, or a itself when it has zero length. */
inline Vec3 normalized(const Vec3& a)
{
  const double n = norm(a);
  return n > 0 ? Vec3{ a[0] / n, a[1] / n, a[2] / n } : a;
}
} // namespace parallax

#endif
