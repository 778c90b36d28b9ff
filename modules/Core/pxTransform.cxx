// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTransform.h"

#include "pxError.h"

#include <vtkMath.h>
#include <vtkMatrix4x4.h>

#include <cmath>

namespace parallax
{
Transform::Transform()
  : M{ 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 }
{
}

Transform::Transform(const std::array<double, 16>& rowMajor)
  : M(rowMajor)
{
}

Transform Transform::translation(const Vec3& t)
{
  Transform r;
  r(0, 3) = t[0];
  r(1, 3) = t[1];
  r(2, 3) = t[2];
  return r;
}

Transform Transform::scale(const Vec3& s)
{
  Transform r;
  r(0, 0) = s[0];
  r(1, 1) = s[1];
  r(2, 2) = s[2];
  return r;
}

Transform Transform::rotation(double angleDeg, const Vec3& axis)
{
  const double len = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (len == 0.0)
  {
    throw Error("rotation", "the rotation axis has zero length");
  }
  const double x = axis[0] / len, y = axis[1] / len, z = axis[2] / len;
  const double a = vtkMath::RadiansFromDegrees(angleDeg);
  const double c = std::cos(a), s = std::sin(a), t = 1.0 - c;
  // Rodrigues' formula for column vectors.
  return Transform({ t * x * x + c,
    t * x * y - s * z,
    t * x * z + s * y,
    0, //
    t * x * y + s * z,
    t * y * y + c,
    t * y * z - s * x,
    0, //
    t * x * z - s * y,
    t * y * z + s * x,
    t * z * z + c,
    0, //
    0,
    0,
    0,
    1 });
}

Transform Transform::fromTRS(const Vec3& translate, const Vec3& rotateDeg, const Vec3& s)
{
  return translation(translate) * rotation(rotateDeg[2], { 0, 0, 1 }) *
         rotation(rotateDeg[1], { 0, 1, 0 }) * rotation(rotateDeg[0], { 1, 0, 0 }) * scale(s);
}

Transform Transform::fromSeedMatrix(const std::array<double, 16>& rowMajorSeed)
{
  return Transform(rowMajorSeed).transposed();
}

Transform Transform::operator*(const Transform& rhs) const
{
  Transform r;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        sum += (*this)(i, k) * rhs(k, j);
      }
      r(i, j) = sum;
    }
  }
  return r;
}

bool Transform::isIdentity(double tolerance) const
{
  return this->isApprox(Transform(), tolerance);
}

bool Transform::isApprox(const Transform& rhs, double tolerance) const
{
  for (int i = 0; i < 16; ++i)
  {
    if (std::abs(this->M[i] - rhs.M[i]) > tolerance)
    {
      return false;
    }
  }
  return true;
}

Transform Transform::inverse() const
{
  double in[16];
  double out[16];
  for (int i = 0; i < 16; ++i)
  {
    in[i] = this->M[i];
  }
  if (vtkMatrix4x4::Determinant(in) == 0.0)
  {
    throw Error("transform", "the matrix is singular and has no inverse");
  }
  vtkMatrix4x4::Invert(in, out);
  Transform r;
  for (int i = 0; i < 16; ++i)
  {
    r.M[i] = out[i];
  }
  return r;
}

Transform Transform::transposed() const
{
  Transform r;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      r(i, j) = (*this)(j, i);
    }
  }
  return r;
}

Vec3 Transform::applyPoint(const Vec3& p) const
{
  double out[4];
  for (int i = 0; i < 4; ++i)
  {
    out[i] = (*this)(i, 0) * p[0] + (*this)(i, 1) * p[1] + (*this)(i, 2) * p[2] + (*this)(i, 3);
  }
  const double w = out[3] != 0.0 ? out[3] : 1.0;
  return { out[0] / w, out[1] / w, out[2] / w };
}

Vec3 Transform::applyDirection(const Vec3& d) const
{
  Vec3 out{};
  for (int i = 0; i < 3; ++i)
  {
    out[i] = (*this)(i, 0) * d[0] + (*this)(i, 1) * d[1] + (*this)(i, 2) * d[2];
  }
  return out;
}

Vec3 Transform::applyRowVector(const Vec3& p, const std::array<double, 16>& seedMatrix)
{
  const double row[4] = { p[0], p[1], p[2], 1.0 };
  double out[4] = { 0, 0, 0, 0 };
  for (int j = 0; j < 4; ++j)
  {
    for (int k = 0; k < 4; ++k)
    {
      out[j] += row[k] * seedMatrix[k * 4 + j];
    }
  }
  const double w = out[3] != 0.0 ? out[3] : 1.0;
  return { out[0] / w, out[1] / w, out[2] / w };
}

void Transform::toVtk(vtkMatrix4x4* out) const
{
  out->DeepCopy(this->M.data());
}

Transform Transform::fromVtk(const vtkMatrix4x4* in)
{
  Transform r;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      r(i, j) = in->GetElement(i, j);
    }
  }
  return r;
}
} // namespace parallax
