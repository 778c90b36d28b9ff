// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxStreamingRenderer_h
#define pxStreamingRenderer_h

#include "ParallaxAcousticsModule.h"

#include "pxBinauralRenderer.h"
#include "pxDirectivity.h"
#include "pxSoundFile.h"

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace parallax
{
class HrtfLookup;
class Reporter;
class TrackedCrosstalk;

/**
 * Block-by-block rendering of moving sources for a moving listener: the one loop behind the
 * offline renderer (files) and real-time output (AudioOutput's callback pulls next()), so both
 * give the same samples. Headphone signals, or with crosstalk cancellation the two loudspeaker
 * feeds (filters recomputed from the tracked head, TrackedCrosstalk). A live head pose (the
 * desktop app's tracked head) can replace the scripted one at any time, from another thread.
 */
class PARALLAXACOUSTICS_EXPORT StreamingRenderer
{
public:
  struct Source
  {
    /** Mono signal at the lookup's sample rate. */
    std::vector<float> Signal;
    /** Repeat the signal for the whole duration. */
    bool Loop = false;
    double Gain = 1.0;
    Directivity Pattern;
    /** World position at time t (seconds), evaluated once per block. */
    std::function<Vec3(double t)> Position;
  };

  /**
   * head(t): the listener's head pose (head frame x right, y up, -z forward to world); empty:
   * the identity. duration <= 0: the longest non-looping signal plus the tail (filter length
   * and the longest propagation delay); throws parallax::Error when all sources loop then.
   */
  StreamingRenderer(std::shared_ptr<const HrtfLookup> lookup,
    std::vector<Source> sources,
    std::function<Transform(double t)> head,
    double duration,
    const BinauralRenderer::Settings& settings);
  ~StreamingRenderer();
  StreamingRenderer(const StreamingRenderer&) = delete;
  StreamingRenderer& operator=(const StreamingRenderer&) = delete;

  /** Feed the binaural signal through crosstalk cancellation (takes ownership). */
  void setCrosstalk(std::unique_ptr<TrackedCrosstalk> ctc);
  TrackedCrosstalk* crosstalk() const { return this->Ctc.get(); }

  double sampleRate() const;
  int blockSize() const { return this->Renderer.blockSize(); }
  /** Frames of the programme (without the crosstalk filters' modelling delay). */
  std::size_t frames() const { return this->Frames; }
  /** Samples by which the output lags the programme (the CTC modelling delay, else 0). */
  int latency() const;
  /** Frames rendered so far. */
  std::size_t position() const { return this->Position; }
  /** True once frames() + latency() frames have been rendered. */
  bool finished() const { return this->Position >= this->Frames + this->latency(); }

  /** Render the next blockSize() frames (after the end: silence from the sources). */
  void next(float* left, float* right);

  /**
   * Use this head pose from now on instead of head(t) (thread-safe; the audio thread picks it
   * up at its next block). clearLiveHead() goes back to head(t).
   */
  void setLiveHead(const Transform& headToWorld);
  void clearLiveHead();
  /** The head pose the last block was rendered for. */
  Transform lastHead() const;

  /**
   * All of it as a file would hold it: frames() frames, the modelling delay taken out again.
   * Progress and cancellation through reporter.
   */
  SoundBuffer renderAll(Reporter* reporter = nullptr);

  const BinauralRenderer& binaural() const { return this->Renderer; }

private:
  std::shared_ptr<const HrtfLookup> Lookup;
  BinauralRenderer Renderer;
  std::vector<Source> Sources;
  std::function<Transform(double)> Head;
  std::unique_ptr<TrackedCrosstalk> Ctc;
  std::size_t Frames = 0;
  std::size_t Position = 0;
  std::vector<std::vector<float>> In;
  std::vector<const float*> Pointers;
  std::vector<float> Left, Right;
  mutable std::mutex LiveMutex;
  std::optional<Transform> Live;
  Transform Current;
};
} // namespace parallax

#endif
