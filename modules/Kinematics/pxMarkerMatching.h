// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMarkerMatching_h
#define pxMarkerMatching_h

#include "ParallaxKinematicsModule.h"
#include "pxCamera.h"
#include "pxTriangulation.h"

#include <array>
#include <vector>

namespace parallax
{
struct MatchingOptions
{
  /**
   * Pixels: the largest distance of a blob from the epipolar line of its partner, and the
   * largest reprojection error of an accepted point in any of its views.
   */
  double Tolerance = 2.0;
  /** Views a point needs (0: 3 with three or more cameras, else 2; 2 admits ghost points). */
  int MinViews = 0;
};

/** A reconstructed marker: the point and, per camera, the blob it uses (-1: none). */
struct ReconstructedMarker
{
  TriangulatedPoint Point;
  std::vector<int> Blobs;
  /**
   * A possible ghost: the point has two views only and one of its two blobs also forms a
   * valid hypothesis with another blob (both markers on one epipolar plane): two cameras
   * cannot tell the true point from the ghost. Only with MinViews 2.
   */
  bool PossibleGhost = false;
};

/**
 * Optical reconstruction of unlabelled markers: blobs[c] are the blob centres (distorted
 * pixels) seen by camera c. Pairs of blobs in two cameras are candidates when the second lies
 * within Tolerance pixels of the epipolar line of the first (from the calibrated poses,
 * E = [t]x R on undistorted normalised coordinates). Each candidate is triangulated, the
 * other cameras contribute the nearest unused blob within Tolerance of its projection, and
 * the point is triangulated again over all its views (triangulateDlt). Hypotheses are
 * accepted greedily, most views and then smallest reprojection error first, each blob used
 * at most once. Returns the points sorted by x, then y, then z.
 */
PARALLAXKINEMATICS_EXPORT std::vector<ReconstructedMarker> reconstructMarkers(
  const std::vector<Camera>& cameras,
  const std::vector<std::vector<std::array<double, 2>>>& blobs,
  const MatchingOptions& options = {});

/** The epipolar distance in pixels of camera j (pixel uj) from the line of camera i's ui. */
PARALLAXKINEMATICS_EXPORT double epipolarDistance(const Camera& ci,
  const std::array<double, 2>& ui,
  const Camera& cj,
  const std::array<double, 2>& uj);
} // namespace parallax

#endif
