// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTrackedCrosstalk_h
#define pxTrackedCrosstalk_h

#include "ParallaxAcousticsModule.h"

#include "pxCrosstalkCanceller.h"
#include "pxCrosstalkProcessor.h"
#include "pxTransform.h"
#include "pxTripleBuffer.h"

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace parallax
{
class HrtfLookup;

/**
 * Crosstalk cancellation for a tracked head: the loudspeakers stand where the calibration put
 * them (Geometry, relative to the calibrated head pose); every block the head pose gives the
 * head's full 3-D shift and its yaw, pitch and roll relative to that calibration, and when it
 * moved by more than a threshold since the filters were last designed, the plant is looked up
 * again for the new geometry (interpolated HRTFs, propagation difference and 1/r), the
 * closed-form filters redesigned and the processor crossfades to them over one block. With
 * tracking off the filters designed for the calibrated head are kept.
 *
 * Synchronous (the default; offline rendering, reproducible): setHead() redesigns at once.
 * Asynchronous (real-time output): a worker thread owned by this object designs; setHead()
 * only posts the new geometry and process() swaps finished filters in (lock-free triple
 * buffers both ways, no allocation, no FFT of filters, no design in the audio thread), so the
 * new filters start a block or two after the head moved.
 */
class PARALLAXACOUSTICS_EXPORT TrackedCrosstalk
{
public:
  struct Settings
  {
    bool Track = true;
    /** Design on a worker thread (real-time output) instead of inside setHead(). */
    bool Asynchronous = false;
    /**
     * Redesign when the head turned (yaw, pitch or roll) or moved (3-D) more than this since
     * the last design.
     */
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
   * The geometry (head yaw, pitch, roll and 3-D shift relative to the calibration) of a head
   * pose (head frame x right, y up, -z forward, to world).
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
  /** Filter designs so far (the first included; asynchronous: finished by the worker). */
  int designs() const { return this->Designs.load(); }
  /** Designs of the worker swapped in by process() (asynchronous mode). */
  int swaps() const { return this->Swaps; }
  /** Worker designs that failed (asynchronous; the filters stay as they were). */
  int failures() const { return this->Failures.load(); }
  bool asynchronous() const { return this->Config.Asynchronous; }
  const CrosstalkCanceller::Plant& plant() const { return this->CurrentPlant; }

  /** Whether geometry b differs from a by more than the thresholds. */
  bool moved(const CrosstalkCanceller::Geometry& a, const CrosstalkCanceller::Geometry& b) const;

private:
  void design(const CrosstalkCanceller::Geometry& g);
  void work();

  /** One finished design on its way from the worker to the audio thread. */
  struct Redesign
  {
    CrosstalkProcessor::Spectra Spectra;
    CrosstalkCanceller::Filters Filters;
    CrosstalkCanceller::Plant Plant;
    CrosstalkCanceller::Geometry Geometry;
  };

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
  CrosstalkCanceller::Geometry Requested;
  std::atomic<int> Designs{ 0 };
  std::atomic<int> Failures{ 0 };
  int Swaps = 0;
  // Asynchronous mode: audio thread -> worker (geometries), worker -> audio thread (filters).
  TripleBuffer<CrosstalkCanceller::Geometry> Requests;
  TripleBuffer<Redesign> Results;
  std::unique_ptr<PartitionedConvolver> SpectrumMaker;
  std::atomic<bool> Stop{ false };
  std::mutex WakeMutex;
  std::condition_variable Wake;
  std::thread Worker;
};
} // namespace parallax

#endif
