// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxHeadTrackFile_h
#define pxHeadTrackFile_h

#include "ParallaxAcousticsModule.h"

#include "pxTransform.h"

#include <array>
#include <string>
#include <vector>

namespace parallax
{
/** One sample of a listener's head: time, position and yaw/pitch/roll (HeadPose convention). */
struct PARALLAXACOUSTICS_EXPORT HeadKeyframe
{
  double Time = 0;
  Vec3 Position{ 0, 0, 0 };
  double Yaw = 0;   // degrees, about +y, positive turns left
  double Pitch = 0; // about the turned +x, positive looks up
  double Roll = 0;  // about the view axis
  /** Head frame (x right, y up, -z forward) to world: T(p) Ry(yaw) Rx(pitch) Rz(roll). */
  Transform pose() const;
  /** yaw/pitch/roll of a rotation (the upper 3x3 of r), the inverse of pose(). */
  static void angles(const Transform& r, double& yaw, double& pitch, double& roll);
};

/**
 * Head trajectories from CSV files, two kinds, told apart by the header line:
 *
 * - the desktop app's head trajectory (Display dock): `t,x,y,z` or `t,x,y,z,yaw,pitch,roll`
 *   (seconds, metres, degrees; scene coordinates);
 * - the pose CSV of `parallax fit` (a motion-capture trial's segments):
 *   `frame,time,segment,valid,...,r00..r22,px,py,pz,rms`, R and p mapping segment to lab
 *   coordinates with the segment frame equal to the lab frame at the static trial. The rows of
 *   one segment are used (Options::Segment; may be left empty when the file has one), frames
 *   with valid = 0 are skipped. Lab to scene: Options::Up ("z": lab z up, as in C3D; "y"),
 *   Options::Scale (scene metres per lab unit, 0.001 for mm), the head centre at the static
 *   trial (lab units) and the direction the subject faced then (Options::FacingYaw, scene
 *   degrees about +y; 0 = -z);
 * - a marker CSV of the Mocap module (`frame,time,<label>_x,<label>_y,<label>_z,...`, what
 *   `parallax export trial.c3d --format csv` writes): the head from four head markers
 *   (Options::Markers, default Plug-in Gait's LFHD, RFHD, LBHD, RBHD): position their centroid,
 *   forward from the back pair to the front pair, right from the left pair to the right pair;
 *   frames with an empty cell of one of them are skipped. The unit is the file's `units=`
 *   comment (mm without one) unless Options::Scale is set; Options::Up as above.
 *
 * Errors name the file and line.
 */
struct PARALLAXACOUSTICS_EXPORT HeadTrackFile
{
  struct Options
  {
    std::string Segment;
    /** Marker CSV: left front, right front, left back, right back head markers. */
    std::array<std::string, 4> Markers{ { "LFHD", "RFHD", "LBHD", "RBHD" } };
    std::string Up = "z";
    double Scale = 1.0;
    /** Scale was given (a marker CSV otherwise uses its own units). */
    bool ScaleSet = false;
    Vec3 Centre{ 0, 0, 0 };
    double FacingYaw = 0;
    /** Added to every position (scene metres) and every time. */
    Vec3 Offset{ 0, 0, 0 };
    double TimeOffset = 0;
  };

  static std::vector<HeadKeyframe> read(const std::string& path, const Options& options);
  static std::vector<HeadKeyframe> parse(const std::string& text,
    const std::string& source,
    const Options& options);
};
} // namespace parallax

#endif
