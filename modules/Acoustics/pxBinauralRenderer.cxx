// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBinauralRenderer.h"

#include "pxDelayLine.h"
#include "pxError.h"
#include "pxHrtfLookup.h"
#include "pxPartitionedConvolver.h"
#include "pxSpectralKernels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

enum
{
  Same = 0,
  Old = 1,
  New = 2
};
}

SourceDirection SourceDirection::of(const Vec3& p, const Transform& worldToHead)
{
  const Vec3 h = worldToHead.applyPoint(p);
  const double front = -h[2], left = -h[0], up = h[1];
  SourceDirection d;
  d.Distance = std::sqrt(front * front + left * left + up * up);
  if (d.Distance > 0)
  {
    d.Azimuth = std::atan2(left, front) * 180.0 / Pi;
    d.Elevation = std::atan2(up, std::hypot(front, left)) * 180.0 / Pi;
  }
  return d;
}

struct BinauralRenderer::Source
{
  Source(int maxDelay, int block, int taps)
    : Delay(maxDelay)
    , Ear{ PartitionedConvolver(block, taps), PartitionedConvolver(block, taps) }
  {
  }
  Vec3 Position{ 0, 0, 0 };
  double Gain = 1;
  Directivity Pattern;
  bool Started = false;
  DelayLine Delay;
  PartitionedConvolver Ear[2];
  AlignedComplex Spectrum[2];
  AlignedComplex NextSpectrum[2];
  std::array<int, 3> Index{ { -1, -1, -1 } };
  std::array<float, 3> Weight{ { 0, 0, 0 } };
  double EarDelay[2] = { 0, 0 };
  double HrirDelay[2] = { 0, 0 };
  Vec3 FilterDirection{ 0, 0, 0 }; // unit vector (head frame) the filter was made for
  double AppliedGain = 0;
};

BinauralRenderer::BinauralRenderer(const HrtfLookup& lookup, const Settings& settings)
  : Lookup(lookup)
  , Config(settings)
{
  if (!(settings.SpeedOfSound > 0) || !(settings.ReferenceDistance > 0) ||
      !(settings.MinimumDistance > 0) || !(settings.MaximumDistance > settings.MinimumDistance))
  {
    throw Error("binaural renderer", "speed of sound and distances must be positive");
  }
  if (!(settings.FilterUpdateDeg >= 0 && settings.FilterUpdateDeg < 90))
  {
    throw Error("binaural renderer", "the filter update angle must be 0 to 90 degrees");
  }
  // Strictly above the threshold; with 0 every change of direction updates.
  this->UpdateCosine =
    settings.FilterUpdateDeg > 0 ? std::cos(settings.FilterUpdateDeg * Pi / 180) : 2.0;
  if (!(settings.MaximumTailDb <= 0))
  {
    throw Error("binaural renderer", "the dropped tail energy must be at most 0 dB");
  }
  this->FilterTaps = lookup.alignedTaps();
  this->TailDb = -std::numeric_limits<double>::infinity();
  // Drop whole partitions from the end while the worst response loses at most MaximumTailDb.
  for (int taps = (lookup.alignedTaps() - 1) / settings.BlockSize * settings.BlockSize; taps > 0;
       taps -= settings.BlockSize)
  {
    const double tail = BinauralRenderer::tailEnergyDb(lookup, taps);
    if (!(tail <= settings.MaximumTailDb))
    {
      break;
    }
    this->FilterTaps = taps;
    this->TailDb = tail;
  }
  this->Proto = std::make_unique<PartitionedConvolver>(settings.BlockSize, this->FilterTaps);
  const std::size_t spectrum = static_cast<std::size_t>(this->Proto->spectrumSize());
  this->Bank.resize(spectrum * 2 * static_cast<std::size_t>(lookup.size()));
  for (int i = 0; i < lookup.size(); ++i)
  {
    for (int ear = 0; ear < 2; ++ear)
    {
      this->Proto->filterSpectrum(lookup.alignedIr(i, ear),
        this->FilterTaps,
        this->Bank.data() + (2 * static_cast<std::size_t>(i) + ear) * spectrum);
    }
  }
  for (auto& acc : this->Acc)
  {
    for (auto& ear : acc)
    {
      ear.assign(static_cast<std::size_t>(this->Proto->bins()), { 0.0f, 0.0f });
    }
  }
  for (auto& s : this->Scratch)
  {
    s.assign(static_cast<std::size_t>(settings.BlockSize), 0.0f);
  }
}

BinauralRenderer::~BinauralRenderer() = default;

double BinauralRenderer::tailEnergyDb(const HrtfLookup& lookup, int taps)
{
  double worst = 0;
  for (int i = 0; i < lookup.size(); ++i)
  {
    for (int ear = 0; ear < 2; ++ear)
    {
      const float* h = lookup.alignedIr(i, ear);
      double all = 0, tail = 0;
      for (int k = 0; k < lookup.alignedTaps(); ++k)
      {
        const double e = static_cast<double>(h[k]) * h[k];
        all += e;
        tail += k >= taps ? e : 0.0;
      }
      worst = std::max(worst, all > 0 ? tail / all : 0.0);
    }
  }
  return worst > 0 ? 10 * std::log10(worst) : -std::numeric_limits<double>::infinity();
}

