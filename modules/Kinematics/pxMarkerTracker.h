// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxMarkerTracker_h
#define pxMarkerTracker_h

#include "ParallaxKinematicsModule.h"
#include "pxMarkerTrial.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace parallax
{
struct TrackingOptions
{
  /**
   * World units (the points' length unit): the largest distance of a point from the position
   * its track predicts for that frame.
   */
  double MaxDistance = 20.0;
  /** Frames a track may go unseen and still be continued (0: a gap ends every track). */
  int MaxGap = 5;
  /** Tracks with fewer points are dropped (short-lived points are mostly ghosts); >= 1. */
  int MinFrames = 3;
  /**
   * Predict with constant velocity from the track's last two points (p + v dt); false: the
   * plain nearest neighbour of the last point.
   */
  bool Predict = true;
  /** Frames per second of the output trial. */
  double Rate = 100.0;
  /** The file frame number of frame 0. */
  long long FirstFrame = 1;
  std::string Units = "mm";
};

/** A labelled position: tracks are named after the nearest reference marker (see trackMarkers). */
struct ReferenceMarker
{
  std::string Label;
  std::array<double, 3> Position{ 0.0, 0.0, 0.0 };
};

struct TrackingResult
{
  /** One marker per kept track; a frame a track has no point in is invalid (NaN). */
  MarkerTrial Trial;
  /** Per kept track: the frame index (0-based) of its first point and its number of points. */
  std::vector<std::size_t> FirstFrames;
  std::vector<std::size_t> Lengths;
  /** Per frame, per input point: the kept track (marker index) it joined, -1 if dropped. */
  std::vector<std::vector<int>> Assignment;
  /** Tracks shorter than MinFrames and the points they held. */
  std::size_t DroppedTracks = 0;
  std::size_t DroppedPoints = 0;
  /** Kept tracks labelled after a reference marker. */
  std::size_t LabelledTracks = 0;
};

/**
 * Marker tracking over a sequence of reconstructed frames: points[f] are the unlabelled 3-D
 * points of frame f (any order). Every open track predicts its position in frame f (its last
 * point plus its velocity times the frames since, with Predict; else its last point); all
 * pairs of open track and point within MaxDistance of the prediction are assigned greedily,
 * nearest first, each track and point once; points left over start new tracks. A track unseen
 * for more than MaxGap frames closes. Tracks with fewer than MinFrames points are dropped.
 *
 * Labelling: without reference the kept tracks are named T1, T2, ... in the order they
 * started. With reference markers, each track's first point is compared with the reference
 * positions and the pairs (track, reference) are matched greedily, nearest first, each once,
 * within MaxDistance: matched tracks get the reference label (in the reference's order,
 * first in the trial), the others U1, U2, .... Throws parallax::Error for bad options.
 */
PARALLAXKINEMATICS_EXPORT TrackingResult trackMarkers(
  const std::vector<std::vector<std::array<double, 3>>>& points,
  const TrackingOptions& options = {},
  const std::vector<ReferenceMarker>& reference = {});

/**
 * Reference markers from a labelled trial: each marker's first valid sample (markers that are
 * never valid are left out).
 */
PARALLAXKINEMATICS_EXPORT std::vector<ReferenceMarker> referenceMarkers(const MarkerTrial& trial);
} // namespace parallax

#endif
