// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxRigidMotion_h
#define pxRigidMotion_h

#include "pxPose.h"

#include <array>
#include <cmath>

namespace parallax
{
/**
 * The motion of a rigid body over one step, s in [0, 1]: its centre (a point fixed in the
 * body, given in the body's own frame) moves on the straight line from Start.apply(Centre)
 * by s * Displacement, and the body turns about that centre by s * Angle about the unit world
 * axis Axis (constant angular velocity). at(0) is Start; at(1) the end pose.
 *
 * speedBound(r) bounds how far any point within distance r of the centre moves per unit of s:
 * |Displacement| + Angle * r (the chord of an arc is at most its length).
 */
struct RigidMotion
{
  Pose Start;
  std::array<double, 3> Centre{ 0, 0, 0 };
  std::array<double, 3> Displacement{ 0, 0, 0 };
  std::array<double, 3> Axis{ 0, 0, 1 };
  double Angle = 0.0;

  static RigidMotion still(const Pose& pose, const std::array<double, 3>& centre)
  {
    RigidMotion m;
    m.Start = pose;
    m.Centre = centre;
    return m;
  }

  /**
   * From two poses: the centre's displacement and the rotation R1 R0^T as axis and angle in
   * [0, pi]. at(1) equals end up to rounding.
   */
  static RigidMotion between(const Pose& start,
    const Pose& end,
    const std::array<double, 3>& centre)
  {
    RigidMotion m = still(start, centre);
    const auto c0 = start.apply(centre);
    const auto c1 = end.apply(centre);
    m.Displacement = { c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2] };
    Pose q0;
    q0.R = start.R;
    Pose q1;
    q1.R = end.R;
    const Pose q = q1 * q0.inverse();
    const auto& R = q.R;
    // The angle from both the trace (cos) and the skew part (2 sin times the axis), by atan2:
    // accurate over the whole range [0, pi].
    std::array<double, 3> axis{ R[7] - R[5], R[2] - R[6], R[3] - R[1] };
    double l = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    const double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
    m.Angle = std::atan2(0.5 * l, c);
    if (m.Angle > 2.0)
    {
      // Near pi the skew part vanishes: the axis from the symmetric part,
      // (R + R^T) / 2 - cos I = (1 - cos) a a^T, column of the largest diagonal entry.
      const double cosine = std::cos(m.Angle);
      double b[3][3];
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          b[i][j] = 0.5 * (R[3 * i + j] + R[3 * j + i]) - (i == j ? cosine : 0.0);
        }
      }
      int best = 0;
      for (int j = 1; j < 3; ++j)
      {
        if (b[j][j] > b[best][best])
        {
          best = j;
        }
      }
      std::array<double, 3> col{ b[0][best], b[1][best], b[2][best] };
      // Keep the sign of the skew part where it is still meaningful.
      if (col[0] * axis[0] + col[1] * axis[1] + col[2] * axis[2] < 0.0)
      {
        col = { -col[0], -col[1], -col[2] };
      }
      axis = col;
      l = std::sqrt(col[0] * col[0] + col[1] * col[1] + col[2] * col[2]);
    }
    if (l > 0.0 && m.Angle > 0.0)
    {
      m.Axis = { axis[0] / l, axis[1] / l, axis[2] / l };
    }
    else
    {
      m.Angle = 0.0;
    }
    return m;
  }

  Pose at(double s) const
  {
    if (s == 0.0)
    {
      return this->Start;
    }
    const Pose turn =
      Pose::axisAngle(this->Axis[0], this->Axis[1], this->Axis[2], s * this->Angle, {});
    Pose p;
    p.R = (turn * Pose{ this->Start.R, { 0, 0, 0 } }).R;
    const auto c0 = this->Start.apply(this->Centre);
    const auto rc = p.rotate(this->Centre);
    for (int k = 0; k < 3; ++k)
    {
      p.T[k] = c0[k] + s * this->Displacement[k] - rc[k];
    }
    return p;
  }

  double speedBound(double radius) const
  {
    const auto& d = this->Displacement;
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + std::fabs(this->Angle) * radius;
  }
};
} // namespace parallax

#endif
