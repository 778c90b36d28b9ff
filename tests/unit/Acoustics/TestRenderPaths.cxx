// SPDX-License-Identifier: GPL-3.0-or-later
// The fast block-processing paths against the portable ones and against brute force: the AVX2
// kernels (complex multiply-accumulate over all partitions, the fused two-filter version, the
// spectral interpolation, the Lagrange delay-line read), the delay line's vectorised read, the
// whole binaural renderer (vectorised vs portable, and vs a double-precision time-domain
// renderer written out here), and the truncation of the minimum-phase responses.
#include "pxAcousticsTestUtilities.h"

#include "pxBinauralRenderer.h"
#include "pxDelayLine.h"
#include "pxError.h"
#include "pxHrtfLookup.h"
#include "pxPartitionedConvolver.h"
#include "pxSpectralKernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <random>

using parallax::BinauralRenderer;
using parallax::HrtfLookup;
using parallax::Vec3;
namespace spectral = parallax::spectral;

namespace
{
constexpr double Pi = 3.14159265358979323846;

/** Restores the kernel choice at the end of a scope. */
struct KernelChoice
{
  explicit KernelChoice(bool vectorised)
    : Previous(spectral::setVectorised(vectorised))
  {
  }
  ~KernelChoice() { spectral::setVectorised(this->Previous); }
  bool Previous;
};

std::vector<float> noise(std::size_t n, unsigned seed, float sigma = 1.0f)
{
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, sigma);
  std::vector<float> x(n);
  for (auto& v : x)
  {
    v = g(rng);
  }
  return x;
}

Vec3 at(double az, double el, double r)
{
  const double a = az * Pi / 180, e = el * Pi / 180;
  return { -r * std::cos(e) * std::sin(a), r * std::sin(e), -r * std::cos(e) * std::cos(a) };
}

double lagrangeAt(const std::vector<float>& x, double position)
{
  const double fl = std::floor(position);
  const long long m = static_cast<long long>(fl);
  const double f = position - fl;
  auto v = [&](long long k)
  { return k < 0 || k >= static_cast<long long>(x.size()) ? 0.0 : static_cast<double>(x[k]); };
  return -f * (f - 1) * (f - 2) / 6.0 * v(m - 1) + (f + 1) * (f - 1) * (f - 2) / 2.0 * v(m) -
         (f + 1) * f * (f - 2) / 2.0 * v(m + 1) + (f + 1) * f * (f - 1) / 6.0 * v(m + 2);
}
}

TEST(SpectralKernels, MultiplyAccumulateEqualsBruteForce)
{
  const int bins = 129, stride = 136;
  for (int partitions : { 1, 4, 5, 32 })
  {
    const auto xs = noise(static_cast<std::size_t>(2 * stride * partitions), 3);
    const auto h1 = noise(xs.size(), 4);
    const auto h2 = noise(xs.size(), 5);
    const auto* xc = reinterpret_cast<const std::complex<float>*>(xs.data());
    const auto* c1 = reinterpret_cast<const std::complex<float>*>(h1.data());
    const auto* c2 = reinterpret_cast<const std::complex<float>*>(h2.data());
    // The input partitions in a scrambled order, as the FDL ring hands them over.
    std::vector<const std::complex<float>*> x(static_cast<std::size_t>(partitions));
    for (int k = 0; k < partitions; ++k)
    {
      x[k] = xc + static_cast<std::size_t>((3 * k + 1) % partitions) * stride;
    }
    std::vector<std::complex<double>> ref1(bins), ref2(bins);
    for (int b = 0; b < bins; ++b)
    {
      ref1[b] = ref2[b] = { 0.5, -0.25 }; // acc's start value
      for (int k = 0; k < partitions; ++k)
      {
        const std::complex<double> xv(x[k][b]);
        ref1[b] += xv * std::complex<double>(c1[k * stride + b]);
        ref2[b] += xv * std::complex<double>(c2[k * stride + b]);
      }
    }
    for (bool fast : { false, true })
    {
      const KernelChoice choice(fast);
      if (fast && !spectral::vectorised())
      {
        continue; // no AVX2 on this CPU: the portable path is all there is
      }
      std::vector<std::complex<float>> a(bins, { 0.5f, -0.25f }), a1(a), a2(a);
      spectral::multiplyAccumulate(x.data(), c1, stride, partitions, bins, a.data());
      spectral::multiplyAccumulate2(
        x.data(), c1, c2, stride, partitions, bins, a1.data(), a2.data());
      // Products of unit-variance values summed over P partitions: float rounding ~ 1e-6 sqrt(P).
      const double tol = 2e-6 * partitions;
      for (int b = 0; b < bins; ++b)
      {
        ASSERT_LT(std::abs(std::complex<double>(a[b]) - ref1[b]), tol) << fast << " bin " << b;
        ASSERT_LT(std::abs(std::complex<double>(a1[b]) - ref1[b]), tol) << fast << " bin " << b;
        ASSERT_LT(std::abs(std::complex<double>(a2[b]) - ref2[b]), tol) << fast << " bin " << b;
      }
    }
  }
}

