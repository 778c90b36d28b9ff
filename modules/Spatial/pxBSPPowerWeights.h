// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBSPPowerWeights_h
#define pxBSPPowerWeights_h

#include "pxBSPTree.h"

#include <array>
#include <cstddef>
#include <vector>

namespace parallax
{
/**
 * The circle in the plane of the triangle v[0], v[1], v[2] in which the corners have the
 * powers w[0], w[1], w[2] (all 0: the circumcircle): its centre and its squared radius (the
 * largest |v_k - c|^2 - w_k, all equal up to rounding; may be negative). False for a
 * degenerate triangle.
 */
bool bspWeightedCircle(const std::array<double, 3> (&v)[3],
  const double (&w)[3],
  std::array<double, 3>& centre,
  double& radius2);

/**
 * Power weights of the BSP tree's power leaves (see BSPTree::Options::PowerWeightSweeps):
 * weights for the points of mesh (one per point, 0 for unused ones) by sweeps of a diagonal
 * Newton (Jacobi) scheme on the squared violations of the triangles' local constraints (see
 * Options::PowerWeightRing), each triangle's centre offset minimised first, the weights bounded
 * by options.PowerWeightBound times each point's shortest edge squared. tol: the build's
 * absolute tolerance. before and after: the triangles whose constraints admit a centre (within
 * the tolerance, as in the build) without and with the weights. A heuristic: the build checks
 * every pair exactly, whatever the weights. Internal to the Spatial module.
 */
void bspPowerWeights(const TriangleMesh& mesh,
  const BSPTree::Options& options,
  double tol,
  std::vector<double>& weights,
  std::size_t& before,
  std::size_t& after);
} // namespace parallax

#endif
