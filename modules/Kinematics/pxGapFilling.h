// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxGapFilling_h
#define pxGapFilling_h

#include "ParallaxKinematicsModule.h"

#include "pxRigidFit.h"

#include <cstddef>
#include <string>
#include <vector>

namespace parallax
{
struct MarkerTrial;
struct SegmentModel;

/**
 * Rigid-body fill: in every frame where a marker of the segment is missing and the segment
 * fit on its other markers is valid (at least 3) and not degenerate, the marker is set to
 * R x + p from that fit. Filled samples get MarkerTrial::Filled = 1 (the array is allocated
 * when empty) and a residual of 0. Returns the number of samples filled. Throws
 * parallax::Error when a marker of the segment is not in the trial.
 */
PARALLAXKINEMATICS_EXPORT std::size_t fillGapsRigid(MarkerTrial& trial,
  const SegmentModel& model,
  const RigidFitOptions& options = {},
  const std::string& subject = "trial");

/**
 * Cubic-spline fill: for each marker (all when labels is empty), every gap of at most maxGap
 * consecutive invalid frames with valid samples on both sides is filled from a natural cubic
 * spline (x, y, z separately, frame number as the parameter) through the marker's valid
 * samples; longer gaps split the spline, so they neither get filled nor influence the fill.
 * Filled samples are marked as for fillGapsRigid. Returns the number of samples filled.
 */
PARALLAXKINEMATICS_EXPORT std::size_t fillGapsSpline(MarkerTrial& trial,
  std::size_t maxGap,
  const std::vector<std::string>& labels = {},
  const std::string& subject = "trial");
} // namespace parallax

#endif
