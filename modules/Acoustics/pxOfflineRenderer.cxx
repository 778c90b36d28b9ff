// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxOfflineRenderer.h"

#include "pxCrosstalkProcessor.h"
#include "pxError.h"
#include "pxHrtfLookup.h"
#include "pxReporter.h"

#include <algorithm>
#include <cmath>

namespace parallax
{
SoundBuffer OfflineRenderer::renderBinaural(const HrtfLookup& lookup,
  const std::vector<Source>& sources,
  const std::function<Transform(double t)>& head,
  double duration,
  const BinauralRenderer::Settings& settings,
  Reporter* reporter)
{
  if (sources.empty())
  {
    throw Error("binaural rendering", "no sound sources");
  }
  const double fs = lookup.sampleRate();
  BinauralRenderer renderer(lookup, settings);
  const int block = renderer.blockSize();
  std::size_t frames = 0;
  double farthest = 0;
  for (const auto& s : sources)
  {
    if (s.Signal.empty())
    {
      throw Error("binaural rendering", "a sound source has an empty signal");
    }
    if (!s.Position)
    {
      throw Error("binaural rendering", "a sound source has no position");
    }
    if (!s.Loop)
    {
      frames = std::max(frames, s.Signal.size());
    }
    const Vec3 p = s.Position(0);
    const Vec3 h = head ? head(0).applyPoint({ 0, 0, 0 }) : Vec3{ 0, 0, 0 };
    farthest = std::max(farthest,
      std::sqrt((p[0] - h[0]) * (p[0] - h[0]) + (p[1] - h[1]) * (p[1] - h[1]) +
                (p[2] - h[2]) * (p[2] - h[2])));
    renderer.addSource(p, s.Gain);
  }
  if (duration > 0)
  {
    frames = static_cast<std::size_t>(std::ceil(duration * fs));
  }
  else
  {
    if (frames == 0)
    {
      throw Error("binaural rendering", "all sources loop: give a duration");
    }
    frames += static_cast<std::size_t>(lookup.alignedTaps()) +
              static_cast<std::size_t>(std::ceil(farthest / settings.SpeedOfSound * fs)) + 64;
  }
  if (frames > static_cast<std::size_t>(fs * 3600))
  {
    throw Error("binaural rendering", "more than an hour of output");
  }
  SoundBuffer out;
  out.SampleRate = fs;
  out.Channels.assign(2, std::vector<float>(frames, 0.0f));
  std::vector<std::vector<float>> in(sources.size(), std::vector<float>(block, 0.0f));
  std::vector<const float*> ptr(sources.size());
  std::vector<float> l(block), r(block);
  const std::size_t blocks = (frames + block - 1) / block;
  for (std::size_t b = 0; b < blocks; ++b)
  {
    const std::size_t start = b * block;
    // Positions as of the end of the block.
    const double t = static_cast<double>(start + block) / fs;
    if (head)
    {
      renderer.setListener(head(t));
    }
    for (std::size_t s = 0; s < sources.size(); ++s)
    {
      const auto& src = sources[s];
      renderer.setSourcePosition(static_cast<int>(s), src.Position(t));
      for (int i = 0; i < block; ++i)
      {
        const std::size_t k = start + i;
        const std::size_t n = src.Signal.size();
        in[s][i] = src.Loop ? src.Signal[k % n] : (k < n ? src.Signal[k] : 0.0f);
      }
      ptr[s] = in[s].data();
    }
    renderer.process(ptr.data(), l.data(), r.data());
    const std::size_t count = std::min<std::size_t>(block, frames - start);
    std::copy(l.begin(), l.begin() + count, out.Channels[0].begin() + start);
    std::copy(r.begin(), r.begin() + count, out.Channels[1].begin() + start);
    if (reporter && b % 64 == 0)
    {
      reporter->progress(static_cast<double>(b) / blocks, "Rendering binaural audio");
      if (reporter->cancelled())
      {
        throw Error("binaural rendering", "cancelled");
      }
    }
  }
  if (reporter)
  {
    reporter->progress(1.0, "Rendering binaural audio");
  }
  return out;
}

SoundBuffer OfflineRenderer::crosstalkCancel(const SoundBuffer& binaural,
  const CrosstalkCanceller::Filters& filters,
  int blockSize)
{
  if (binaural.Channels.size() != 2)
  {
    throw Error("crosstalk cancellation", "needs a two-channel (binaural) signal");
  }
  if (std::fabs(binaural.SampleRate - filters.SampleRate) > 1e-6)
  {
    throw Error("crosstalk cancellation", "filters and signal have different sample rates");
  }
  CrosstalkProcessor ctc(blockSize, filters.Taps);
  ctc.setFilters(filters);
  // The modelling delay is removed from the output so it lines up with the input.
  const std::size_t frames = binaural.frames();
  const std::size_t total = frames + static_cast<std::size_t>(filters.Taps);
  SoundBuffer out;
  out.SampleRate = binaural.SampleRate;
  out.Channels.assign(2, std::vector<float>(frames + filters.Taps - filters.ModellingDelay, 0.0f));
  std::vector<float> xl(blockSize), xr(blockSize), yl(blockSize), yr(blockSize);
  for (std::size_t start = 0; start < total; start += blockSize)
  {
    for (int i = 0; i < blockSize; ++i)
    {
      const std::size_t k = start + i;
      xl[i] = k < frames ? binaural.Channels[0][k] : 0.0f;
      xr[i] = k < frames ? binaural.Channels[1][k] : 0.0f;
    }
    ctc.process(xl.data(), xr.data(), yl.data(), yr.data());
    for (int i = 0; i < blockSize; ++i)
    {
      const long long k = static_cast<long long>(start + i) - filters.ModellingDelay;
      if (k >= 0 && k < static_cast<long long>(out.Channels[0].size()))
      {
        out.Channels[0][static_cast<std::size_t>(k)] = yl[i];
        out.Channels[1][static_cast<std::size_t>(k)] = yr[i];
      }
    }
  }
  return out;
}
} // namespace parallax
