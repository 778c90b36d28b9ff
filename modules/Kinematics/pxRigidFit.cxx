// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxRigidFit.h"

#include <Eigen/Dense>

#include <cmath>

namespace parallax
{
namespace
{
using Eigen::Matrix3d;
using Eigen::Vector3d;

/** Rotation from the SVD of C with the reflection correction det(U) det(V). */
Matrix3d rotationSvd(const Matrix3d& c, Vector3d& singular)
{
  const Eigen::JacobiSVD<Matrix3d> svd(c, Eigen::ComputeFullU | Eigen::ComputeFullV);
  singular = svd.singularValues();
  const Matrix3d& u = svd.matrixU();
  const Matrix3d& v = svd.matrixV();
  const double d = (u.determinant() * v.determinant()) < 0.0 ? -1.0 : 1.0;
  return u * Eigen::Vector3d(1.0, 1.0, d).asDiagonal() * v.transpose();
}

/**
 * The same optimum without a two-sided SVD: V from the closed-form eigen-decomposition of
 * C^T C, u1 = C v1 / s1, u2 = C v2 orthogonalised against u1, and
 * R = u1 v1^T + u2 v2^T + (u1 x u2)(v1 x v2)^T, which equals U diag(1, 1, det U det V) V^T.
 * One Newton step on R = R0 exp([w]x) (maximising tr(R^T C)) then removes the error of the
 * closed-form eigenvectors. Returns false where the Svd path must be used instead.
 */
bool rotationFast(const Matrix3d& c, double degeneracyRatio, Matrix3d& r, Vector3d& singular)
{
  Eigen::SelfAdjointEigenSolver<Matrix3d> eig;
  eig.computeDirect(c.transpose() * c);
  const Vector3d lambda = eig.eigenvalues(); // ascending
  const double s1 = std::sqrt(std::max(lambda(2), 0.0));
  const double s2 = std::sqrt(std::max(lambda(1), 0.0));
  const double s3 = std::sqrt(std::max(lambda(0), 0.0));
  // Close to degenerate the eigenvectors lose accuracy quickly: leave those to the SVD.
  if (!(s1 > 0.0) || s2 < 4.0 * degeneracyRatio * s1 || s2 < 1e-6 * s1)
  {
    return false;
  }
  const Vector3d v1 = eig.eigenvectors().col(2).normalized();
  Vector3d v2 = eig.eigenvectors().col(1);
  v2 = (v2 - v1.dot(v2) * v1).normalized();
  const Vector3d u1 = (c * v1).normalized();
  Vector3d u2 = c * v2;
  u2 = (u2 - u1.dot(u2) * u1).normalized();
  r = u1 * v1.transpose() + u2 * v2.transpose() + u1.cross(u2) * v1.cross(v2).transpose();

  // Newton step: K = R^T C is symmetric at the optimum; with k the axial vector of K - K^T,
  // w = (tr(K) I - sym(K))^-1 k.
  const Matrix3d k = r.transpose() * c;
  const Vector3d axial(k(2, 1) - k(1, 2), k(0, 2) - k(2, 0), k(1, 0) - k(0, 1));
  const Matrix3d h = k.trace() * Matrix3d::Identity() - 0.5 * (k + k.transpose());
  const Vector3d w = h.ldlt().solve(axial);
  const double angle = w.norm();
  if (!std::isfinite(angle) || angle > 1e-4)
  {
    return false;
  }
  if (angle > 0.0)
  {
    r = r * Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  }
  singular = Vector3d(s1, s2, s3);
  return true;
}
} // namespace

RigidFit fitRigid(const double* x,
  const double* y,
  const double* weights,
  std::size_t n,
  const RigidFitOptions& options,
  double* residuals)
{
  RigidFit fit;
  Vector3d xm = Vector3d::Zero();
  Vector3d ym = Vector3d::Zero();
  double wsum = 0.0;
  int used = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double w = weights ? weights[i] : 1.0;
    const double* yi = y + 3 * i;
    if (!(w > 0.0) || !std::isfinite(yi[0]) || !std::isfinite(yi[1]) || !std::isfinite(yi[2]))
    {
      continue;
    }
    xm += w * Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    ym += w * Vector3d(yi[0], yi[1], yi[2]);
    wsum += w;
    ++used;
  }
  fit.MarkersUsed = used;
  if (used < 3)
  {
    if (residuals)
    {
      for (std::size_t i = 0; i < n; ++i)
      {
        residuals[i] = std::numeric_limits<double>::quiet_NaN();
      }
    }
    return fit;
  }
  xm /= wsum;
  ym /= wsum;
  Matrix3d c = Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
  {
    const double w = weights ? weights[i] : 1.0;
    const double* yi = y + 3 * i;
    if (!(w > 0.0) || !std::isfinite(yi[0]) || !std::isfinite(yi[1]) || !std::isfinite(yi[2]))
    {
      continue;
    }
    const Vector3d dy = Vector3d(yi[0], yi[1], yi[2]) - ym;
    const Vector3d dx = Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]) - xm;
    c.noalias() += (w * dy) * dx.transpose();
  }

  Matrix3d r;
  Vector3d singular;
  if (options.Method == RigidFitMethod::Svd ||
      !rotationFast(c, options.DegeneracyRatio, r, singular))
  {
    r = rotationSvd(c, singular);
  }
  const Vector3d p = ym - r * xm;

  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double w = weights ? weights[i] : 1.0;
    const double* yi = y + 3 * i;
    const bool use =
      w > 0.0 && std::isfinite(yi[0]) && std::isfinite(yi[1]) && std::isfinite(yi[2]);
    double dist = std::numeric_limits<double>::quiet_NaN();
    if (use)
    {
      const Vector3d e =
        r * Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]) + p - Vector3d(yi[0], yi[1], yi[2]);
      dist = e.norm();
      sum += w * e.squaredNorm();
    }
    if (residuals)
    {
      residuals[i] = dist;
    }
  }

  // Report the singular values of the weighted covariance C / sum w (independent of the
  // number of markers); the degeneracy test is a ratio and does not depend on the scale.
  singular /= wsum;
  fit.Valid = true;
  fit.Degenerate = !(singular(0) > 0.0) || singular(1) < options.DegeneracyRatio * singular(0);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      fit.R[3 * i + j] = r(i, j);
    }
    fit.p[i] = p(i);
    fit.SingularValues[i] = singular(i);
  }
  fit.Rms = std::sqrt(sum / wsum);
  return fit;
}
} // namespace parallax
