// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxHeadTrajectory_h
#define pxHeadTrajectory_h

#include "pxHeadPose.h"

#include <QString>

#include <vector>

namespace parallax
{
namespace gui
{
/**
 * A recorded head path for "Play head trajectory...": a CSV file with a header line and one
 * sample per line, `t,x,y,z` or `t,x,y,z,yaw,pitch,roll` (seconds, metres, degrees; t strictly
 * increasing; at least two samples). Empty lines and lines starting with '#' are skipped.
 * Without angles the orientation is whatever the caller passes to sample().
 */
class HeadTrajectory
{
public:
  struct Sample
  {
    double T = 0.0;
    HeadPose Pose;
  };

  /** Read and validate a file; throws parallax::Error(file, "line N: reason"). */
  static HeadTrajectory load(const QString& path);
  /** The same from text; source names it in errors. */
  static HeadTrajectory parse(const QString& text, const QString& source);

  /** Seconds from the first to the last sample. */
  double duration() const;
  bool hasOrientation() const { return this->Orientation; }
  const std::vector<Sample>& samples() const { return this->Samples; }
  /**
   * The pose `elapsed` seconds after the first sample, linearly interpolated (clamped to the
   * ends). Without recorded angles, the orientation of `orientation` is used.
   */
  HeadPose sample(double elapsed, const HeadPose& orientation = HeadPose()) const;

private:
  std::vector<Sample> Samples;
  bool Orientation = false;
};
} // namespace gui
} // namespace parallax

#endif
