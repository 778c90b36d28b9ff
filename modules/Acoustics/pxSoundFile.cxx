// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxSoundFile.h"

#include "pxAtomicFile.h"
#include "pxError.h"

#include <sndfile.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace parallax
{
std::vector<float> SoundBuffer::mono() const
{
  std::vector<float> out(this->frames(), 0.0f);
  if (this->Channels.empty())
  {
    return out;
  }
  const float scale = 1.0f / static_cast<float>(this->Channels.size());
  for (const auto& channel : this->Channels)
  {
    for (std::size_t i = 0; i < out.size(); ++i)
    {
      out[i] += scale * channel[i];
    }
  }
  return out;
}

SoundBuffer SoundFile::read(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    throw Error(path, "no such file");
  }
  if (std::filesystem::is_directory(path, ec))
  {
    throw Error(path, "is a folder, not a sound file");
  }
  SF_INFO info{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
  if (!file)
  {
    throw Error(
      path, std::string("not a readable sound file (libsndfile: ") + sf_strerror(nullptr) + ")");
  }
  SoundBuffer sound;
  sound.SampleRate = info.samplerate;
  if (info.channels < 1 || info.samplerate <= 0)
  {
    sf_close(file);
    throw Error(path,
      "invalid header: " + std::to_string(info.channels) + " channels at " +
        std::to_string(info.samplerate) + " Hz");
  }
  if (info.frames <= 0)
  {
    sf_close(file);
    throw Error(path, "contains no samples");
  }
  const auto channels = static_cast<std::size_t>(info.channels);
  std::vector<float> interleaved(static_cast<std::size_t>(info.frames) * channels);
  const sf_count_t got = sf_readf_float(file, interleaved.data(), info.frames);
  sf_close(file);
  if (got <= 0)
  {
    throw Error(path, "no samples could be read (truncated or damaged data)");
  }
  sound.Channels.assign(channels, std::vector<float>(static_cast<std::size_t>(got)));
  for (std::size_t i = 0; i < static_cast<std::size_t>(got); ++i)
  {
    for (std::size_t c = 0; c < channels; ++c)
    {
      const float v = interleaved[i * channels + c];
      if (!std::isfinite(v))
      {
        throw Error(path,
          "sample " + std::to_string(i) + " of channel " + std::to_string(c) +
            " is not a finite number");
      }
      sound.Channels[c][i] = v;
    }
  }
  return sound;
}

void SoundFile::write(const std::string& path, const SoundBuffer& sound, std::size_t* clipped)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(),
    ext.end(),
    ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  int format = 0;
  if (ext == ".wav")
  {
    format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
  }
  else if (ext == ".flac")
  {
    format = SF_FORMAT_FLAC | SF_FORMAT_PCM_24;
  }
  else
  {
    throw Error(path, "unsupported sound file type '" + ext + "' (write .wav or .flac)");
  }
  if (sound.Channels.empty() || sound.frames() == 0)
  {
    throw Error(path, "nothing to write (no samples)");
  }
  if (!(sound.SampleRate > 0) || sound.SampleRate > 768000)
  {
    throw Error(path, "invalid sample rate " + std::to_string(sound.SampleRate));
  }
  const std::size_t frames = sound.frames();
  const std::size_t channels = sound.Channels.size();
  std::vector<float> interleaved(frames * channels);
  std::size_t clip = 0;
  const bool limit = (format & SF_FORMAT_SUBMASK) != SF_FORMAT_FLOAT;
  for (std::size_t c = 0; c < channels; ++c)
  {
    if (sound.Channels[c].size() != frames)
    {
      throw Error(path, "channels of different lengths");
    }
    for (std::size_t i = 0; i < frames; ++i)
    {
      float v = sound.Channels[c][i];
      if (!std::isfinite(v))
      {
        throw Error(path, "refusing to write a non-finite sample");
      }
      if (limit && std::fabs(v) > 1.0f)
      {
        v = std::copysign(1.0f, v);
        ++clip;
      }
      interleaved[i * channels + c] = v;
    }
  }
  if (clipped)
  {
    *clipped = clip;
  }
  writeFileAtomically(path,
    [&](const std::string& temp)
    {
      SF_INFO info{};
      info.samplerate = static_cast<int>(std::lround(sound.SampleRate));
      info.channels = static_cast<int>(channels);
      info.format = format;
      SNDFILE* file = sf_open(temp.c_str(), SFM_WRITE, &info);
      if (!file)
      {
        throw Error(path, std::string("cannot write: ") + sf_strerror(nullptr));
      }
      const sf_count_t put =
        sf_writef_float(file, interleaved.data(), static_cast<sf_count_t>(frames));
      const int rc = sf_close(file);
      if (put != static_cast<sf_count_t>(frames) || rc != 0)
      {
        throw Error(path, "writing the samples failed (disk full?)");
      }
    });
}
} // namespace parallax
