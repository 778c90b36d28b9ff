// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxPose_h
#define pxPose_h

#include <array>
#include <cmath>

namespace parallax
{
/**
 * A rigid pose for column vectors, y = R x + t (the convention of modules/Core and of the
 * `collide --poses` CSV). R is stored row by row: R[3 * row + column].
 *
 * apply() is the one place where a pose touches coordinates: the exact narrow phase works on
 * the doubles apply() returns ("exact on the transformed coordinates"), and independent checks
 * must use the same function to compare bit for bit.
 */
struct Pose
{
  std::array<double, 9> R{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::array<double, 3> T{ 0, 0, 0 };

  static Pose identity() { return Pose{}; }
  static Pose translation(double x, double y, double z)
  {
    Pose p;
    p.T = { x, y, z };
    return p;
  }
  /** Rotation about the unit axis (ax, ay, az) by angle radians, then translation t. */
  static Pose axisAngle(double ax, double ay, double az, double angle, std::array<double, 3> t)
  {
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    const double k = 1.0 - c;
    Pose p;
    p.R = { c + ax * ax * k,
      ax * ay * k - az * s,
      ax * az * k + ay * s, //
      ay * ax * k + az * s,
      c + ay * ay * k,
      ay * az * k - ax * s, //
      az * ax * k - ay * s,
      az * ay * k + ax * s,
      c + az * az * k };
    p.T = t;
    return p;
  }

  bool isIdentity() const
  {
    return this->R == Pose{}.R && this->T[0] == 0.0 && this->T[1] == 0.0 && this->T[2] == 0.0;
  }

  /** y = R x + t, evaluated left to right in double precision. */
  void apply(const double x[3], double y[3]) const
  {
    const double x0 = x[0];
    const double x1 = x[1];
    const double x2 = x[2];
    y[0] = this->R[0] * x0 + this->R[1] * x1 + this->R[2] * x2 + this->T[0];
    y[1] = this->R[3] * x0 + this->R[4] * x1 + this->R[5] * x2 + this->T[1];
    y[2] = this->R[6] * x0 + this->R[7] * x1 + this->R[8] * x2 + this->T[2];
  }
  std::array<double, 3> apply(const std::array<double, 3>& x) const
  {
    std::array<double, 3> y;
    this->apply(x.data(), y.data());
    return y;
  }
  /** R v (no translation). */
  std::array<double, 3> rotate(const std::array<double, 3>& v) const
  {
    return { this->R[0] * v[0] + this->R[1] * v[1] + this->R[2] * v[2],
      this->R[3] * v[0] + this->R[4] * v[1] + this->R[5] * v[2],
      this->R[6] * v[0] + this->R[7] * v[1] + this->R[8] * v[2] };
  }
  /** The inverse for an orthonormal R: x = R^T (y - t). */
  Pose inverse() const
  {
    Pose p;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        p.R[3 * i + j] = this->R[3 * j + i];
      }
    }
    const std::array<double, 3> rt = p.rotate(this->T);
    p.T = { -rt[0], -rt[1], -rt[2] };
    return p;
  }
  /** this * other: applies other first. */
  Pose operator*(const Pose& other) const
  {
    Pose p;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        p.R[3 * i + j] = this->R[3 * i] * other.R[j] + this->R[3 * i + 1] * other.R[3 + j] +
                         this->R[3 * i + 2] * other.R[6 + j];
      }
    }
    const std::array<double, 3> rt = this->rotate(other.T);
    p.T = { rt[0] + this->T[0], rt[1] + this->T[1], rt[2] + this->T[2] };
    return p;
  }
  /** Largest deviation of R^T R from the identity (0 for a rotation up to rounding). */
  double orthonormalityError() const
  {
    double worst = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        const double d = this->R[i] * this->R[j] + this->R[3 + i] * this->R[3 + j] +
                         this->R[6 + i] * this->R[6 + j] - (i == j ? 1.0 : 0.0);
        worst = std::fmax(worst, std::fabs(d));
      }
    }
    return worst;
  }
};
} // namespace parallax

#endif