TEST(SpectralKernels, WeightedSumAndLagrangeEqualBruteForce)
{
  const std::size_t n = 2 * 5 * 136 + 6; // not a multiple of the vector width
  const auto b0 = noise(n, 6), b1 = noise(n, 7), b2 = noise(n, 8);
  const auto x = noise(700, 9);
  for (bool fast : { false, true })
  {
    const KernelChoice choice(fast);
    if (fast && !spectral::vectorised())
    {
      continue;
    }
    for (int count = 0; count <= 3; ++count)
    {
      std::vector<float> o(n, 99.0f);
      spectral::weightedSum(o.data(), b0.data(), b1.data(), b2.data(), 0.5f, 0.3f, 0.2f, count, n);
      for (std::size_t i = 0; i < n; ++i)
      {
        const double ref = (count > 0 ? 0.5 * b0[i] : 0.0) + (count > 1 ? 0.3 * b1[i] : 0.0) +
                           (count > 2 ? 0.2 * b2[i] : 0.0);
        ASSERT_NEAR(o[i], ref, 1e-6) << "count " << count;
      }
    }
    // Positions i + offset + slope i: a static fraction, a Doppler ramp up and one down.
    for (const auto& [offset, slope] : { std::pair<double, double>{ 1.37f, 0.0f },
           std::pair<double, double>{ 1.02f, 0.0213f },
           std::pair<double, double>{ 5.9f, -0.0317f } })
    {
      const int count = 131;
      std::vector<float> out(count);
      spectral::lagrangeRamp(x.data(), out.data(), count, offset, slope);
      for (int i = 0; i < count; ++i)
      {
        const double p = i + offset + slope * i;
        ASSERT_NEAR(out[i], lagrangeAt(x, p), 2e-5) << "offset " << offset << " sample " << i;
      }
    }
  }
}

TEST(SpectralKernels, VectorisedDelayLineReadEqualsThePerSampleRead)
{
  // Delays ramping within blocks, across the ring's end (a 4096 + ... sample ring wraps every
  // few blocks here), a static fractional delay, a jump, and the clamped and start-up cases
  // that fall back to the per-sample read.
  const int block = 128;
  const auto x = noise(static_cast<std::size_t>(block * 400), 10);
  parallax::DelayLine fast(600), slow(600);
  std::vector<float> a(block), b(block);
  double d = 2.0;
  double worst = 0;
  for (int k = 0; k < 400; ++k)
  {
    fast.write(x.data() + k * block, block);
    slow.write(x.data() + k * block, block);
    const double next =
      k % 50 == 49 ? 450.3 : (k % 7 == 0 ? d : 2.5 + 300 * (1 + std::sin(k * 0.37)));
    {
      const KernelChoice choice(true);
      fast.read(a.data(), block, d, next);
    }
    {
      const KernelChoice choice(false);
      slow.read(b.data(), block, d, next);
    }
    for (int i = 0; i < block; ++i)
    {
      worst = std::max(worst, static_cast<double>(std::abs(a[i] - b[i])));
    }
    d = next;
  }
  std::cout << "vectorised vs per-sample delay-line read: max difference " << worst << "\n";
  EXPECT_LT(worst, 2e-6); // the signal is unit-variance noise
  // And against the double-precision reference at one fractional delay.
  parallax::DelayLine line(100);
  line.write(x.data(), 1000);
  std::vector<float> out(block);
  line.read(out.data(), block, 17.25, 19.75);
  for (int i = 0; i < block; ++i)
  {
    const double delay = 17.25 + 2.5 * (i + 1) / block;
    ASSERT_NEAR(out[i], lagrangeAt(x, (1000 - block + i) - delay), 2e-5) << i;
  }
}

