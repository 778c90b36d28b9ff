// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxRigidFit_h
#define pxRigidFit_h

#include "ParallaxKinematicsModule.h"

#include <array>
#include <cstddef>
#include <limits>

namespace parallax
{
/** How fitRigid computes the rotation; both give the same least-squares optimum. */
enum class RigidFitMethod
{
  /**
   * Closed-form eigen-decomposition of C^T C followed by one Newton step on the rotation
   * (quadratic convergence, so the result agrees with Svd to about 1e-13); it falls back to
   * Svd where that step is not safe (near-degenerate configurations, large correction).
   */
  Fast,
  /** Eigen's two-sided Jacobi SVD of C (the reference). */
  Svd
};

struct RigidFitOptions
{
  /**
   * A fit is flagged degenerate when s2 / s1 (second over first singular value of C) is
   * below this ratio: the markers are (nearly) collinear and the rotation about their line is
   * not determined by the data. Also degenerate: s1 == 0 (all used markers coincide).
   */
  double DegeneracyRatio = 1e-2;
  RigidFitMethod Method = RigidFitMethod::Fast;
};

/**
 * A least-squares rigid pose y = R x + p (seed VI, Soederkvist & Wedin 1993).
 * R is row-major (R[3 * i + j] = R_ij), maps segment coordinates to lab coordinates.
 */
struct RigidFit
{
  /** At least 3 markers with valid data and a positive weight were used. */
  bool Valid = false;
  /** Collinear (or coincident) markers: see RigidFitOptions::DegeneracyRatio. */
  bool Degenerate = false;
  int MarkersUsed = 0;
  std::array<double, 9> R{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::array<double, 3> p{ 0, 0, 0 };
  /** Singular values of the weighted covariance C / sum_i w_i, descending. */
  std::array<double, 3> SingularValues{ 0, 0, 0 };
  /** sqrt(sum_i w_i |R x_i + p - y_i|^2 / sum_i w_i) over the used markers (NaN if invalid). */
  double Rms = std::numeric_limits<double>::quiet_NaN();
};

/**
 * Fit y_i = R x_i + p over n markers: x and y hold n points (3 doubles each), weights n
 * non-negative numbers or nullptr for all 1. A marker is used when all three coordinates of
 * y_i are finite and its weight is positive; the weighted centroids and
 * C = sum_i w_i (y_i - y_m)(x_i - x_m)^T are computed from the used markers only, and
 * R = U diag(1, 1, det(U) det(V)) V^T (never a reflection, also for 3 markers where C has
 * rank 2). residuals, when given, receives n distances |R x_i + p - y_i| (NaN for markers
 * not used and for all markers of an invalid fit). Fewer than 3 used markers: Valid false.
 */
PARALLAXKINEMATICS_EXPORT RigidFit fitRigid(const double* x,
  const double* y,
  const double* weights,
  std::size_t n,
  const RigidFitOptions& options = {},
  double* residuals = nullptr);
} // namespace parallax

#endif
