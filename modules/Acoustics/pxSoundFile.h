// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxSoundFile_h
#define pxSoundFile_h

#include "ParallaxAcousticsModule.h"

#include <string>
#include <vector>

namespace parallax
{
/** Audio in memory: one vector per channel, samples as floats (full scale = 1). */
struct PARALLAXACOUSTICS_EXPORT SoundBuffer
{
  double SampleRate = 0;
  std::vector<std::vector<float>> Channels;

  std::size_t frames() const { return this->Channels.empty() ? 0 : this->Channels[0].size(); }
  /** The average of all channels. */
  std::vector<float> mono() const;
};

/**
 * Sound files through libsndfile (WAV, FLAC, AIFF, OGG, ...). read throws parallax::Error
 * naming the file and the reason (missing, not a sound file, no samples, non-finite samples).
 */
struct PARALLAXACOUSTICS_EXPORT SoundFile
{
  static SoundBuffer read(const std::string& path);
  /**
   * Write atomically; the format follows the extension: .wav (32-bit float), .flac (24-bit
   * PCM; samples beyond full scale are clipped and *clipped counts them). Other extensions and
   * empty or ragged buffers are errors.
   */
  static void write(const std::string& path,
    const SoundBuffer& sound,
    std::size_t* clipped = nullptr);
};
} // namespace parallax

#endif
