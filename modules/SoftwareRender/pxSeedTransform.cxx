// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSeedTransform.h"

namespace parallax
{
SeedTransform::SeedTransform()
  : M{ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 }
{
}

SeedTransform::SeedTransform(const std::array<double, 16>& seedRowMajor)
  : M(seedRowMajor)
{
}

SeedTransform SeedTransform::fromTransform(const Transform& columnVector)
{
  return SeedTransform(columnVector.seedMatrix());
}

Transform SeedTransform::toTransform() const
{
  return Transform::fromSeedMatrix(this->M);
}

SeedTransform SeedTransform::translation(double tx, double ty, double tz)
{
  return SeedTransform({ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, tx, ty, tz, 1 });
}

SeedTransform SeedTransform::scaling(double sx, double sy, double sz)
{
  return SeedTransform({ sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, sz, 0, 0, 0, 0, 1 });
}

// For row vectors the rotation matrices are the transposes of the column-vector ones: the
// sine that sits above the diagonal for p' = R p sits below it for P' = P . R.
SeedTransform SeedTransform::rotationX(double angleDeg)
{
  return fromTransform(Transform::rotation(angleDeg, { 1, 0, 0 }));
}

SeedTransform SeedTransform::rotationY(double angleDeg)
{
  return fromTransform(Transform::rotation(angleDeg, { 0, 1, 0 }));
}

SeedTransform SeedTransform::rotationZ(double angleDeg)
{
  return fromTransform(Transform::rotation(angleDeg, { 0, 0, 1 }));
}

SeedTransform SeedTransform::then(const SeedTransform& next) const
{
  std::array<double, 16> r{};
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      double s = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        s += this->M[i * 4 + k] * next.M[k * 4 + j];
      }
      r[i * 4 + j] = s;
    }
  }
  return SeedTransform(r);
}

Vec4 SeedTransform::apply(const Vec4& p) const
{
  Vec4 r;
  for (int j = 0; j < 4; ++j)
  {
    r[j] =
      p[0] * this->M[j] + p[1] * this->M[4 + j] + p[2] * this->M[8 + j] + p[3] * this->M[12 + j];
  }
  return r;
}

Vec3 SeedTransform::applyPoint(const Vec3& p) const
{
  return Transform::applyRowVector(p, this->M);
}

Vec3 SeedTransform::applyDirection(const Vec3& d) const
{
  const Vec4 r = this->apply({ d[0], d[1], d[2], 0.0 });
  return { r[0], r[1], r[2] };
}

SeedTransform SeedTransform::normalMatrix() const
{
  // With A the column-vector linear part (M = A^T), column normals go with (A^-1)^T, so row
  // normals go with its transpose A^-1: n' = n . A^-1 = n . (M^-1)^T. Translation dropped.
  Transform linear = this->toTransform();
  linear(0, 3) = linear(1, 3) = linear(2, 3) = 0.0;
  linear(3, 0) = linear(3, 1) = linear(3, 2) = 0.0;
  linear(3, 3) = 1.0;
  return SeedTransform(linear.inverse().rowMajor());
}
} // namespace parallax
