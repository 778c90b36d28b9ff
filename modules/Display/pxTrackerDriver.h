// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTrackerDriver_h
#define pxTrackerDriver_h

#include "ParallaxDisplayModule.h"

#include "pxHeadPose.h"

#include <map>
#include <optional>
#include <string>

namespace parallax
{
/** One pose from a tracker: the head in room coordinates and when it was measured. */
struct PARALLAXDISPLAY_EXPORT TrackerSample
{
  HeadPose Pose;
  /** Seconds on the driver's clock (a recording's time, or since open() for live sources). */
  double Time = 0.0;
};

/**
 * A tracker source written as "DRIVER:ARGUMENT[?key=value&key=value]", e.g.
 * "csv:walk.csv?mode=samples" or "opentrack:127.0.0.1:4242?origin=0,0,0.6".
 */
struct PARALLAXDISPLAY_EXPORT TrackerSpec
{
  std::string Text;
  std::string Driver;
  std::string Argument;
  std::map<std::string, std::string> Options;

  /** Throws parallax::Error("tracker", ...) for a spec without a driver name. */
  static TrackerSpec parse(const std::string& text);
  /** An option's value, or fallback. */
  std::string option(const std::string& key, const std::string& fallback = "") const;
};

/**
 * A head-tracker driver (registered in TrackerDriverRegistry; plugins add their own with
 * PluginRegistrar::addTrackerDriver). open() connects or fails with a clear error;
 * poll() hands out the poses received since the last call, oldest first.
 */
class PARALLAXDISPLAY_EXPORT TrackerDriver
{
public:
  virtual ~TrackerDriver();
  /** Open the source; throws parallax::Error naming the spec and the reason. */
  virtual void open(const TrackerSpec& spec) = 0;
  /**
   * The next pose, waiting at most timeoutSeconds (0: do not wait) for one; nullopt when
   * none came. Malformed input is counted and described by problem(), never thrown.
   */
  virtual std::optional<TrackerSample> poll(double timeoutSeconds) = 0;
  /** Release the source (also done by the destructor); open() may be called again. */
  virtual void close() = 0;
  /** True when a finite source (a recording) has nothing more to give. */
  virtual bool finished() const { return false; }
  /** The last problem with the input ("" if none), e.g. a packet of the wrong size. */
  virtual std::string problem() const { return ""; }
};
} // namespace parallax

#endif
