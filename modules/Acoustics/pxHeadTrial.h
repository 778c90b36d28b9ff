// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxHeadTrial_h
#define pxHeadTrial_h

#include "ParallaxAcousticsModule.h"

#include "pxHeadTrackFile.h"

#include <optional>
#include <string>
#include <vector>

namespace parallax
{
/**
 * A listener's head trajectory straight from a motion-capture trial (C3D, TRC, marker CSV:
 * whatever the Mocap module reads): the head segment is fitted in every frame by the
 * Kinematics module's least-squares rigid fit (Soederkvist & Wedin, seed VI) and its pose
 * moves the head from where it was at the reference:
 *
 *   head(f) = L [R_f | p_f] L^-1 head_ref
 *
 * with [R_f | p_f] the fitted segment pose (segment frame = lab frame at the reference), L the
 * lab to scene map (Up, Scale) and head_ref the head's scene pose at the reference: its centre
 * is the centroid of the head markers there (or Centre); its orientation comes from the four
 * Plug-in Gait head markers (LFHD, RFHD, LBHD, RBHD) when the segment has all of them, and is
 * otherwise upright, facing FacingYaw (scene degrees about +y, 0 = -z). The reference is the
 * static trial (the mean of each marker, as `parallax fit` does) when one is given, else the
 * first frame of the trial where every head marker is valid. Frames whose fit is not valid
 * (fewer than 3 markers) are skipped: the trajectory interpolates over them.
 *
 * Available when Parallax was built with the Kinematics module; otherwise fit() throws
 * parallax::Error saying so.
 */
struct PARALLAXACOUSTICS_EXPORT HeadTrial
{
  struct Options
  {
    /** The head segment's markers (at least 3) ... */
    std::vector<std::string> Markers;
    /** ... or a segment-definition file (JSON, as `parallax fit --segments` takes it) ... */
    std::string SegmentFile;
    /** ... and the segment in it (may be empty when the file has one, else "head" is tried). */
    std::string Segment;
    /** Static (reference) trial; empty: the trial's first frame with every head marker. */
    std::string StaticTrial;
    /** Lab up axis, "z" (C3D) or "y". */
    std::string Up = "z";
    /** Scene metres per trial unit; 0: from the trial's unit (mm, cm, m). */
    double Scale = 0;
    /** Head centre at the reference in lab coordinates (trial units); default the centroid. */
    std::optional<Vec3> Centre;
    double FacingYaw = 0;
    /** Added to every position (scene metres) and every time (seconds). */
    Vec3 Offset{ 0, 0, 0 };
    double TimeOffset = 0;
  };

  struct Result
  {
    std::vector<HeadKeyframe> Keyframes;
    std::size_t Frames = 0;
    /** Frames with a valid fit (the keyframes). */
    std::size_t Fitted = 0;
    /** Mean fit RMS over the fitted frames (trial units), and the trial's unit. */
    double MeanRms = 0;
    std::string Units;
    std::string Segment;
    /** The reference orientation came from the Plug-in Gait head markers. */
    bool OrientationFromMarkers = false;
  };

  /** Throws parallax::Error naming the file and the reason. */
  static Result fit(const std::string& trialPath, const Options& options);
  /** Whether this build can fit head trials (the Kinematics module was built). */
  static bool available();
  /**
   * "markers A,B,C[,...]" or a segment-definition file name (optionally "FILE:SEGMENT"), the
   * CLI's --head-segment argument, into options.
   */
  static void parseSegmentArgument(const std::string& argument, Options& options);
};
} // namespace parallax

#endif
