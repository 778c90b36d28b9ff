// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxOffAxisProjection.h"

#include "pxError.h"
#include "pxVectorMath.h"

#include <cmath>
#include <sstream>

namespace parallax
{
namespace
{
/** Row-major 4x4 product for the seed's row-vector matrices: (A . B). */
std::array<double, 16> mul(const std::array<double, 16>& a, const std::array<double, 16>& b)
{
  std::array<double, 16> r{};
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        s += a[i * 4 + k] * b[k * 4 + j];
      }
      r[i * 4 + j] = s;
    }
  }
  return r;
}

void checkEye(const Screen& screen, const Vec3& eye, double n, double f)
{
  const double d = screen.distance(eye);
  if (!(d > 0.0))
  {
    std::ostringstream msg;
    msg << "the eye (" << eye[0] << ", " << eye[1] << ", " << eye[2] << ") is "
        << (d == 0.0 ? "on" : "behind") << " the screen plane";
    throw Error(screen.Name.empty() ? "screen" : screen.Name, msg.str());
  }
  if (!(n > 0.0) || !(f > n))
  {
    throw Error(screen.Name.empty() ? "screen" : screen.Name, "need 0 < near < far");
  }
}
} // namespace

Vec3 Screen::upperRight() const
{
  return add(this->LowerRight, sub(this->UpperLeft, this->LowerLeft));
}

Vec3 Screen::centre() const
{
  const Vec3 ur = this->upperRight();
  return { (this->LowerLeft[0] + ur[0]) / 2,
    (this->LowerLeft[1] + ur[1]) / 2,
    (this->LowerLeft[2] + ur[2]) / 2 };
}

double Screen::width() const
{
  return norm(sub(this->LowerRight, this->LowerLeft));
}

double Screen::height() const
{
  return norm(sub(this->UpperLeft, this->LowerLeft));
}

Vec3 Screen::right() const
{
  return normalized(sub(this->LowerRight, this->LowerLeft));
}

Vec3 Screen::up() const
{
  return normalized(sub(this->UpperLeft, this->LowerLeft));
}

Vec3 Screen::normal() const
{
  return normalized(cross(this->right(), this->up()));
}

Transform Screen::frameAt(const Vec3& origin) const
{
  const Vec3 vr = this->right(), vu = this->up(), vn = this->normal();
  // clang-format off
  return Transform({ vr[0], vr[1], vr[2], -dot(vr, origin),
                     vu[0], vu[1], vu[2], -dot(vu, origin),
                     vn[0], vn[1], vn[2], -dot(vn, origin),
                     0,     0,     0,     1 });
  // clang-format on
}

Transform Screen::roomToScreen() const
{
  return this->frameAt(this->centre());
}

double Screen::distance(const Vec3& p) const
{
  return dot(this->normal(), sub(p, this->LowerLeft));
}

Vec3 EyeProjection::ndc(const Vec3& roomPoint) const
{
  return this->viewProjection().applyPoint(roomPoint);
}

EyeProjection OffAxisProjection::kooima(const Screen& screen, const Vec3& pe, double n, double f)
{
  checkEye(screen, pe, n, f);
  const Vec3 pa = screen.LowerLeft, pb = screen.LowerRight, pc = screen.UpperLeft;
  const Vec3 vr = screen.right(), vu = screen.up(), vn = screen.normal();
  const Vec3 va = sub(pa, pe), vb = sub(pb, pe), vc = sub(pc, pe);
  const double d = -dot(vn, va);
  EyeProjection out;
  Frustum& fr = out.Extents;
  fr.Left = dot(vr, va) * n / d;
  fr.Right = dot(vr, vb) * n / d;
  fr.Bottom = dot(vu, va) * n / d;
  fr.Top = dot(vu, vc) * n / d;
  fr.Near = n;
  fr.Far = f;
  const double l = fr.Left, r = fr.Right, b = fr.Bottom, t = fr.Top;
  // clang-format off
  out.Projection = Transform({ 2 * n / (r - l), 0,               (r + l) / (r - l),    0,
                               0,               2 * n / (t - b), (t + b) / (t - b),    0,
                               0,               0,               -(f + n) / (f - n),   -2 * f * n / (f - n),
                               0,               0,               -1,                   0 });
  // clang-format on
  // M^T (rows vr, vu, vn) times T(-pe): the screen's frame with its origin at the eye.
  out.View = screen.frameAt(pe);
  return out;
}

