// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxAudioOutput_h
#define pxAudioOutput_h

#include "ParallaxAcousticsModule.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace parallax
{
/**
 * Real-time two-channel output to a sound device through PortAudio (V19; ALSA and JACK on
 * Debian). The callback pulls blocks of exactly blockSize frames from a fill function (for
 * example StreamingRenderer::next) on PortAudio's audio thread. The stream's latencies are
 * PortAudio's Pa_GetStreamInfo values. Every failure is a parallax::Error saying why: no
 * output device (this is the case on build machines and CI), no device of the requested
 * name, an unsupported rate, a device that stops taking samples (wait() never hangs).
 * PortAudio and ALSA stay inside the .cxx (ALSA's own error printing is silenced).
 */
class PARALLAXACOUSTICS_EXPORT AudioOutput
{
public:
  struct Device
  {
    int Index = -1;
    std::string Name;
    std::string HostApi;
    int Channels = 0;
    double DefaultSampleRate = 0;
    double LowLatency = 0; // seconds
    double HighLatency = 0;
    bool Default = false;
  };

  struct Options
  {
    /** Empty: the default output device; else a device name (exact, then substring) or index. */
    std::string Device;
    double SampleRate = 48000;
    int BlockSize = 128;
    /** Suggested output latency in seconds; < 0: the device's default low latency. */
    double Latency = -1;
  };

  struct StreamInfo
  {
    std::string Device;
    std::string HostApi;
    double SampleRate = 0;
    int BlockSize = 0;
    double InputLatency = 0; // seconds (0: an output-only stream)
    double OutputLatency = 0;
    /** One line: device, rate, block and latencies in ms. */
    std::string text() const;
  };

  /** Fill left and right with frames samples; return false after the last block. */
  using Fill = std::function<bool(float* left, float* right, int frames)>;

  /** The devices with at least two output channels. */
  static std::vector<Device> outputDevices();
  /** PortAudio's version text. */
  static std::string version();

  /** Opens the stream (not started); throws parallax::Error when it cannot. */
  AudioOutput(const Options& options, Fill fill);
  ~AudioOutput();
  AudioOutput(const AudioOutput&) = delete;
  AudioOutput& operator=(const AudioOutput&) = delete;

  const StreamInfo& info() const;
  void start();
  /**
   * Wait until the last block has played (true), or until cancelled() says so (false, the
   * stream is stopped). Throws parallax::Error when no block was taken for stallSeconds, or
   * when fill threw (its message).
   */
  bool wait(const std::function<bool()>& cancelled = {}, double stallSeconds = 3.0);
  void stop();
  bool active() const;
  /** Blocks delivered by the callback so far, and the underflows PortAudio reported. */
  long long blocks() const;
  long long underflows() const;

  struct Impl;

private:
  std::unique_ptr<Impl> P;
};
} // namespace parallax

#endif
