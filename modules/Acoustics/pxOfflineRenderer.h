// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxOfflineRenderer_h
#define pxOfflineRenderer_h

#include "ParallaxAcousticsModule.h"

#include "pxBinauralRenderer.h"
#include "pxCrosstalkCanceller.h"
#include "pxSoundFile.h"

#include <functional>
#include <vector>

namespace parallax
{
class Reporter;

/**
 * Offline (file) rendering on top of BinauralRenderer and CrosstalkProcessor: the path the
 * CLI (`binaural`, `auralize`) and tests use, block by block exactly as in real time.
 */
struct PARALLAXACOUSTICS_EXPORT OfflineRenderer
{
  struct Source
  {
    /** Mono signal at the lookup's sample rate. */
    std::vector<float> Signal;
    /** Repeat the signal for the whole duration. */
    bool Loop = false;
    double Gain = 1.0;
    /** World position at time t (seconds), evaluated once per block. */
    std::function<Vec3(double t)> Position;
  };

  /**
   * Render sources for a listener whose head pose (head frame x right, y up, -z forward to
   * world) is head(t). duration <= 0: the longest non-looping signal plus the tail (filter
   * length and the longest propagation delay). Progress and cancellation through reporter.
   * Returns two channels, left ear first.
   */
  static SoundBuffer renderBinaural(const HrtfLookup& lookup,
    const std::vector<Source>& sources,
    const std::function<Transform(double t)>& head,
    double duration,
    const BinauralRenderer::Settings& settings,
    Reporter* reporter = nullptr);

  /** Loudspeaker feeds (left, right) for a binaural signal through crosstalk-cancellation filters.
   */
  static SoundBuffer crosstalkCancel(const SoundBuffer& binaural,
    const CrosstalkCanceller::Filters& filters,
    int blockSize = 128);
};
} // namespace parallax

#endif
