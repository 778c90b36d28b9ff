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
  // A non-owning pointer: the caller keeps lookup alive for the call.
  const std::shared_ptr<const HrtfLookup> ref(std::shared_ptr<const HrtfLookup>(), &lookup);
  StreamingRenderer renderer(ref, sources, head, duration, settings);
  return renderer.renderAll(reporter);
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
