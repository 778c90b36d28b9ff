// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTrackedCrosstalk_h
#define pxTrackedCrosstalk_h

#include "ParallaxAcousticsModule.h"

#include "pxCrosstalkCanceller.h"
#include "pxCrosstalkProcessor.h"
#include "pxTransform.h"

#include <memory>

namespace parallax
{
class HrtfLookup;

/**
 * Crosstalk cancellation for a tracked head: the loudspeakers stand where the calibration put
 * them (Geometry, relative to the calibrated head pose); every block the head pose gives the
 * head's yaw and horizontal shift relative to that calibration, and when it moved by more than
 * a threshold since the filters were last designed, the plant is looked up again for the new
 * geometry (interpolated HRTFs, propagation difference and 1/r), the closed-form filters
 * redesigned and the processor crossfades to them over the next block. With tracking off
 * the filters designed for the calibrated head are kept.
 */
class PARALLAXACOUSTICS_EXPORT TrackedCrosstalk
{
public:
  struct Settings
  {
    bool Track = true;
    /** Redesign when the head turned or moved more than this since the last design. */
    double YawThresholdDeg = 0.05;
    double ShiftThreshold = 0.0002; // metres (1 mm already costs ~10 dB of separation)
    /** Plant length; 0: the HRIR length + 32. */
    int PlantTaps = 0;
  };

  /** lookup must stay alive; calibratedHead is the head pose the geometry refers to. */
  TrackedCrosstalk(const HrtfLookup& lookup,
    const CrosstalkCanceller::Geometry& geometry,
    const Transform& calibratedHead,
    const CrosstalkCanceller::Settings& design,
    const Settings& settings,
    int blockSize);
  ~TrackedCrosstalk();

  /**
   * The geometry (head yaw and shift relative to the calibration) of a head pose (head frame x
   * right, y up, -z forward, to world).
   */
  static CrosstalkCanceller::Geometry geometryFor(const CrosstalkCanceller::Geometry& calibrated,
    const Transform& calibratedHead,
    const Transform& head);

  /** The head pose for the next block (redesigns the filters when tracking says so). */
  void setHead(const Transform& headToWorld);
  /** One block: binaural input (left, right ear) to the loudspeaker feeds. */
  void process(const float* left, const float* right, float* speakerLeft, float* speakerRight);

  const CrosstalkCanceller::Filters& filters() const { return this->Current; }
  /** The geometry the current filters were designed for, and the head's one now. */
  const CrosstalkCanceller::Geometry& designedFor() const { return this->Designed; }
  const CrosstalkCanceller::Geometry& head() const { return this->Now; }
  int modellingDelay() const { return this->Current.ModellingDelay; }
  /** Filter designs so far (the first included). */
  int designs() const { return this->Designs; }
  const CrosstalkCanceller::Plant& plant() const { return this->CurrentPlant; }

private:
  void design(const CrosstalkCanceller::Geometry& g);

  const HrtfLookup& Lookup;
  CrosstalkCanceller::Geometry Calibrated;
  Transform CalibratedHead;
  CrosstalkCanceller::Settings Design;
  Settings Config;
  int PlantTaps = 0;
  std::unique_ptr<CrosstalkProcessor> Processor;
  CrosstalkCanceller::Filters Current;
  CrosstalkCanceller::Plant CurrentPlant;
  CrosstalkCanceller::Geometry Designed;
  CrosstalkCanceller::Geometry Now;
  int Designs = 0;
};
} // namespace parallax

#endif
