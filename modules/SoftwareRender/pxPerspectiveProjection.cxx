// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxPerspectiveProjection.h"

#include "pxError.h"

#include <cmath>

namespace parallax
{
namespace
{
Vec3 normalized(const Vec3& v)
{
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return l > 0 ? Vec3{ v[0] / l, v[1] / l, v[2] / l } : v;
}

Vec3 cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
} // namespace

Transform PerspectiveProjection::lookAt(const Vec3& eye, const Vec3& focalPoint, const Vec3& up)
{
  const Vec3 f =
    normalized({ focalPoint[0] - eye[0], focalPoint[1] - eye[1], focalPoint[2] - eye[2] });
  const Vec3 s = normalized(cross(f, up));
  if (s[0] == 0 && s[1] == 0 && s[2] == 0)
  {
    throw Error("camera", "the view-up vector is parallel to the direction of view");
  }
  const Vec3 u = cross(s, f);
  Transform m({ s[0], s[1], s[2], 0, u[0], u[1], u[2], 0, -f[0], -f[1], -f[2], 0, 0, 0, 0, 1 });
  for (int r = 0; r < 3; ++r)
  {
    m(r, 3) = -(m(r, 0) * eye[0] + m(r, 1) * eye[1] + m(r, 2) * eye[2]);
  }
  return m;
}

Transform PerspectiveProjection::frustum(double l, double r, double b, double t, double n, double f)
{
  if (!(n > 0 && f > n && r != l && t != b))
  {
    throw Error("projection", "needs 0 < near < far and a window of non-zero size");
  }
  return Transform({ 2 * n / (r - l),
    0,
    (r + l) / (r - l),
    0, //
    0,
    2 * n / (t - b),
    (t + b) / (t - b),
    0, //
    0,
    0,
    -(f + n) / (f - n),
    -2 * f * n / (f - n), //
    0,
    0,
    -1,
    0 });
}

Transform PerspectiveProjection::symmetric(double viewAngleDeg, double aspect, double n, double f)
{
  if (!(viewAngleDeg > 0 && viewAngleDeg < 180 && aspect > 0))
  {
    throw Error("projection", "needs a view angle between 0 and 180 degrees and aspect > 0");
  }
  const double t = n * std::tan(viewAngleDeg * M_PI / 360.0);
  return frustum(-t * aspect, t * aspect, -t, t, n, f);
}

Vec3 PerspectiveProjection::centreOfProjection(const Transform& p)
{
  // Solve rows 0, 1 and 3 of P (x, y, z, 1)^T = 0 (Cramer's rule).
  const int rows[3] = { 0, 1, 3 };
  double a[3][3], c[3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      a[i][j] = p(rows[i], j);
    }
    c[i] = -p(rows[i], 3);
  }
  auto det3 = [](const double m[3][3])
  {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det3(a);
  if (std::abs(d) < 1e-300)
  {
    throw Error("projection",
      "has no centre of projection (parallel projections are not "
      "supported by the software renderer)");
  }
  Vec3 e;
  for (int k = 0; k < 3; ++k)
  {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        m[i][j] = j == k ? c[i] : a[i][j];
      }
    }
    e[k] = det3(m) / d;
  }
  return e;
}

WindowPoint PerspectiveProjection::toWindow(const Vec4& clip, int width, int height)
{
  const double invW = 1.0 / clip[3];
  WindowPoint w;
  w.X = (clip[0] * invW + 1.0) * 0.5 * width;
  w.Y = (clip[1] * invW + 1.0) * 0.5 * height;
  w.Depth = (clip[2] * invW + 1.0) * 0.5;
  w.InvW = invW;
  return w;
}
} // namespace parallax
