// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTransform_h
#define pxTransform_h

#include "ParallaxCoreModule.h"

#include <array>

class vtkMatrix4x4;

namespace parallax
{
using Vec3 = std::array<double, 3>;

/**
 * A homogeneous 4x4 transform.
 *
 * Convention (the one place it is decided): Parallax stores and composes transforms the way
 * VTK does, for COLUMN vectors, p' = M p, row-major storage M(row, col), translation in the
 * last column. A product A * B applies B first.
 *
 * The seed (lecture II.2) writes points as ROW vectors, P' = P . M, with the translation in
 * the bottom row. Its matrices are the transposes of ours: seedMatrix() returns M^T, and
 * fromSeedMatrix() takes one. A seed chain P . M1 . M2 (M1 first) equals (M2^T M1^T)^T, i.e.
 * fromSeedMatrix(M1 . M2) == fromSeedMatrix(M2) * fromSeedMatrix(M1). Code that follows the
 * seed's derivations step by step (projection, II.6.4) says so and converts at its boundary.
 *
 * Angles are in degrees (as in VTK and the scene file).
 */
class PARALLAXCORE_EXPORT Transform
{
public:
  /** Identity. */
  Transform();
  /** From 16 values, row-major, column-vector convention. */
  explicit Transform(const std::array<double, 16>& rowMajor);

  static Transform identity() { return Transform(); }
  static Transform translation(const Vec3& t);
  static Transform scale(const Vec3& s);
  /** Rotation by angleDeg about a (not necessarily unit) axis, right-handed. */
  static Transform rotation(double angleDeg, const Vec3& axis);
  /**
   * translate * Rz * Ry * Rx * scale (VTK's actor order for Orientation, with rotations
   * applied X first, then Y, then Z, all about fixed axes).
   */
  static Transform fromTRS(const Vec3& translate, const Vec3& rotateDeg, const Vec3& scale);
  /** Build from a row-vector matrix as printed in the seed (translation in the bottom row). */
  static Transform fromSeedMatrix(const std::array<double, 16>& rowMajorSeed);

  double operator()(int row, int col) const { return this->M[row * 4 + col]; }
  double& operator()(int row, int col) { return this->M[row * 4 + col]; }
  const std::array<double, 16>& rowMajor() const { return this->M; }

  Transform operator*(const Transform& rhs) const;
  bool operator==(const Transform& rhs) const { return this->M == rhs.M; }
  bool isIdentity(double tolerance = 0.0) const;
  bool isApprox(const Transform& rhs, double tolerance) const;

  /** General 4x4 inverse; throws parallax::Error for a singular matrix. */
  Transform inverse() const;
  Transform transposed() const;
  /** The same transform written for the seed's row vectors (the transpose). */
  std::array<double, 16> seedMatrix() const { return this->transposed().M; }

  /** p' = M (p, 1), divided by w. */
  Vec3 applyPoint(const Vec3& p) const;
  /** d' = upper 3x3 of M times d (no translation). */
  Vec3 applyDirection(const Vec3& d) const;
  /** The seed's P' = P . Mseed for a row vector P with w = 1, divided by w. */
  static Vec3 applyRowVector(const Vec3& p, const std::array<double, 16>& seedMatrix);

  void toVtk(vtkMatrix4x4* out) const;
  static Transform fromVtk(const vtkMatrix4x4* in);

private:
  std::array<double, 16> M;
};
} // namespace parallax

#endif