std::array<std::array<double, 16>, 6> OffAxisProjection::sixSteps(const Vec3& e,
  double w,
  double h,
  double cx,
  double cy,
  double nearZ,
  double farZ)
{
  const double ez = e[2];
  // 1. Shear so that the eye lies on the line through the window centre parallel to z; the
  //    window plane z = 0 is unchanged. (The printed P1 is the case cx = cy = 0.)
  const std::array<double, 16> shear = {
    1, 0, 0, 0, 0, 1, 0, 0, -(e[0] - cx) / ez, -(e[1] - cy) / ez, 1, 0, 0, 0, 0, 1
  };
  // 2. Translate the eye to the origin (and the window centre onto the z axis).
  const std::array<double, 16> translate = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -cx, -cy, -ez, 1 };
  // 3. Scale the window to the unit square's edges +-1 (at the window's depth).
  const std::array<double, 16> scale = { 2 / w, 0, 0, 0, 0, 2 / h, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
  // 4. Perspective scaling as a function of z: (x, y, z, 1) -> (x Ez, y Ez, 1, -z).
  const std::array<double, 16> perspective = { ez, 0, 0, 0, 0, ez, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0 };
  // 5. Scale z so that the volume between near and far has length 2.
  const double k = 2 * (farZ - ez) * (nearZ - ez) / (farZ - nearZ);
  const std::array<double, 16> zscale = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, k, 0, 0, 0, 0, 1 };
  // 6. Translate z so that the volume is symmetric about the origin (near -> -1, far -> +1).
  const double tz = -(2 * ez - farZ - nearZ) / (farZ - nearZ);
  const std::array<double, 16> ztranslate = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, tz, 1 };
  return { shear, translate, scale, perspective, zscale, ztranslate };
}

std::array<double, 16> OffAxisProjection::sixStepSeedMatrix(const Vec3& e,
  double w,
  double h,
  double cx,
  double cy,
  double nearZ,
  double farZ)
{
  const auto steps = sixSteps(e, w, h, cx, cy, nearZ, farZ);
  std::array<double, 16> m = steps[0];
  for (int i = 1; i < 6; ++i)
  {
    m = mul(m, steps[i]); // P . P1 . P2 ... : each step applies after the previous one
  }
  return m;
}

Transform OffAxisProjection::sixStep(const Screen& screen,
  const Vec3& eye,
  double n,
  double f,
  const Vec3& frameOrigin)
{
  checkEye(screen, eye, n, f);
  // Room -> frame: axes of the screen, origin at frameOrigin (on the screen plane).
  const Transform frame = screen.frameAt(frameOrigin);
  const Vec3 e = frame.applyPoint(eye);
  const Vec3 c = frame.applyPoint(screen.centre());
  // The seed's near and far are z coordinates of the clipping planes in this frame.
  const double nearZ = e[2] - n, farZ = e[2] - f;
  const auto seed = sixStepSeedMatrix(e, screen.width(), screen.height(), c[0], c[1], nearZ, farZ);
  return Transform::fromSeedMatrix(seed) * frame;
}

std::array<double, 16> OffAxisProjection::simpleCentralSeedMatrix(double d)
{
  if (!(d > 0.0))
  {
    throw Error("projection", "the screen distance d must be positive");
  }
  return { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1 / d, 0, 0, 0, 0 };
}
} // namespace parallax