double BinauralRenderer::sampleRate() const
{
  return this->Lookup.sampleRate();
}

int BinauralRenderer::addSource(const Vec3& position, double gain)
{
  double maxHrirDelay = 0;
  for (int i = 0; i < this->Lookup.size(); ++i)
  {
    maxHrirDelay = std::max({ maxHrirDelay, this->Lookup.delay(i, 0), this->Lookup.delay(i, 1) });
  }
  const double maxDelay =
    this->Config.MaximumDistance / this->Config.SpeedOfSound * this->sampleRate() + maxHrirDelay +
    8;
  auto s = std::make_unique<Source>(
    static_cast<int>(std::ceil(maxDelay)), this->Config.BlockSize, this->FilterTaps);
  s->Position = position;
  s->Gain = gain;
  for (int ear = 0; ear < 2; ++ear)
  {
    s->Spectrum[ear].assign(static_cast<std::size_t>(this->Proto->spectrumSize()), { 0, 0 });
    s->NextSpectrum[ear].assign(s->Spectrum[ear].size(), { 0, 0 });
  }
  this->Sources.push_back(std::move(s));
  return static_cast<int>(this->Sources.size()) - 1;
}

void BinauralRenderer::setSourcePosition(int source, const Vec3& position)
{
  this->Sources.at(static_cast<std::size_t>(source))->Position = position;
}

void BinauralRenderer::setSourceGain(int source, double gain)
{
  this->Sources.at(static_cast<std::size_t>(source))->Gain = gain;
}

void BinauralRenderer::setSourceDirectivity(int source, const Directivity& directivity)
{
  this->Sources.at(static_cast<std::size_t>(source))->Pattern = directivity;
}

void BinauralRenderer::setListener(const Transform& headToWorld)
{
  this->WorldToHead = headToWorld.inverse();
  this->HeadPosition = headToWorld.applyPoint({ 0, 0, 0 });
}

SourceDirection BinauralRenderer::direction(int source) const
{
  return SourceDirection::of(
    this->Sources.at(static_cast<std::size_t>(source))->Position, this->WorldToHead);
}

void BinauralRenderer::spectraFor(const SourceDirection& d,
  std::complex<float>* left,
  std::complex<float>* right,
  double& delayLeft,
  double& delayRight,
  std::array<int, 3>& index,
  std::array<float, 3>& weight,
  const std::array<int, 3>* unchangedIf,
  const std::array<float, 3>* unchangedWeights) const
{
  const HrtfLookup::Weights w = this->Lookup.weights(d.Azimuth, d.Elevation);
  const std::size_t size = static_cast<std::size_t>(this->Proto->spectrumSize());
  delayLeft = delayRight = 0;
  index = { { -1, -1, -1 } };
  weight = { { 0, 0, 0 } };
  for (int s = 0; s < w.Count; ++s)
  {
    index[s] = w.Index[s];
    weight[s] = w.Weight[s];
    delayLeft += w.Weight[s] * this->Lookup.delay(w.Index[s], 0);
    delayRight += w.Weight[s] * this->Lookup.delay(w.Index[s], 1);
  }
  if (unchangedIf && unchangedWeights && index == *unchangedIf && weight == *unchangedWeights)
  {
    return; // the same filter as before: no need to interpolate the spectra again
  }
  std::complex<float>* out[2] = { left, right };
  for (int ear = 0; ear < 2; ++ear)
  {
    const float* b[3] = { nullptr, nullptr, nullptr };
    float g[3] = { 0, 0, 0 };
    for (int s = 0; s < w.Count && s < 3; ++s)
    {
      b[s] = reinterpret_cast<const float*>(
        this->Bank.data() + (2 * static_cast<std::size_t>(w.Index[s]) + ear) * size);
      g[s] = w.Weight[s];
    }
    spectral::weightedSum(
      reinterpret_cast<float*>(out[ear]), b[0], b[1], b[2], g[0], g[1], g[2], w.Count, 2 * size);
  }
}

