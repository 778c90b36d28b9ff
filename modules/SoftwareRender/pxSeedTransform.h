// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSeedTransform_h
#define pxSeedTransform_h

#include "ParallaxSoftwareRenderModule.h"

#include "pxTransform.h"

#include <array>

namespace parallax
{
using Vec4 = std::array<double, 4>;

/**
 * Stage 1 of the software pipeline: transforms written the seed's way (lecture II.2), points
 * as ROW vectors, P' = P . M, translation in the bottom row, homogeneous w = 1.
 *
 * A chain P . M1 . M2 applies M1 first; then() builds it left to right in that reading
 * order. The matrix is parallax::Transform::seedMatrix() of the column-vector transform, so
 * fromTransform(A).then(fromTransform(B)) == fromTransform(B * A). Nothing here converts
 * implicitly: the renderer takes its column-vector inputs (node world transforms, the
 * camera's view and projection) through fromTransform() once per mesh and then only ever
 * multiplies row vectors by seed matrices, as the lecture does.
 */
class PARALLAXSOFTWARERENDER_EXPORT SeedTransform
{
public:
  /** Identity. */
  SeedTransform();
  /** A seed (row-vector) matrix, row-major as printed. */
  explicit SeedTransform(const std::array<double, 16>& seedRowMajor);

  static SeedTransform fromTransform(const Transform& columnVector);
  Transform toTransform() const;

  /** T(tx, ty, tz): the bottom row is (tx, ty, tz, 1). */
  static SeedTransform translation(double tx, double ty, double tz);
  static SeedTransform scaling(double sx, double sy, double sz);
  /** Right-handed rotation by angleDeg about the x, y or z axis, for row vectors. */
  static SeedTransform rotationX(double angleDeg);
  static SeedTransform rotationY(double angleDeg);
  static SeedTransform rotationZ(double angleDeg);

  /** P . this . next: this first, then next (the seed's reading order). */
  SeedTransform then(const SeedTransform& next) const;

  /** (X, Y, Z, w) = (x, y, z, w) . M. */
  Vec4 apply(const Vec4& row) const;
  /** (x, y, z, 1) . M, divided by w (Transform::applyRowVector). */
  Vec3 applyPoint(const Vec3& p) const;
  /** (x, y, z, 0) . M: directions ignore the translation row. */
  Vec3 applyDirection(const Vec3& d) const;
  /**
   * The matrix that carries surface normals for row vectors: n' = n . (M^-1)^T over the
   * upper 3x3 (normals are not directions when M scales unevenly or shears). Throws
   * parallax::Error for a singular M.
   */
  SeedTransform normalMatrix() const;

  double operator()(int row, int col) const { return this->M[row * 4 + col]; }
  const std::array<double, 16>& matrix() const { return this->M; }

private:
  std::array<double, 16> M;
};
} // namespace parallax

#endif
