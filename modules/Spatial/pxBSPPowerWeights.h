// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxBSPPowerWeights_h
#define pxBSPPowerWeights_h

#include "pxBSPTree.h"

#include <cstddef>
#include <vector>

namespace parallax
{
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