namespace
{
struct Motion
{
  double Az0, AzRate, El0, ElRate, R0, RRate; // degrees, degrees per block, metres per block
  Vec3 position(int block) const
  {
    return at(Az0 + AzRate * block, El0 + ElRate * block, R0 + RRate * block);
  }
};

const std::vector<Motion>& motions()
{
  // A fast orbit, a slow one rising, and one coming closer quickly (Doppler, 1/r).
  static const std::vector<Motion> m = {
    { 10, 2.3, 0, 0, 1.5, 0 }, { -120, -0.7, -20, 0.5, 3, 0 }, { 70, 0.4, 10, -0.1, 4, -0.03 }
  };
  return m;
}

struct Ears
{
  std::vector<float> L, R;
};

Ears renderWith(const HrtfLookup& lookup,
  const BinauralRenderer::Settings& settings,
  const std::vector<std::vector<float>>& x,
  int blocks)
{
  BinauralRenderer r(lookup, settings);
  for (const auto& m : motions())
  {
    r.addSource(m.position(0));
  }
  const int n = settings.BlockSize;
  Ears e{ std::vector<float>(static_cast<std::size_t>(n * blocks)),
    std::vector<float>(static_cast<std::size_t>(n * blocks)) };
  for (int b = 0; b < blocks; ++b)
  {
    std::vector<const float*> in;
    for (std::size_t s = 0; s < x.size(); ++s)
    {
      r.setSourcePosition(static_cast<int>(s), motions()[s].position(b));
      in.push_back(x[s].data() + b * n);
    }
    r.process(in.data(), e.L.data() + b * n, e.R.data() + b * n);
  }
  return e;
}

double peakOf(const Ears& e)
{
  double p = 0;
  for (std::size_t i = 0; i < e.L.size(); ++i)
  {
    p =
      std::max({ p, static_cast<double>(std::abs(e.L[i])), static_cast<double>(std::abs(e.R[i])) });
  }
  return p;
}

double maxDifference(const Ears& a, const Ears& b)
{
  double d = 0;
  for (std::size_t i = 0; i < a.L.size(); ++i)
  {
    d = std::max({ d,
      static_cast<double>(std::abs(a.L[i] - b.L[i])),
      static_cast<double>(std::abs(a.R[i] - b.R[i])) });
  }
  return d;
}
}

TEST(BinauralRenderPaths, VectorisedEqualsPortable)
{
  PX_REQUIRE_KEMAR(48000);
  if (!spectral::vectorised())
  {
    GTEST_SKIP() << "no AVX2 + FMA on this CPU: only the portable path runs";
  }
  const HrtfLookup lookup(*kemarSet);
  const int blocks = 120;
  std::vector<std::vector<float>> x;
  for (unsigned s = 0; s < motions().size(); ++s)
  {
    x.push_back(noise(static_cast<std::size_t>(128 * blocks), 20 + s, 0.3f));
  }
  for (double updateDeg : { 1.0, 0.0 })
  {
    BinauralRenderer::Settings s;
    s.FilterUpdateDeg = updateDeg;
    Ears fast, portable;
    {
      const KernelChoice choice(true);
      fast = renderWith(lookup, s, x, blocks);
    }
    {
      const KernelChoice choice(false);
      portable = renderWith(lookup, s, x, blocks);
    }
    const double peak = peakOf(portable);
    ASSERT_GT(peak, 0.05);
    EXPECT_LT(maxDifference(fast, portable) / peak, 1e-5) << "update angle " << updateDeg;
  }
}

