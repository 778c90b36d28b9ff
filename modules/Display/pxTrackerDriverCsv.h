// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTrackerDriverCsv_h
#define pxTrackerDriverCsv_h

#include "ParallaxDisplayModule.h"

#include "pxTrackerDriver.h"

#include <chrono>
#include <vector>

namespace parallax
{
/**
 * Plays a recorded head trajectory as a tracker ("csv:FILE[?mode=realtime|samples&loop=1
 * &rate=HZ]"). The file: an optional '#' comment, a header line "t,x,y,z" or
 * "t,x,y,z,yaw,pitch,roll", then one sample per line (seconds, metres, degrees; t strictly
 * increasing; at least two samples), the format of the Display panel's trajectory playback.
 * realtime (default): poll() returns the linearly interpolated pose at the time since open(),
 * paced at rate Hz (default 60), Time = seconds since the first sample; samples: each recorded
 * sample once, in file order, with its own t. loop=1 starts again at the end.
 */
class PARALLAXDISPLAY_EXPORT TrackerDriverCsv : public TrackerDriver
{
public:
  struct Sample
  {
    double T = 0.0;
    HeadPose Pose;
  };

  void open(const TrackerSpec& spec) override;
  std::optional<TrackerSample> poll(double timeoutSeconds) override;
  void close() override;
  bool finished() const override;

  /** Parse trajectory text; source names it in errors ("FILE: line N: reason"). */
  static std::vector<Sample> parse(const std::string& text, const std::string& source);
  /** The pose elapsed seconds after the first sample (clamped to the ends). */
  static HeadPose interpolate(const std::vector<Sample>& samples, double elapsed);

private:
  std::vector<Sample> Samples;
  bool Realtime = true;
  bool Loop = false;
  double Period = 1.0 / 60.0;
  std::size_t Next = 0;
  long long Ticks = 0;
  bool Open = false;
  bool Done = false;
  std::chrono::steady_clock::time_point Start;
};
} // namespace parallax

#endif
