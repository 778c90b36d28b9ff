// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxBinauralRenderer.h"

#include "pxDelayLine.h"
#include "pxError.h"
#include "pxHrtfLookup.h"
#include "pxPartitionedConvolver.h"

#include <algorithm>
#include <cmath>

// The spectral interpolation loop: also compiled for AVX2 + FMA, chosen at load time
// (function multiversioning; see pxPartitionedConvolver.cxx).
#if defined(__x86_64__) && defined(__ELF__) && defined(__GNUC__)
#define PX_SIMD_CLONES __attribute__((target_clones("arch=haswell", "default")))
#else
#define PX_SIMD_CLONES
#endif

namespace parallax
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/** o = sum of g[s] b[s] over count (1..3) arrays of n floats. */
PX_SIMD_CLONES void weightedSum(float* __restrict o,
  const float* __restrict b0,
  const float* __restrict b1,
  const float* __restrict b2,
  float g0,
  float g1,
  float g2,
  int count,
  std::size_t n)
{
  if (count >= 3)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      o[i] = g0 * b0[i] + g1 * b1[i] + g2 * b2[i];
    }
  }
  else if (count == 2)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      o[i] = g0 * b0[i] + g1 * b1[i];
    }
  }
  else if (count == 1)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      o[i] = g0 * b0[i];
    }
  }
  else
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      o[i] = 0.0f;
    }
  }
}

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
  this->Proto = std::make_unique<PartitionedConvolver>(settings.BlockSize, lookup.alignedTaps());
  const std::size_t spectrum = static_cast<std::size_t>(this->Proto->spectrumSize());
  this->Bank.resize(spectrum * 2 * static_cast<std::size_t>(lookup.size()));
  for (int i = 0; i < lookup.size(); ++i)
  {
    for (int ear = 0; ear < 2; ++ear)
    {
      this->Proto->filterSpectrum(lookup.alignedIr(i, ear),
        lookup.alignedTaps(),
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
  for (auto& s : this->EarIn)
  {
    s.assign(static_cast<std::size_t>(settings.BlockSize), 0.0f);
  }
}

BinauralRenderer::~BinauralRenderer() = default;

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
    static_cast<int>(std::ceil(maxDelay)), this->Config.BlockSize, this->Lookup.alignedTaps());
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
    weightedSum(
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
    const SourceDirection d = SourceDirection::of(s.Position, this->WorldToHead);
    const double r = std::max(d.Distance, this->Config.MinimumDistance);
    const double gain =
      s.Gain * (this->Config.DistanceAttenuation ? this->Config.ReferenceDistance / r : 1.0) *
      s.Pattern.gain(s.Position, this->HeadPosition);
    const double propagation =
      this->Config.PropagationDelay ? d.Distance / this->Config.SpeedOfSound * fs : 0.0;

    std::array<int, 3> index = s.Index;
    std::array<float, 3> weight = s.Weight;
    double hrirDelay[2] = { s.HrirDelay[0], s.HrirDelay[1] };
    const double ca = std::cos(d.Azimuth * Pi / 180), sa = std::sin(d.Azimuth * Pi / 180);
    const double ce = std::cos(d.Elevation * Pi / 180), se = std::sin(d.Elevation * Pi / 180);
    const Vec3 u{ ce * ca, ce * sa, se };
    const double moved =
      u[0] * s.FilterDirection[0] + u[1] * s.FilterDirection[1] + u[2] * s.FilterDirection[2];
    if (!s.Started || !(moved >= this->UpdateCosine))
    {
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
      float* x = this->EarIn[ear].data();
      s.Delay.read(x, n, s.EarDelay[ear], target[ear]);
      const double g0 = s.AppliedGain;
      for (int i = 0; i < n; ++i)
      {
        x[i] *= static_cast<float>(g0 + (gain - g0) * (i + 1) / n);
      }
      s.EarDelay[ear] = target[ear];
      s.Ear[ear].pushInput(x);
      if (changed)
      {
        s.Ear[ear].accumulate(s.Spectrum[ear].data(), this->Acc[Old][ear].data());
        s.Ear[ear].accumulate(s.NextSpectrum[ear].data(), this->Acc[New][ear].data());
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