void BinauralRenderer::process(const float* const* inputs, float* left, float* right)
{
  const int n = this->Config.BlockSize;
  const double fs = this->sampleRate();
  bool used[3] = { false, false, false };
  for (auto& acc : this->Acc)
  {
    for (auto& ear : acc)
    {
      std::fill(ear.begin(), ear.end(), std::complex<float>(0.0f, 0.0f));
    }
  }
  for (std::size_t si = 0; si < this->Sources.size(); ++si)
  {
    Source& s = *this->Sources[si];
    if (si + 1 < this->Sources.size())
    {
      // The next source's state is not in the cache: fetch it while this one is worked on.
      const Source& next = *this->Sources[si + 1];
      for (int ear = 0; ear < 2; ++ear)
      {
        next.Ear[ear].prefetch();
        prefetchRange(
          next.Spectrum[ear].data(), next.Spectrum[ear].size() * sizeof(std::complex<float>));
      }
    }
    // The head-frame vector (SOFA axes: x front, y left, z up); azimuth and elevation are
    // only needed when the filter is made again.
    const Vec3 h = this->WorldToHead.applyPoint(s.Position);
    const double front = -h[2], toLeft = -h[0], up = h[1];
    const double distance = std::sqrt(front * front + toLeft * toLeft + up * up);
    const double r = std::max(distance, this->Config.MinimumDistance);
    const double gain =
      s.Gain * (this->Config.DistanceAttenuation ? this->Config.ReferenceDistance / r : 1.0) *
      s.Pattern.gain(s.Position, this->HeadPosition);
    const double propagation =
      this->Config.PropagationDelay ? distance / this->Config.SpeedOfSound * fs : 0.0;

    std::array<int, 3> index = s.Index;
    std::array<float, 3> weight = s.Weight;
    double hrirDelay[2] = { s.HrirDelay[0], s.HrirDelay[1] };
    const Vec3 u = distance > 0 ? Vec3{ front / distance, toLeft / distance, up / distance }
                                : Vec3{ 1.0, 0.0, 0.0 };
    const double moved =
      u[0] * s.FilterDirection[0] + u[1] * s.FilterDirection[1] + u[2] * s.FilterDirection[2];
    if (!s.Started || !(moved >= this->UpdateCosine))
    {
      SourceDirection d;
      d.Distance = distance;
      if (distance > 0)
      {
        d.Azimuth = std::atan2(toLeft, front) * 180.0 / Pi;
        d.Elevation = std::atan2(up, std::hypot(front, toLeft)) * 180.0 / Pi;
      }
      this->spectraFor(d,
        s.NextSpectrum[0].data(),
        s.NextSpectrum[1].data(),
        hrirDelay[0],
        hrirDelay[1],
        index,
        weight,
        s.Started ? &s.Index : nullptr,
        s.Started ? &s.Weight : nullptr);
      s.FilterDirection = u;
      s.HrirDelay[0] = hrirDelay[0];
      s.HrirDelay[1] = hrirDelay[1];
    }
    const double target[2] = { propagation + hrirDelay[0], propagation + hrirDelay[1] };
    bool changed = s.Started && (index != s.Index || weight != s.Weight);
    if (!s.Started)
    {
      std::swap(s.Spectrum[0], s.NextSpectrum[0]);
      std::swap(s.Spectrum[1], s.NextSpectrum[1]);
      s.EarDelay[0] = target[0];
      s.EarDelay[1] = target[1];
      s.AppliedGain = gain;
      s.Started = true;
    }
    s.Index = index;
    s.Weight = weight;

    s.Delay.write(inputs[si], n);
    for (int ear = 0; ear < 2; ++ear)
    {
      // The delayed, gain-ramped block goes straight into the convolver's input window.
      float* x = s.Ear[ear].prepareInput();
      s.Delay.read(x, n, s.EarDelay[ear], target[ear]);
      // The gain ramp g0 + (g1 - g0)(i + 1) / n, in float (vectorised).
      const float g0 = static_cast<float>(s.AppliedGain);
      const float step = static_cast<float>((gain - s.AppliedGain) / n);
      for (int i = 0; i < n; ++i)
      {
        x[i] *= g0 + step * static_cast<float>(i + 1);
      }
      s.EarDelay[ear] = target[ear];
      s.Ear[ear].transformInput();
      if (changed)
      {
        s.Ear[ear].accumulate2(s.Spectrum[ear].data(),
          s.NextSpectrum[ear].data(),
          this->Acc[Old][ear].data(),
          this->Acc[New][ear].data());
        std::swap(s.Spectrum[ear], s.NextSpectrum[ear]);
      }
      else
      {
        s.Ear[ear].accumulate(s.Spectrum[ear].data(), this->Acc[Same][ear].data());
      }
    }
    s.AppliedGain = gain;
    if (changed)
    {
      used[Old] = used[New] = true;
      ++this->Crossfades;
    }
    else
    {
      used[Same] = true;
    }
  }
  float* out[2] = { left, right };
  for (int ear = 0; ear < 2; ++ear)
  {
    std::fill(out[ear], out[ear] + n, 0.0f);
    if (used[Same])
    {
      this->Proto->finish(this->Acc[Same][ear].data(), this->Scratch[Same].data());
      for (int i = 0; i < n; ++i)
      {
        out[ear][i] += this->Scratch[Same][static_cast<std::size_t>(i)];
      }
    }
    if (used[Old])
    {
      this->Proto->finish(this->Acc[Old][ear].data(), this->Scratch[Old].data());
      this->Proto->finish(this->Acc[New][ear].data(), this->Scratch[New].data());
      for (int i = 0; i < n; ++i)
      {
        const float w = crossfadeIn(i, n);
        out[ear][i] += (1.0f - w) * this->Scratch[Old][static_cast<std::size_t>(i)] +
                       w * this->Scratch[New][static_cast<std::size_t>(i)];
      }
    }
  }
}
} // namespace parallax
