// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxOfflineRenderer_h
#define pxOfflineRenderer_h

#include "ParallaxAcousticsModule.h"

#include "pxBinauralRenderer.h"
#include "pxCrosstalkCanceller.h"
#include "pxSoundFile.h"
#include "pxStreamingRenderer.h"

#include <functional>
#include <vector>

namespace parallax
{
class Reporter;

/**
 * Offline (file) rendering: StreamingRenderer's blocks (exactly what real-time output plays)
 * collected into a buffer; the path the CLI (`binaural`, `auralize`) and tests use.
 */
struct PARALLAXACOUSTICS_EXPORT OfflineRenderer
{
  /** A sound source: signal, loop, gain, directivity and position over time. */
  using Source = StreamingRenderer::Source;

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