TEST(BinauralRenderPaths, EqualsATimeDomainRendering)
{
  // A double-precision renderer written out sample by sample from the documented model:
  // per block the interpolated minimum-phase responses (weights from HrtfLookup, truncated to
  // filterTaps()), the ear delays (r/c + interpolated HRIR delay) ramped over the block and
  // read by Lagrange interpolation, the gain 1/r ramped, direct convolution with the block's
  // filter over the whole ear-input history, and a cos^2 crossfade when the filter changed.
  PX_REQUIRE_KEMAR(48000);
  const HrtfLookup lookup(*kemarSet);
  const int n = 128, blocks = 60;
  BinauralRenderer::Settings settings;
  settings.FilterUpdateDeg = 0; // a new filter whenever the weights change
  std::vector<std::vector<float>> x;
  for (unsigned s = 0; s < motions().size(); ++s)
  {
    x.push_back(noise(static_cast<std::size_t>(n * blocks), 40 + s, 0.3f));
  }
  const Ears got = renderWith(lookup, settings, x, blocks);
  const BinauralRenderer probe(lookup, settings);
  const int taps = probe.filterTaps();
  const double fs = 48000;

  std::vector<double> refL(static_cast<std::size_t>(n * blocks), 0.0), refR(refL);
  int crossfades = 0;
  for (std::size_t s = 0; s < x.size(); ++s)
  {
    std::vector<std::vector<double>> earIn(2, std::vector<double>(refL.size(), 0.0));
    std::vector<double> filter[2], previous[2];
    HrtfLookup::Weights last;
    double earDelay[2] = { 0, 0 }, appliedGain = 0;
    for (int b = 0; b < blocks; ++b)
    {
      const Vec3 p = motions()[s].position(b);
      const Vec3 h{ p[0], p[1], p[2] }; // the head is at the origin, unrotated
      const double front = -h[2], left = -h[0], up = h[1];
      const double dist = std::sqrt(front * front + left * left + up * up);
      const double az = std::atan2(left, front) * 180 / Pi;
      const double el = std::atan2(up, std::hypot(front, left)) * 180 / Pi;
      const double gain = 1.0 / std::max(dist, settings.MinimumDistance);
      const HrtfLookup::Weights w = lookup.weights(az, el);
      double target[2];
      for (int ear = 0; ear < 2; ++ear)
      {
        double hrirDelay = 0;
        previous[ear] = filter[ear];
        filter[ear].assign(static_cast<std::size_t>(taps), 0.0);
        for (int j = 0; j < w.Count; ++j)
        {
          hrirDelay += w.Weight[j] * lookup.delay(w.Index[j], ear);
          const float* ir = lookup.alignedIr(w.Index[j], ear);
          for (int k = 0; k < taps; ++k)
          {
            filter[ear][k] += static_cast<double>(w.Weight[j]) * ir[k];
          }
        }
        target[ear] = dist / settings.SpeedOfSound * fs + hrirDelay;
      }
      const bool changed = b > 0 && (w.Index != last.Index || w.Weight != last.Weight);
      crossfades += changed ? 1 : 0;
      if (b == 0)
      {
        earDelay[0] = target[0];
        earDelay[1] = target[1];
        appliedGain = gain;
      }
      last = w;
      for (int ear = 0; ear < 2; ++ear)
      {
        auto& in = earIn[ear];
        for (int i = 0; i < n; ++i)
        {
          const double d = earDelay[ear] + (target[ear] - earDelay[ear]) * (i + 1) / n;
          const double g = appliedGain + (gain - appliedGain) * (i + 1) / n;
          in[b * n + i] = g * lagrangeAt(x[s], (b * n + i) - d);
        }
        earDelay[ear] = target[ear];
        auto& out = ear == 0 ? refL : refR;
        for (int i = 0; i < n; ++i)
        {
          const int t = b * n + i;
          double yNew = 0, yOld = 0;
          for (int k = 0; k < taps && k <= t; ++k)
          {
            yNew += filter[ear][k] * in[t - k];
            yOld += changed ? previous[ear][k] * in[t - k] : 0.0;
          }
          const double fade = parallax::crossfadeIn(i, n);
          out[t] += changed ? (1 - fade) * yOld + fade * yNew : yNew;
        }
      }
      appliedGain = gain;
    }
  }
  EXPECT_GT(crossfades, 100); // the test exercises the crossfade path
  double peak = 0, err = 0;
  for (std::size_t i = 0; i < refL.size(); ++i)
  {
    peak = std::max({ peak, std::abs(refL[i]), std::abs(refR[i]) });
    err = std::max({ err, std::abs(got.L[i] - refL[i]), std::abs(got.R[i] - refR[i]) });
  }
  ASSERT_GT(peak, 0.05);
  std::cout << "renderer vs time-domain reference: max error / peak = " << err / peak << "\n";
  EXPECT_LT(err / peak, 2e-5);
}

