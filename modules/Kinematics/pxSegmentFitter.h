// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSegmentFitter_h
#define pxSegmentFitter_h

#include "ParallaxKinematicsModule.h"

#include "pxCardanAngles.h"
#include "pxRigidFit.h"
#include "pxSegmentDefinition.h"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace parallax
{
struct MarkerTrial;

/** How the segment frame is tied to the reference (static) measurement. */
struct ReferenceOptions
{
  /**
   * y_ref,i: by default the mean of each marker over the frames of the static trial where it
   * is valid; with Frame set, that frame (0-based) of the static trial only.
   */
  std::optional<std::size_t> Frame;
  /** R_ref and p_ref of seed VI, x_i = R_ref^-1 (y_ref,i - p_ref); default I and 0, so the
   * segment frame coincides with the lab frame at the static trial. Row-major. */
  Rotation3 R{ 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::array<double, 3> p{ 0, 0, 0 };
};

/** A segment's markers in its own frame (x_i of seed VI). */
struct PARALLAXKINEMATICS_EXPORT SegmentModel
{
  SegmentDefinition Definition;
  /** One point per marker of Definition, in the static trial's length unit. */
  std::vector<std::array<double, 3>> Local;
  /** Length unit of Local (the static trial's Units). */
  std::string Units = "mm";

  /**
   * x_i = R_ref^T (y_ref,i - p_ref) from the static trial. subject names the static file in
   * errors. Throws parallax::Error when a marker is not in the trial or has no valid sample
   * (in the chosen frame), or when the reference frame is out of range or R_ref is not a
   * rotation.
   */
  static SegmentModel fromStatic(const MarkerTrial& staticTrial,
    const SegmentDefinition& def,
    const ReferenceOptions& options = {},
    const std::string& subject = "static trial");
};

/** The fitted poses of one segment over a trial. */
struct PARALLAXKINEMATICS_EXPORT SegmentTrajectory
{
  std::string Segment;
  /** One fit per frame of the dynamic trial (y = R x + p in the dynamic trial's unit). */
  std::vector<RigidFit> Frames;
  /** Frames x segment markers: |R x_i + p - y_i| of the markers used, NaN elsewhere. */
  std::vector<double> MarkerResiduals;
  std::size_t Markers = 0;

  /**
   * Per marker: sqrt(mean over the valid frames where the marker was used of its squared
   * residual distance); NaN for a marker never used.
   */
  std::vector<double> markerRms() const;
  /** Frames with Valid set. */
  std::size_t validFrames() const;
};

/**
 * Fit the segment in every frame of the dynamic trial (markers found by label; invalid
 * samples are left out of that frame's fit). The static model is converted into the dynamic
 * trial's unit when the two differ. subject names the dynamic file in errors (a marker of
 * the segment missing from the trial).
 */
PARALLAXKINEMATICS_EXPORT SegmentTrajectory fitSegment(const MarkerTrial& dynamic,
  const SegmentModel& model,
  const RigidFitOptions& options = {},
  const std::string& subject = "dynamic trial");

/**
 * Cardan angles (degrees) of R_proximal^T R_distal per frame; NaN where either fit is not
 * valid. The two trajectories must have the same number of frames.
 */
PARALLAXKINEMATICS_EXPORT std::vector<std::array<double, 3>> jointAngles(
  const SegmentTrajectory& proximal,
  const SegmentTrajectory& distal,
  const CardanSequence& sequence);
} // namespace parallax

#endif