TEST(BinauralRenderPaths, TruncatedResponsesLoseAtMostTheStatedEnergy)
{
  PX_REQUIRE_KEMAR(48000);
  const HrtfLookup lookup(*kemarSet);
  BinauralRenderer::Settings full;
  full.MaximumTailDb = -std::numeric_limits<double>::infinity();
  const BinauralRenderer::Settings truncated; // the default, -40 dB
  const BinauralRenderer a(lookup, full), b(lookup, truncated);
  EXPECT_EQ(a.filterTaps(), lookup.alignedTaps());
  EXPECT_EQ(b.filterTaps(), 512); // 4 of the 5 partitions of KEMAR's 528 minimum-phase taps
  // The dropped energy, counted here directly: at most -40 dB of any response.
  double worst = 0;
  for (int i = 0; i < lookup.size(); ++i)
  {
    for (int ear = 0; ear < 2; ++ear)
    {
      double all = 0, tail = 0;
      for (int k = 0; k < lookup.alignedTaps(); ++k)
      {
        const double v = lookup.alignedIr(i, ear)[k];
        all += v * v;
        tail += k >= 512 ? v * v : 0.0;
      }
      worst = std::max(worst, tail / all);
    }
  }
  EXPECT_NEAR(b.droppedTailDb(), 10 * std::log10(worst), 1e-9);
  EXPECT_LT(b.droppedTailDb(), -40.0);
  std::cout << "dropped tail: " << b.droppedTailDb() << " dB (worst response)\n";
  // 384 taps would lose more than -40 dB somewhere: the rule stops at 512.
  EXPECT_GT(BinauralRenderer::tailEnergyDb(lookup, 384), -40.0);

  // Rendered: the difference between the full and the truncated responses stays below the
  // dropped energy (moving sources, both ears).
  const int blocks = 100;
  std::vector<std::vector<float>> x;
  for (unsigned s = 0; s < motions().size(); ++s)
  {
    x.push_back(noise(static_cast<std::size_t>(128 * blocks), 60 + s, 0.3f));
  }
  const Ears ef = renderWith(lookup, full, x, blocks),
             et = renderWith(lookup, truncated, x, blocks);
  double signal = 0, error = 0;
  for (std::size_t i = 128 * 10; i < ef.L.size(); ++i)
  {
    signal += ef.L[i] * ef.L[i] + ef.R[i] * ef.R[i];
    error += (ef.L[i] - et.L[i]) * (ef.L[i] - et.L[i]) + (ef.R[i] - et.R[i]) * (ef.R[i] - et.R[i]);
  }
  const double db = 10 * std::log10(error / signal);
  std::cout << "truncation error in the rendered ears: " << db << " dB\n";
  EXPECT_LT(db, -40.0);
  EXPECT_GT(db, -150.0); // the truncation does change the output (the test can fail)
  EXPECT_THROW(
    {
      BinauralRenderer::Settings bad;
      bad.MaximumTailDb = 3;
      BinauralRenderer r(lookup, bad);
    },
    parallax::Error);
}
